// First-hit isosurface against the exact ray-sphere distance. The volume is the analytic
// sphere of test_volumes.h (radius 20 mm, 1 mm voxels, linear partial-volume edge 3 mm wide):
// iso 50 lies on the sphere to within the trilinear reconstruction error. Rays run down -z
// from z = 100 over a grid of (x, y) inside 0.9 r; the exact hit is 100 - sqrt(r^2 - x^2 - y^2).
#include <gtest/gtest.h>

#include <cstdio>

#include "ray_mode_util.h"
#include "test_volumes.h"

using namespace voxray;
using namespace voxray::test_modes;

namespace {

constexpr double kR = 20.0;

struct HitError {
    double mean = 0, max = 0;
    int missed = 0;
};

HitError sphere_hit_error(Refinement refinement, float step, int refine_steps = 4) {
    RenderDesc r;
    r.mode = RayMode::isosurface;
    r.iso = 50.f;
    r.iso_set = true;
    r.refinement = refinement;
    r.refine_steps = refine_steps;
    ModeRig rig(mode_scene(r, step), test_fields::sphere_volume(64, 1.0, kR, 3.0));
    HitError e;
    int n = 0;
    for (double y = -0.9 * kR; y <= 0.9 * kR; y += 1.37)
        for (double x = -0.9 * kR; x <= 0.9 * kR; x += 1.13) {
            const double rho2 = x * x + y * y;
            if (rho2 > 0.81 * kR * kR) continue;
            const PixelSample s = rig.trace(Vec3f(float(x), float(y), 100.f), Vec3f(0, 0, -1));
            if (!std::isfinite(s.depth)) { ++e.missed; continue; }
            const double err = std::abs(double(s.depth) - (100.0 - std::sqrt(kR * kR - rho2)));  // voxels = mm here
            e.mean += err;
            e.max = std::max(e.max, err);
            ++n;
        }
    e.mean /= std::max(1, n);
    return e;
}

}  // namespace

TEST(Isosurface, RefinementBeatsFirstSampleOnTheSphere) {
    for (float step : {0.5f, 1.f, 2.f}) {
        const HitError none = sphere_hit_error(Refinement::none, step);
        const HitError bis = sphere_hit_error(Refinement::bisection, step);
        const HitError sec = sphere_hit_error(Refinement::secant, step);
        std::printf("isosurface hit error, step %.2f voxel (mean / max, voxels): none %.4f / %.4f, "
                    "bisection(4) %.4f / %.4f, secant(4) %.4f / %.4f\n",
                    step, none.mean, none.max, bis.mean, bis.max, sec.mean, sec.max);
        EXPECT_EQ(none.missed + bis.missed + sec.missed, 0);
        EXPECT_LT(bis.mean, none.mean);
        EXPECT_LT(sec.mean, none.mean);
        // Secant converges to the reconstruction's own error (~0.03 voxel, independent of the
        // step); bisection(4) leaves a bracket of step / 16, so it meets 0.05 voxel at the
        // default step 0.5 and degrades in proportion above it.
        EXPECT_LT(sec.max, 0.05) << "step " << step;
        EXPECT_LT(bis.max, step <= 0.5f ? 0.05 : 0.03 + step / 32.0 + 1e-3) << "step " << step;
        // Unrefined, the hit is the first sample inside: at most one step late.
        EXPECT_LT(none.max, step + 0.05);
    }
}

TEST(Isosurface, SecantWithoutStepsIsLinearInterpolation) {
    const HitError lin = sphere_hit_error(Refinement::secant, 1.f, 0);
    const HitError none = sphere_hit_error(Refinement::none, 1.f);
    EXPECT_LT(lin.mean, 0.25 * none.mean);
}

TEST(Isosurface, NormalAndShadingAtTheHit) {
    RenderDesc r;
    r.mode = RayMode::isosurface;
    r.iso = 50.f;
    r.iso_set = true;
    ModeRig rig(mode_scene(r), test_fields::sphere_volume(64, 1.0, kR, 3.0));
    // Headlight down -z, white diffuse material: colour = cos(normal, view) = sqrt(r^2-rho^2)/r.
    const double x = 8.0, y = -5.0;
    const PixelSample s = rig.trace(Vec3f(float(x), float(y), 100.f), Vec3f(0, 0, -1));
    const double cosine = std::sqrt(kR * kR - x * x - y * y) / kR;
    EXPECT_NEAR(s.rgba.r, cosine, 0.02);
    EXPECT_FLOAT_EQ(s.rgba.a, 1.f);
    EXPECT_NEAR(s.normal.z, cosine, 0.02);
    EXPECT_EQ(s.object_id, rig.scene.volumes[0].object_id);
}
