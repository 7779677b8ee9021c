// Where the ray modes fail or meet degenerate data, with the behaviour pinned: NaN voxels,
// empty and constant volumes, a feature thinner than the step, and a camera inside the volume.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "ray_mode_util.h"
#include "test_volumes.h"

using namespace voxray;
using namespace voxray::test_modes;

namespace {

RenderDesc mode(RayMode m, std::optional<float> lo = 0.f, std::optional<float> hi = 100.f) {
    RenderDesc r;
    r.mode = m;
    r.window_lo = lo;
    r.window_hi = hi;
    return r;
}

Volume constant(double value, int n = 16) {
    return test_fields::sample_field(n, 1.0, VoxelType::f32, [=](const Vec3d&) { return value; });
}

const Vec3f kFrom(-100.f, 0.3f, 0.2f), kAlongX(1, 0, 0);

}  // namespace

TEST(RayModeFailure, MipIgnoresNanVoxels) {
    Volume v = test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d& p) { return p.x + 7.5; });
    for (int j = 0; j < 16; ++j)
        for (int k = 0; k < 16; ++k) v.set_value(5, j, k, std::numeric_limits<double>::quiet_NaN());
    v.update_range();
    ModeRig rig(mode_scene(mode(RayMode::mip)), std::move(v));
    const PixelSample s = rig.trace(kFrom, kAlongX);
    EXPECT_NEAR(s.rgba.r * 100.f, 15.f, 1e-4f) << "the NaN wall is skipped, the ramp's max remains";
    ModeRig minip(mode_scene(mode(RayMode::minip)), test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d& p) {
        return p.x < 0 ? std::numeric_limits<double>::quiet_NaN() : 40.0;
    }));
    EXPECT_NEAR(minip.trace(kFrom, kAlongX).rgba.r * 100.f, 40.f, 1e-4f);
}

TEST(RayModeFailure, AllNanVolumeShowsTheBackground) {
    for (RayMode m : {RayMode::mip, RayMode::minip, RayMode::average, RayMode::isosurface}) {
        ModeRig rig(mode_scene(mode(m)), constant(std::numeric_limits<double>::quiet_NaN()));
        const PixelSample s = rig.trace(kFrom, kAlongX);
        EXPECT_EQ(s.rgba, Vec4f(0.f)) << int(m);
    }
    ModeRig sum(mode_scene(mode(RayMode::sum)), constant(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_EQ(sum.trace(kFrom, kAlongX).rgba, Vec4f(0.f)) << "NaN segments add nothing";
}

TEST(RayModeFailure, EmptyVolumeShowsTheBackground) {
    // All zero, default window ([0, 0] widened to [0, 1]) and default iso (0): nothing shows.
    for (RayMode m : {RayMode::dvr, RayMode::mip, RayMode::minip, RayMode::sum, RayMode::average, RayMode::isosurface}) {
        RenderDesc r;
        r.mode = m;
        ModeRig rig(mode_scene(r), constant(0.0));
        const PixelSample s = rig.trace(kFrom, kAlongX);
        EXPECT_EQ(s.rgba, Vec4f(0.f)) << int(m);
    }
}

TEST(RayModeFailure, ConstantVolumeGivesItsValue) {
    for (RayMode m : {RayMode::mip, RayMode::minip, RayMode::average, RayMode::sum}) {
        ModeRig rig(mode_scene(mode(m)), constant(70.0));
        EXPECT_NEAR(rig.trace(kFrom, kAlongX).rgba.r, 0.7f, 1e-5f) << int(m);
    }
    // No sign change anywhere, so no surface, even with iso inside the (degenerate) range.
    RenderDesc r = mode(RayMode::isosurface);
    r.iso = 70.f;
    r.iso_set = true;
    ModeRig iso(mode_scene(r), constant(70.0));
    EXPECT_EQ(iso.trace(kFrom, kAlongX).rgba, Vec4f(0.f));
}

TEST(RayModeFailure, IsosurfaceMissesAOneVoxelSlabAtStepFour) {
    // f = 100 on the plane i = 16, 0 elsewhere: above iso 50 for |i - 16| < 0.5 only. A sample
    // falls in that unit interval on every ray at step <= 1, on one ray in four at step 4.
    auto slab = [] {
        return test_fields::sample_field(32, 1.0, VoxelType::f32, [](const Vec3d& p) {
            return std::abs(p.x - 0.5) < 0.25 ? 100.0 : 0.0;
        });
    };
    RenderDesc r = mode(RayMode::isosurface);
    r.iso = 50.f;
    r.iso_set = true;
    for (float step : {0.5f, 1.f, 4.f}) {
        ModeRig rig(mode_scene(r, step), slab());
        int hits = 0, bad = 0;
        const int n = 64;
        for (int i = 0; i < n; ++i) {
            const float offset = 4.f * float(i) / float(n);
            const PixelSample s = rig.trace(Vec3f(-100.f + offset, 0.3f, 0.2f), kAlongX);
            if (!std::isfinite(s.depth)) continue;
            ++hits;
            // f = 50 on both faces, x = 0 and x = 1: either is a correct first crossing of the
            // sampled data (at step 4 a sample landing exactly on the back face finds it).
            const float err = std::min(std::abs(s.depth - (100.f - offset)), std::abs(s.depth - (101.f - offset)));
            if (err > 0.05f) {
                ++bad;
                std::printf("slab step %.1f offset %.3f: hit error %.3f voxel\n", step, offset, err);
            }
        }
        std::printf("slab step %.1f: %d of %d rays hit\n", step, hits, n);
        if (step <= 1.f) EXPECT_EQ(hits, n);
        else EXPECT_NEAR(double(hits) / n, 0.25, 0.05);
        EXPECT_EQ(bad, 0) << "a hit, when there is one, is refined onto the face";
    }
}

TEST(RayModeFailure, CameraInsideTheVolume) {
    // From the centre of the sphere: the first sign change is the way out, at t = r.
    RenderDesc r = mode(RayMode::isosurface);
    r.iso = 50.f;
    r.iso_set = true;
    ModeRig iso(mode_scene(r), test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    const PixelSample s = iso.trace(Vec3f(0.f), Vec3f(0, 0.6f, -0.8f));
    EXPECT_NEAR(s.depth, 20.f, 0.05f);
    // Two-sided shading: the inner face is lit by the headlight (travelling -z) at cos = 0.8.
    EXPECT_NEAR(s.rgba.r, 0.8f, 0.03f);
    ModeRig mip(mode_scene(mode(RayMode::mip)), test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    EXPECT_NEAR(mip.trace(Vec3f(0.f), Vec3f(0, 0, 1)).rgba.r, 1.f, 1e-5f);
    RenderDesc dvr;
    ModeRig d(mode_scene(dvr), test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    const PixelSample sd = d.trace(Vec3f(0.f), Vec3f(0, 0, 1));
    EXPECT_GT(sd.rgba.a, 0.99f);
    EXPECT_LT(sd.depth, 1.f) << "opaque at once: the camera sits in material";
}
