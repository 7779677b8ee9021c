// Depth cueing against its closed form (include/voxray/integrator/depth_cue.h).
#include <gtest/gtest.h>

#include "ray_mode_util.h"
#include "test_volumes.h"
#include "voxray/integrator/depth_cue.h"

using namespace voxray;
using namespace voxray::test_modes;

TEST(DepthCue, WeightsFollowTheClosedForm) {
    DepthCueDesc e{DepthCueMode::exponential, 0.05f, 10.f, 0.f};
    EXPECT_FLOAT_EQ(depth_cue_weight(e, 5.f), 1.f);
    EXPECT_FLOAT_EQ(depth_cue_weight(e, 30.f), std::exp(-0.05f * 20.f));
    DepthCueDesc l{DepthCueMode::linear, 0.f, 10.f, 50.f};
    EXPECT_FLOAT_EQ(depth_cue_weight(l, 0.f), 1.f);
    EXPECT_FLOAT_EQ(depth_cue_weight(l, 20.f), 0.75f);
    EXPECT_FLOAT_EQ(depth_cue_weight(l, 80.f), 0.f);
    EXPECT_FLOAT_EQ(depth_cue_weight(DepthCueDesc{}, 1e6f), 1.f);
}

TEST(DepthCue, IsosurfaceHitFadesTowardsTheBackground) {
    RenderDesc r;
    r.mode = RayMode::isosurface;
    r.iso = 50.f;
    r.iso_set = true;
    SceneDesc plain = mode_scene(r);
    r.depth_cue = DepthCueDesc{DepthCueMode::exponential, 0.02f, 60.f, 0.f};
    SceneDesc cued = mode_scene(r);
    plain.film.background = cued.film.background = Vec3f(0.2f, 0.4f, 0.8f);
    ModeRig a(plain, test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    ModeRig b(cued, test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    const Vec3f o(3.f, 4.f, 100.f), d(0, 0, -1);
    const PixelSample s0 = a.trace(o, d), s1 = b.trace(o, d);
    const float w = std::exp(-0.02f * (s0.depth - 60.f));
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(s1.rgba[c], w * s0.rgba[c] + (1.f - w) * plain.film.background[c], 1e-5f);
    EXPECT_FLOAT_EQ(s1.depth, s0.depth);
}

TEST(DepthCue, DvrBeyondTheLinearEndShowsOnlyTheBackgroundColour) {
    RenderDesc r;
    r.depth_cue = DepthCueDesc{DepthCueMode::linear, 0.f, 10.f, 20.f};  // every sample lies beyond 20 mm
    SceneDesc desc = mode_scene(r);
    desc.film.background = Vec3f(0.5f, 0.25f, 1.f);
    ModeRig rig(desc, test_fields::sphere_volume(64, 1.0, 20.0, 3.0));
    const PixelSample s = rig.trace(Vec3f(0.f, 0.f, 100.f), Vec3f(0, 0, -1));
    ASSERT_GT(s.rgba.a, 0.9f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.rgba[c], s.rgba.a * desc.film.background[c], 1e-5f);
}
