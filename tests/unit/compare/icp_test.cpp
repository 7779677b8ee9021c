// align_icp against closed form: points of a known mesh moved by a known rigid (or scaled)
// motion must be moved back exactly, outliers or not; shapes that leave a motion free (a sphere,
// a plane) must converge without drifting along it.
#include <gtest/gtest.h>

#include <cstdio>

#include "../surface/test_meshes.h"
#include "voxray/analysis/compare/icp.h"
#include "voxray/analysis/compare/surface_samples.h"
#include "voxray/core/error.h"
#include "voxray/core/rng.h"

namespace voxray {
namespace {

struct Points {
    std::vector<Vec3d> points;
    std::vector<double> weights;  // area, mm^2
};

// `per_mm2` face points per mm^2, weighted by area (surface_samples.h); the vertices, which
// stand for no area, are left out.
Points sample(const TriangleMesh& mesh, double per_mm2) {
    Points out;
    for (const SurfaceSample& s : sample_surface(mesh, per_mm2)) {
        if (!(s.weight_mm2 > 0)) continue;
        out.points.push_back(s.point);
        out.weights.push_back(s.weight_mm2);
    }
    return out;
}

// A 24 x 16 x 10 mm block with a 8 x 6 x 6 mm bump on one top corner, far from the world origin
// as a CT mesh is: no symmetry, so every motion shows. The bump's faces overlap the block's
// (ICP needs planes, not a closed surface).
std::shared_ptr<TriangleMesh> notched_block() {
    const Vec3f at(100.f, -50.f, 30.f);
    auto m = test::box_mesh(at, at + Vec3f(24.f, 16.f, 10.f));
    const auto bump = test::box_mesh(at + Vec3f(16.f, 10.f, 10.f), at + Vec3f(24.f, 16.f, 16.f));
    const uint32_t base = uint32_t(m->positions.size());
    m->positions.insert(m->positions.end(), bump->positions.begin(), bump->positions.end());
    for (const Triangle& t : bump->triangles) m->triangles.push_back(t + base);
    return m;
}

// The motion world_from_source(p) = scale R (p - c) + c + translation of icp.h, with c the
// weighted centroid of the source.
struct Motion {
    Vec3d rotation_deg{0.0};
    Vec3d translation{0.0};
    double scale = 1.0;
};

Vec3d centroid(const Points& p) {
    Vec3d sum(0.0);
    double w = 0;
    for (size_t i = 0; i < p.points.size(); ++i) sum += p.weights[i] * p.points[i], w += p.weights[i];
    return sum / w;
}

// The source that `motion` carries onto `on_target`: source = R^T (q - c_q) / scale + c_q - t,
// whose own centroid is c_q - t (so the motion about it is the one asked for).
Points moved_away(const Points& on_target, const Motion& motion) {
    const Mat3d r = euler_rotation(motion.rotation_deg);
    const Vec3d c = centroid(on_target);
    Points out = on_target;
    for (Vec3d& p : out.points) p = glm::transpose(r) * (p - c) / motion.scale + c - motion.translation;
    return out;
}

// The largest distance between where the fit and the true motion put a source point.
double position_error(const IcpResult& fit, const Points& source, const Points& on_target) {
    double worst = 0;
    for (size_t i = 0; i < source.points.size(); ++i) {
        const Vec3d p = Vec3d(fit.transform * glm::dvec4(source.points[i], 1.0));
        worst = std::max(worst, glm::length(p - on_target.points[i]));
    }
    return worst;
}

void print(const char* what, const IcpResult& r, double error_mm) {
    std::printf("%s: %s; %zu pairs, rms %.3g -> %.3g mm, rotation (%.6f, %.6f, %.6f) deg, translation (%.6f, %.6f, "
                "%.6f) mm, scale %.7f, worst point error %.3g mm\n",
                what, r.message.c_str(), r.pairs, r.rms_before_mm, r.rms_after_mm, r.rotation_deg.x, r.rotation_deg.y,
                r.rotation_deg.z, r.translation.x, r.translation.y, r.translation.z, r.scale, error_mm);
}

const Motion kRigid{{3.0, 2.0, -4.0}, {1.5, -0.7, 2.0}, 1.0};

// Moves the mesh's samples away by `motion`, aligns them back, and checks that the fit is the
// motion: angles to 1e-3 degrees, positions to 1e-4 mm, residual ~0.
IcpResult expect_recovered(const char* what, const std::shared_ptr<TriangleMesh>& mesh, const Motion& motion,
                           const IcpOptions& options = {}) {
    const MeshBvh target(mesh);
    const Points on_target = sample(*mesh, 4.0);
    const Points source = moved_away(on_target, motion);
    const IcpResult r = align_icp(source.points, source.weights, target, options);
    const double error = position_error(r, source, on_target);
    print(what, r, error);
    EXPECT_TRUE(r.converged) << r.message;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(r.rotation_deg[a], motion.rotation_deg[a], 1e-3) << "axis " << a;
        EXPECT_NEAR(r.translation[a], motion.translation[a], 1e-4) << "axis " << a;
    }
    EXPECT_NEAR(r.scale, motion.scale, 1e-6);
    EXPECT_LT(error, 1e-4);
    EXPECT_LT(r.rms_after_mm, 1e-5);
    EXPECT_GT(r.rms_before_mm, 0.1);
    EXPECT_EQ(r.pairs, source.points.size());
    return r;
}

TEST(IcpEuler, AnglesRoundTrip) {
    const Vec3d angles(3.0, -72.0, 135.0);
    const Vec3d back = euler_angles_deg(euler_rotation(angles));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], angles[a], 1e-9);
    // About x first: Rx(90) takes y to z, then Rz(90) takes z to z.
    const Vec3d y = euler_rotation(Vec3d(90.0, 0.0, 90.0)) * Vec3d(0, 1, 0);
    EXPECT_NEAR(glm::length(y - Vec3d(0, 0, 1)), 0.0, 1e-12);
}

TEST(IcpRigid, RecoversAKnownMotionOfANotchedBlock) { expect_recovered("notched block", notched_block(), kRigid); }

TEST(IcpRigid, RecoversAKnownMotionOfAPlainBox) {
    // Sides all different: only the box's discrete symmetries, far beyond a few degrees.
    expect_recovered("box", test::box_mesh(Vec3f(-12.f, -8.f, -5.f), Vec3f(12.f, 8.f, 5.f)), kRigid);
}

TEST(IcpScaled, RecoversAKnownScaledMotion) {
    Motion scaled = kRigid;
    scaled.scale = 1.02;
    IcpOptions options;
    options.scale = true;
    expect_recovered("notched block, scaled", notched_block(), scaled, options);

    // Without the scale option the 2% stays as residual: the fit is rigid.
    const auto mesh = notched_block();
    const MeshBvh target(mesh);
    const Points source = moved_away(sample(*mesh, 4.0), scaled);
    const IcpResult rigid = align_icp(source.points, source.weights, target);
    std::printf("rigid fit of the scaled block: %s; rms %.3g mm\n", rigid.message.c_str(), rigid.rms_after_mm);
    EXPECT_DOUBLE_EQ(rigid.scale, 1.0);
    EXPECT_GT(rigid.rms_after_mm, 0.01);
}

TEST(IcpRigid, IgnoresTenPercentOutliers) {
    const auto mesh = notched_block();
    const MeshBvh target(mesh);
    Points on_target = sample(*mesh, 4.0);
    const size_t inliers = on_target.points.size();
    Points source = moved_away(on_target, kRigid);
    // One in ten extra points, off the surface away from the centroid: half within search_mm
    // (5-15 mm, paired and to be rejected), half beyond it (50-100 mm, never paired).
    const Vec3d c = centroid(on_target);
    Rng rng(3, 0, 0);
    for (size_t i = 0; i < inliers / 10; ++i) {
        const size_t k = size_t(rng.uniform() * inliers);
        const Vec3d out = glm::normalize(source.points[k] - (c - kRigid.translation));
        const double away = i % 2 ? 5.0 + 10.0 * rng.uniform() : 50.0 + 50.0 * rng.uniform();
        source.points.push_back(source.points[k] + away * out);
        source.weights.push_back(source.weights[k]);
    }
    const IcpResult r = align_icp(source.points, source.weights, target);
    source.points.resize(inliers);
    // The motion is about the centroid of all points, outliers included: compare positions.
    const double error = position_error(r, source, on_target);
    print("notched block, 10% outliers", r, error);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_LT(error, 1e-4);
    EXPECT_LT(r.rms_after_mm, 1e-5);
    EXPECT_LE(r.pairs, inliers);
}

TEST(IcpRigid, IdentityConvergesAtOnce) {
    const auto mesh = notched_block();
    const MeshBvh target(mesh);
    const Points on_target = sample(*mesh, 4.0);
    const IcpResult r = align_icp(on_target.points, on_target.weights, target);
    print("identity", r, position_error(r, on_target, on_target));
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.iterations, 2);
    EXPECT_LT(position_error(r, on_target, on_target), 1e-5);
}

TEST(IcpRigid, SphereConvergesWithoutBlowingUp) {
    // A sphere pins down translation only; rotation about its centre is held by the icosphere's
    // facets alone (weakly: a facet spans ~3 degrees). Shifted, its own samples come back exactly;
    // turned by 5 degrees as well, the fit slides to a local minimum of the facets (its rotation
    // is no truth), where undamped steps would jitter as points trade facets; it must stay
    // finite, with the centre in place and a residual below the chord error. Whether it meets
    // the 1e-5 mm stopping rule there within 60 iterations depends on the build's rounding (it
    // does at -O3 -march=native, not under the sanitizer build): required for the shift only.
    const Vec3f center(20.f, -10.f, 5.f);
    const auto mesh = test::icosphere_mesh(center, 15.f, 4);
    const MeshBvh target(mesh);
    const Points on_target = sample(*mesh, 2.0);
    const double chord = test::chord_error(*mesh, center, 15.f);
    const Vec3d shift(0.8, -0.5, 0.3);
    for (const Motion& motion : {Motion{Vec3d(0.0), shift, 1.0}, Motion{Vec3d(5.0, 0.0, 0.0), shift, 1.0}}) {
        const Points source = moved_away(on_target, motion);
        const IcpResult r = align_icp(source.points, source.weights, target);
        print(motion.rotation_deg.x == 0.0 ? "icosphere, shifted" : "icosphere, shifted and turned", r,
              position_error(r, source, on_target));
        if (motion.rotation_deg.x == 0.0) EXPECT_TRUE(r.converged) << r.message;
        for (int a = 0; a < 3; ++a) {
            EXPECT_TRUE(std::isfinite(r.rotation_deg[a]));
            EXPECT_LT(std::abs(r.rotation_deg[a]), 10.0);
            EXPECT_NEAR(r.translation[a], motion.translation[a], chord);
        }
        EXPECT_LT(r.rms_after_mm, chord);
    }
}

TEST(IcpRigid, PlaneKeepsItsFreeMotionsStill) {
    // A plane fixes the offset along its normal and two tilts; sliding in the plane and turning
    // about the normal are free, and the regulariser must leave them at zero, not at round-off.
    auto plane = std::make_shared<TriangleMesh>();
    plane->positions = {{-30, -30, 4}, {30, -30, 4}, {30, 30, 4}, {-30, 30, 4}};
    plane->triangles = {{0, 1, 2}, {0, 2, 3}};
    const MeshBvh target(plane);
    Points source;
    Rng rng(5, 0, 0);
    for (int i = 0; i < 2000; ++i) {
        source.points.emplace_back(40.0 * rng.uniform() - 20.0, 40.0 * rng.uniform() - 20.0, 6.5);
        source.weights.push_back(1.0);
    }
    const IcpResult r = align_icp(source.points, source.weights, target);
    print("plane", r, 0.0);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.translation.z, -2.5, 1e-6);
    EXPECT_NEAR(r.translation.x, 0.0, 1e-6);
    EXPECT_NEAR(r.translation.y, 0.0, 1e-6);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.rotation_deg[a], 0.0, 1e-5);
}

TEST(IcpRigid, SaysWhyWhenNothingPairs) {
    const MeshBvh target(notched_block());
    const std::vector<Vec3d> far = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
    const IcpResult r = align_icp(far, {}, target);
    std::printf("%s\n", r.message.c_str());
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.pairs, 0u);
    EXPECT_NE(r.message.find("within 20 mm"), std::string::npos);
    EXPECT_EQ(r.transform, Mat4d(1.0));
}

TEST(IcpRigid, RejectsMismatchedWeights) {
    const MeshBvh target(notched_block());
    try {
        align_icp({{0, 0, 0}, {1, 1, 1}}, {1.0}, target);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("expected one weight per source point (2), got 1"), std::string::npos);
    }
}

}  // namespace
}  // namespace voxray
