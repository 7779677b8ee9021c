// voxray thickness on meshes against closed forms (1e-3 relative): a plate, a spherical shell, a
// wedge whose thickness grows linearly from its apex; the regions and the verdict; a mesh that
// is not a solid.
#include <gtest/gtest.h>

#include <cmath>

#include "thickness_shapes.h"
#include "voxray/analysis/thickness/thickness.h"
#include "voxray/core/error.h"

namespace voxray {
namespace {

constexpr double kRel = 1e-3;

ThicknessOptions options(double per_mm2) {
    ThicknessOptions o;
    o.samples_per_mm2 = per_mm2;
    o.seed = 7;
    return o;
}

// Plate 40 x 30 x 2 mm: the ray thickness at any face point is the box's extent along its
// normal (2 on the big faces, 40 or 30 across the rims); the sphere thickness on the big faces
// is 2 (the ball stops at the rims' edges), and min(2, 2 e) without the edge stop (e the distance
// to the nearest rim).
TEST(ThicknessMesh, PlateMatchesClosedForm) {
    const Vec3f lo(-20.f, -15.f, 1.25f), hi(20.f, 15.f, 3.25f);
    const TriangleMesh plate = *test::box_mesh(lo, hi);
    const ThicknessResult r = run_thickness(plate, options(2.0));
    ThicknessOptions no_stop = options(2.0);
    no_stop.max_opening_deg = 180.0;
    const ThicknessResult r180 = run_thickness(plate, no_stop);
    double worst_ray = 0, worst_sphere = 0, worst_no_stop = 0;
    size_t big = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        const ThicknessPoint& p = r.points[i];
        if (p.vertex >= 0) continue;
        const Vec3d extent = Vec3d(hi - lo);
        const double ray_truth = std::abs(glm::dot(p.normal, extent));
        ASSERT_TRUE(std::isfinite(r.ray[i]));
        worst_ray = std::max(worst_ray, std::abs(r.ray[i] - ray_truth) / ray_truth);
        if (std::abs(p.normal.z) > 0.99) {
            ++big;
            worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - 2.0) / 2.0);
            const double e = std::min({p.point.x - lo.x, hi.x - p.point.x, p.point.y - lo.y, hi.y - p.point.y});
            const double truth = std::min(2.0, 2.0 * e);
            if (truth > 0.05) worst_no_stop = std::max(worst_no_stop, std::abs(r180.sphere[i] - truth) / truth);
        }
    }
    std::printf("plate 2 mm: %zu face points; ray max rel. error %.2e, sphere %.2e (edge stop), %.2e (none)\n", r.ray_stats.points,
                worst_ray, worst_sphere, worst_no_stop);
    EXPECT_GT(big, 4000u);
    EXPECT_LT(worst_ray, kRel);
    EXPECT_LT(worst_sphere, kRel);
    EXPECT_LT(worst_no_stop, kRel);
    EXPECT_NEAR(r.sphere_stats.p50, 2.0, 2e-3);
    // Every corner is as thick as the plate: measured along each of its three faces' normals,
    // the smallest is the big face's 2 mm (along the pseudo-normal the ray would read 2 sqrt 3).
    for (size_t v = 0; v < plate.positions.size(); ++v) {
        EXPECT_NEAR(r.vertex_ray[v], 2.0, 2e-3) << v;
        EXPECT_NEAR(r.vertex_sphere[v], 2.0, 2e-3) << v;
    }
}

// Shell between radii 8 and 10 (icospheres, level 6): 2 mm everywhere, both methods, at face
// points and vertices alike, to within the facets' sag (a vertex's ray lands inside a facet of
// the other sphere: 8 (1 - cos 0.01) ~ 4e-4 mm).
TEST(ThicknessMesh, SphericalShellMatchesClosedForm) {
    const Vec3f c(0.3f, -0.2f, 0.1f);
    const TriangleMesh shell = test::shell_mesh(c, 8.f, 10.f, 6);
    const ThicknessResult r = run_thickness(shell, options(100.0));
    double worst_ray = 0, worst_sphere = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        ASSERT_TRUE(std::isfinite(r.ray[i]) && std::isfinite(r.sphere[i])) << i;
        worst_ray = std::max(worst_ray, std::abs(r.ray[i] - 2.0) / 2.0);
        worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - 2.0) / 2.0);
    }
    std::printf("shell 8..10 mm: %zu points; ray max rel. error %.2e, sphere %.2e; mean %.6f / %.6f mm\n", r.points.size(),
                worst_ray, worst_sphere, r.ray_stats.mean, r.sphere_stats.mean);
    EXPECT_LT(worst_ray, kRel);
    EXPECT_LT(worst_sphere, kRel);
    // The area the face points stand for is the surface's (area-uniform, unbiased).
    EXPECT_NEAR(r.ray_stats.area_mm2 / r.area_mm2, 1.0, 0.01);
}

// Wedge, apex edge along y, opening alpha = 10 deg, its slope 20 mm long, 20 mm wide. Bottom
// face point at distance x from the apex: ray x tan(alpha), sphere 2 x tan(alpha / 2). Top face
// point at distance s along the slope: ray s tan(alpha) (it lands on the bottom at s / cos(alpha)
// from the apex), sphere 2 s tan(alpha / 2). Points whose ball would meet the side faces or
// reach the flat top are left out.
TEST(ThicknessMesh, WedgeThicknessIsLinearInPosition) {
    const double alpha = 10.0 * M_PI / 180.0, L = 20.0, W = 20.0;
    const TriangleMesh wedge = test::wedge_mesh(L, W, alpha);
    const ThicknessResult r = run_thickness(wedge, options(50.0));
    double worst_ray = 0, worst_sphere = 0;
    size_t bottom = 0, top = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        const ThicknessPoint& p = r.points[i];
        if (p.vertex >= 0 || p.point.y < 3.0 || p.point.y > W - 3.0) continue;
        double s, ray_truth;
        if (p.normal.z < -0.999) {
            s = p.point.x;
            if (s > L - 2.0) continue;
            ray_truth = s * std::tan(alpha);
            ++bottom;
        } else if (p.normal.z > 0.98 && p.normal.x < 0) {
            s = p.point.x / std::cos(alpha);
            if (s > L / std::cos(alpha) - 2.0) continue;
            ray_truth = s * std::tan(alpha);
            ++top;
        } else {
            continue;
        }
        if (s < 0.5) continue;
        const double sphere_truth = 2.0 * s * std::tan(0.5 * alpha);
        worst_ray = std::max(worst_ray, std::abs(r.ray[i] - ray_truth) / ray_truth);
        worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - sphere_truth) / sphere_truth);
    }
    std::printf("wedge 10 deg: %zu bottom + %zu top points; ray max rel. error %.2e, sphere %.2e\n", bottom, top, worst_ray,
                worst_sphere);
    EXPECT_GT(bottom, 5000u);
    EXPECT_GT(top, 5000u);
    EXPECT_LT(worst_ray, kRel);
    EXPECT_LT(worst_sphere, kRel);
    // The apex edge's two vertices are the thinnest (a hair inside the faces: 1e-3 of the way to
    // the largest face's centroid); the back corners are as thick as the back wall.
    for (uint32_t v : {0u, 4u}) {
        EXPECT_LT(r.vertex_ray[v], 0.02) << v;
        EXPECT_LT(r.vertex_sphere[v], 0.02) << v;
    }
    EXPECT_NEAR(r.vertex_ray[1], L * std::tan(alpha), 1e-3 * L);
}

// Thin regions and the verdict: the wedge is thinner than m (sphere method) within
// m / (2 tan(alpha / 2)) of its apex on both faces (a little less near the side faces, where the
// ball stops at their edges with the ray's x tan(alpha)): one region along the apex, its minimum
// at the apex edge; the shell passes 1.9 mm and fails 2.1 mm everywhere.
TEST(ThicknessMesh, RegionsAndVerdict) {
    const double alpha = 10.0 * M_PI / 180.0, L = 20.0, W = 20.0, m = 1.0;
    ThicknessOptions o = options(50.0);
    o.method = ThicknessMethod::sphere;
    o.min_wall_mm = m;
    const ThicknessResult r = run_thickness(test::wedge_mesh(L, W, alpha), o);
    ASSERT_TRUE(r.pass.has_value());
    EXPECT_FALSE(*r.pass);
    ASSERT_EQ(r.total_regions, 1u);
    const ThinRegion& g = r.regions[0];
    const double band = m / (2.0 * std::tan(0.5 * alpha));  // along each face from the apex
    const double expected_area = 2.0 * W * band;
    std::printf("wedge min wall %.1f: region %.2f mm^2 (closed form %.2f), min %.4f mm at x %.3f\n", m, g.area_mm2,
                expected_area, g.min_mm, g.min_at.x);
    EXPECT_NEAR(g.area_mm2, expected_area, 0.03 * expected_area);  // sampled area, ~30k points
    EXPECT_LT(g.min_at.x, 0.05);
    EXPECT_LT(g.min_mm, 0.02);
    EXPECT_NEAR(r.sphere_stats.thin_fraction * r.sphere_stats.area_mm2, expected_area, 0.03 * expected_area);

    const TriangleMesh shell = test::shell_mesh(Vec3f(0.f), 8.f, 10.f, 4);
    ThicknessOptions pass = options(20.0);
    pass.min_wall_mm = 1.9;
    const ThicknessResult rp = run_thickness(shell, pass);
    EXPECT_TRUE(rp.pass && *rp.pass);
    EXPECT_TRUE(rp.regions.empty());
    ThicknessOptions fail = pass;
    fail.min_wall_mm = 2.1;
    const ThicknessResult rf = run_thickness(shell, fail);
    EXPECT_TRUE(rf.pass && !*rf.pass);
    EXPECT_EQ(rf.total_regions, 2u);  // the outer and the inner sphere, not connected
    EXPECT_NEAR(rf.sphere_stats.thin_fraction, 1.0, 1e-12);
}

TEST(ThicknessMesh, RefusesWhatIsNotASolid) {
    TriangleMesh open = *test::box_mesh(Vec3f(0.f), Vec3f(1.f));
    open.triangles.pop_back();
    try {
        run_thickness(open, options(10.0));
        FAIL() << "an open mesh was measured";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not a closed surface"), std::string::npos) << e.what();
    }
    TriangleMesh twisted = *test::box_mesh(Vec3f(0.f), Vec3f(1.f));
    std::swap(twisted.triangles[0].y, twisted.triangles[0].z);
    EXPECT_THROW(run_thickness(twisted, options(10.0)), Error);
    EXPECT_THROW(run_thickness(TriangleMesh{}, options(10.0)), Error);

    // Inside out: turned, said so, measured as the box it is.
    TriangleMesh inverted = *test::box_mesh(Vec3f(0.f), Vec3f(4.f, 4.f, 1.f));
    for (Triangle& t : inverted.triangles) std::swap(t.y, t.z);
    const ThicknessResult r = run_thickness(inverted, options(10.0));
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().find("inside out"), std::string::npos);
    EXPECT_NEAR(r.ray_stats.p5, 1.0, 1e-4);

    // A hollow sphere whose inner wall is wound like an outer one (its volume still positive):
    // the inner piece is turned, and the wall reads its 2 mm.
    TriangleMesh hollow = *test::icosphere_mesh(Vec3f(0.f), 10.f, 4);
    const TriangleMesh inner = *test::icosphere_mesh(Vec3f(0.f), 8.f, 4);
    const uint32_t base = uint32_t(hollow.positions.size());
    hollow.positions.insert(hollow.positions.end(), inner.positions.begin(), inner.positions.end());
    for (const Triangle& t : inner.triangles) hollow.triangles.push_back(t + Triangle(base));
    const ThicknessResult h = run_thickness(hollow, options(10.0));
    ASSERT_FALSE(h.notes.empty());
    EXPECT_NE(h.notes.front().find("1 of 2 connected pieces"), std::string::npos) << h.notes.front();
    EXPECT_NEAR(h.ray_stats.p1, 2.0, 2e-2);
    EXPECT_NEAR(h.ray_stats.p99, 2.0, 2e-2);
}

}  // namespace
}  // namespace voxray
