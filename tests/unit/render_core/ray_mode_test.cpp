// The projection modes against hand-computed values: a ramp f = i (index along x, 16 voxels of
// 1 mm) seen along +x. The ray enters at t = 92.5 mm and leaves at 107.5 mm; at step 0.5 its
// samples are f = 0, 0.5, ..., 15, so max = 15, min = 0, mean = 7.5, and the integral of f ds
// is 15^2 / 2 = 112.5 (trapezoid rule: exact for a ramp).
#include <gtest/gtest.h>

#include "ray_mode_util.h"
#include "test_volumes.h"
#include "voxray/volume/sampler.h"

using namespace voxray;
using namespace voxray::test_modes;

namespace {

Volume ramp_x() {
    return test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d& p) { return p.x + 7.5; });
}

// The projected value: grey over the window [0, 1000] read back as value.
float projected(RayMode mode, SumNormalisation norm = SumNormalisation::length, float step = 0.5f) {
    RenderDesc r;
    r.mode = mode;
    r.window_lo = 0.f;
    r.window_hi = 1000.f;
    r.normalisation = norm;
    ModeRig rig(mode_scene(r, step), ramp_x());
    const PixelSample s = rig.trace(Vec3f(-100.f, 0.3f, 0.2f), Vec3f(1, 0, 0));
    EXPECT_FLOAT_EQ(s.rgba.r, s.rgba.a) << "grey is premultiplied coverage";
    return s.rgba.r * 1000.f;
}

}  // namespace

TEST(RayModes, MipOfRampIsItsLastValue) { EXPECT_NEAR(projected(RayMode::mip), 15.f, 1e-4f); }

TEST(RayModes, MinipOfRampIsItsFirstValue) { EXPECT_NEAR(projected(RayMode::minip), 0.f, 1e-4f); }

TEST(RayModes, AverageOfRampIsItsMidValue) { EXPECT_NEAR(projected(RayMode::average), 7.5f, 1e-4f); }

TEST(RayModes, SumOfRampIsItsExactIntegral) {
    EXPECT_NEAR(projected(RayMode::sum, SumNormalisation::none), 112.5f, 1e-3f);
    EXPECT_NEAR(projected(RayMode::sum, SumNormalisation::length), 7.5f, 1e-4f);
    EXPECT_NEAR(projected(RayMode::sum, SumNormalisation::max), 112.5f / (15.f * std::sqrt(3.f)), 1e-4f);
    // The end segments make the integral independent of the step (0.7 does not divide 15).
    EXPECT_NEAR(projected(RayMode::sum, SumNormalisation::none, 0.7f), 112.5f, 1e-3f);
}

TEST(RayModes, MipSkippingMatchesBruteForce) {
    // A noisy volume with one bright voxel: skipping cells whose max is below the running
    // maximum must not change the answer, and must skip something.
    Volume v = test_fields::sample_field(40, 1.0, VoxelType::f32, [](const Vec3d& p) {
        return 10.0 + 5.0 * std::sin(0.7 * p.x) * std::cos(0.4 * p.y + 0.3 * p.z);
    });
    v.set_value(5, 20, 20, 90.0);
    v.set_value(35, 5, 5, 95.0);  // off the ray: the volume's max is not reached, no early stop
    v.update_range();
    RenderDesc r;
    r.mode = RayMode::mip;
    r.window_lo = 0.f;
    r.window_hi = 100.f;
    ModeRig rig(mode_scene(r), std::move(v));
    const Vec3f o(-100.f, 0.5f, 0.5f), d(1, 0, 0);
    Rng rng(1, 0, 0);
    SampleCounters c;
    const PixelSample s = rig.integrator->trace(Ray{o, d}, rng, c);
    // Brute force along the same sample grid t_k = 0.5 k.
    const Sampler<float> sampler(rig.scene.volumes[0].volume);
    const GridGeometry& g = rig.scene.volumes[0].volume.geometry();
    float best = -1e30f;
    for (int k = 0; k < 400; ++k) {
        const float t = 0.5f * float(k);
        const Vec3d idx = g.index_from_world(Vec3d(o + t * d));
        if (idx.x < 0 || idx.x > 39) continue;
        best = std::max(best, sampler.value(Vec3f(idx)));
    }
    EXPECT_NEAR(s.rgba.r * 100.f, best, 1e-3f);
    EXPECT_GT(c.skipped_cells, 0u) << "after the bright voxel every later cell on the ray has a lower max";
}
