// IsoField against analytic truth: a linear ramp (exact under trilinear reconstruction, also
// through a rotated, anisotropic grid) and a blurred sphere phantom.
#include <gtest/gtest.h>

#include <random>

#include "voxray/analysis/iso_field.h"
#include "voxray/volume/phantom/phantom.h"
#include "voxray/volume/volume.h"

namespace voxray {
namespace {

// value(world) = dot(slope, world) + offset, sampled on a rotated grid with uneven spacing.
struct Ramp {
    Vec3d slope{0.3, -0.2, 0.5};
    double offset = 10.0;
    double at(const Vec3d& w) const { return glm::dot(slope, w) + offset; }
};

Volume ramp_volume(const Ramp& ramp) {
    GridGeometry g;
    g.dims = Vec3i(20, 24, 18);
    g.spacing = Vec3d(0.8, 1.1, 1.5);
    g.origin = Vec3d(-7.0, -12.0, -11.0);
    const double c = std::cos(0.4), s = std::sin(0.4);
    g.direction = Mat3d(Vec3d(c, s, 0), Vec3d(-s, c, 0), Vec3d(0, 0, 1));  // columns: i, j, k axes
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                v.data<float>()[v.index(i, j, k)] = float(ramp.at(g.world_from_index(Vec3d(i, j, k))));
    v.update_range();
    return v;
}

Vec3d random_inside(const GridGeometry& g, std::mt19937& rng, double margin) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vec3d ijk;
    for (int a = 0; a < 3; ++a) ijk[a] = margin + u(rng) * (double(g.dims[a] - 1) - 2 * margin);
    return g.world_from_index(ijk);
}

TEST(IsoField, RampIsExactUnderTrilinear) {
    const Ramp ramp;
    const Volume v = ramp_volume(ramp);
    const IsoField field(v, SamplingDesc{}, 12.0f);
    std::mt19937 rng(7);
    for (int n = 0; n < 200; ++n) {
        const Vec3d p = random_inside(v.geometry(), rng, 0.0);
        ASSERT_TRUE(field.inside_grid(p));
        EXPECT_NEAR(field.value(p), ramp.at(p), 1e-4);
        const Vec3d g = field.gradient(p);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(g[a], ramp.slope[a], 1e-4);
        const auto q = field.project(p, 100.0);
        if (!q) continue;  // the foot point may lie outside the grid
        EXPECT_NEAR(ramp.at(*q), 12.0, 1e-4);
        // Newton along the exact gradient of a plane lands on the foot point.
        const Vec3d normal = glm::normalize(ramp.slope);
        const Vec3d foot = p - (ramp.at(p) - 12.0) / glm::length(ramp.slope) * normal;
        EXPECT_LT(glm::length(*q - foot), 1e-3);
    }
}

TEST(IsoField, RampCrossingAlongALine) {
    const Ramp ramp;
    const Volume v = ramp_volume(ramp);
    const IsoField field(v, SamplingDesc{}, 12.0f);
    std::mt19937 rng(3);
    int found = 0;
    for (int n = 0; n < 200; ++n) {
        const Vec3d p = random_inside(v.geometry(), rng, 1.0);
        const Vec3d dir = glm::normalize(Vec3d(0.2, -0.7, 0.4) + 0.3 * Vec3d(n % 3, n % 5, n % 7));
        const double exact = (12.0 - ramp.at(p)) / glm::dot(ramp.slope, dir);
        const auto s = field.crossing_along(p, dir, 30.0);
        if (s) {
            ++found;
            EXPECT_NEAR(*s, exact, 1e-3);
        } else {
            // Not found: the crossing is beyond max_s or outside the grid.
            EXPECT_TRUE(std::fabs(exact) > 30.0 || !field.inside_grid(p + exact * dir));
        }
    }
    EXPECT_GT(found, 50);
}

TEST(IsoField, OutsideTheGrid) {
    const Volume v = ramp_volume(Ramp{});
    const IsoField field(v, SamplingDesc{}, 12.0f);
    const Vec3d far(1000.0, 0.0, 0.0);
    EXPECT_FALSE(field.inside_grid(far));
    EXPECT_FALSE(field.project(far, 1.0).has_value());
}

PhantomSpec sphere_spec(VoxelType type) {
    PhantomSpec spec;
    spec.kind = PhantomKind::sphere;
    spec.dims = Vec3i(48);
    spec.type = type;
    spec.spacing = Vec3d(0.5);
    spec.blur_mm = 0.75;
    spec.background = 0;
    spec.material = 1000;
    spec.radius_mm = 8.0;
    return spec;
}

// Points near the sphere project onto value == iso, and land near the analytic radius (the
// blurred edge crosses the midpoint of background and material at the radius).
void check_sphere_projection(const SamplingDesc& sampling, double radius_tolerance_mm) {
    const Volume v = make_phantom(sphere_spec(VoxelType::u16));
    const IsoField field(v, sampling, 500.0f);
    std::mt19937 rng(11);
    std::normal_distribution<double> gauss;
    for (int n = 0; n < 200; ++n) {
        const Vec3d dir = glm::normalize(Vec3d(gauss(rng), gauss(rng), gauss(rng)));
        const Vec3d start = (8.0 + 0.6 * (n % 5 - 2) / 2.0) * dir;
        const auto q = field.project(start, 2.0);
        ASSERT_TRUE(q.has_value()) << "start " << start.x << " " << start.y << " " << start.z;
        EXPECT_LE(std::fabs(field.value(*q) - 500.0), field.tolerance());
        EXPECT_NEAR(glm::length(*q), 8.0, radius_tolerance_mm);
        const auto s = field.crossing_along(start, dir, 3.0);
        ASSERT_TRUE(s.has_value());
        EXPECT_NEAR(glm::length(start + *s * dir), 8.0, radius_tolerance_mm);
    }
}

TEST(IsoField, SphereTrilinear) { check_sphere_projection(SamplingDesc{}, 0.05); }

TEST(IsoField, SphereTricubicPrefiltered) {
    SamplingDesc s;
    s.reconstruction = Reconstruction::tricubic_bspline;
    s.prefilter = true;
    check_sphere_projection(s, 0.03);
}

}  // namespace
}  // namespace voxray
