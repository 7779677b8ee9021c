// The adaptive modes of seed 000 on a synthetic volume whose relevance sums and opacities are
// computed by hand. A slab: voxels at |z| <= 2 mm are 100, the rest 0 (1 mm grid centred on the
// origin), seen along -z by the rig of ../render_core/ray_mode_util.h (opacity > 0 above 45,
// unshaded here). Trilinear f exceeds 45 for index z in (5.45, 9.55): the samples at 5.5, 6,
// ..., 9.5 -- n = 9 relevant samples, f = 50 at the first and the last, 100 in between. The
// material is grey c = f / 100, so c = 0.5, 1 x 7, 0.5 front to back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../render_core/ray_mode_util.h"
#include "../render_core/test_volumes.h"
#include "voxray/integrator/relevance.h"

using namespace voxray;
using namespace voxray::test_modes;

namespace {

Volume slab(int n) {
    return test_fields::sample_field(n, 1.0, VoxelType::f32, [](const Vec3d& p) { return std::abs(p.z) <= 2.0 ? 100.0 : 0.0; });
}

SceneDesc slab_scene(RayMode mode, const RelevanceDesc& rel) {
    RenderDesc r;
    r.mode = mode;
    r.relevance = rel;
    SceneDesc d = mode_scene(r);
    d.volumes[0].shading = false;
    const Material black{Vec3f(0.f), 0.f, 1.f, 0.f, 1.f}, white{Vec3f(1.f), 0.f, 1.f, 0.f, 1.f};
    d.volumes[0].material = LinearMaterial({{0.f, black, 0.f, nullptr}, {100.f, white, 0.f, nullptr}});
    return d;
}

PixelSample trace_pixel(const ModeRig& rig, float x, float y) {
    Rng rng(1, 0, 0);
    SampleCounters c;
    return rig.integrator->trace(rig.camera->generate(x, y), rng, c);
}

// Hand: Σ_{i<9} T0 (1 - T0)^i c_i with c = 0.5, 1 x 7, 0.5, and alpha Σ T0 (1 - T0)^i = 1 - (1 - T0)^9.
double hand_grey(double t0) {
    double g = 0.0;
    for (int i = 0; i < 9; ++i) g += t0 * std::pow(1.0 - t0, i) * (i == 0 || i == 8 ? 0.5 : 1.0);
    return g;
}

}  // namespace

TEST(AdaptiveDvr, SlabRelevanceSumAndOpacityByHand) {
    RelevanceDesc rel;
    rel.t_max = 1.f;
    ModeRig rig(slab_scene(RayMode::adaptive_dvr, rel), slab(16));
    EXPECT_STREQ(rig.integrator->name(), "adaptive_dvr");
    const RelevanceMap m = relevance_map(rig.scene, *rig.camera);
    EXPECT_FLOAT_EQ(m.at(4, 4), 9.f);
    const PixelSample s = trace_pixel(rig, 4.5f, 4.5f);
    // T0 = 1/9: alpha 1 - (8/9)^9 = 0.653560584, grey 0.576352565.
    std::printf("n = %.3f; alpha %.9f (hand 0.653560584), grey %.9f (hand %.9f)\n", m.at(4, 4), s.rgba.a, s.rgba.r, hand_grey(1.0 / 9));
    EXPECT_NEAR(s.rgba.a, 0.653560584, 1e-6);
    EXPECT_NEAR(s.rgba.r, hand_grey(1.0 / 9), 1e-6);
    EXPECT_NEAR(hand_grey(1.0 / 9), 0.576352565, 1e-9);
    EXPECT_FLOAT_EQ(s.rgba.g, s.rgba.r);
    // The depth AOV is where the accumulated opacity reaches aov_threshold 0.5, as in DVR:
    // 1 - (8/9)^k >= 0.5 first at k = 6, the sample at index 7 (z = -0.5 mm, t = 100.5 mm).
    EXPECT_NEAR(s.depth, 100.5f, 1e-4f);
    EXPECT_EQ(trace_pixel(rig, 0.5f, 0.5f).rgba, Vec4f(0.f)) << "a ray that misses the grid";
}

TEST(AdaptiveDvr, TmaxBoundsTheOpacity) {
    RelevanceDesc rel;
    rel.t_max = 0.05f;  // below 1/9: every relevant sample gets 0.05
    ModeRig rig(slab_scene(RayMode::adaptive_dvr, rel), slab(16));
    const PixelSample s = trace_pixel(rig, 4.5f, 4.5f);
    std::printf("T_max 0.05: alpha %.9f (hand 1 - 0.95^9 = 0.369750590), grey %.9f (hand %.9f)\n", s.rgba.a, s.rgba.r, hand_grey(0.05));
    EXPECT_NEAR(s.rgba.a, 0.369750590, 1e-6);
    EXPECT_NEAR(s.rgba.r, hand_grey(0.05), 1e-6);
    rel.t_max = 0.2f;  // above 1/9: no effect
    ModeRig loose(slab_scene(RayMode::adaptive_dvr, rel), slab(16));
    EXPECT_NEAR(trace_pixel(loose, 4.5f, 4.5f).rgba.a, 0.653560584, 1e-6);
}

TEST(AdaptiveAdditive, AveragesTheRelevantColours) {
    // C = Σ c δ / n = (0.5 + 7 + 0.5) / 9 = 8/9 with full coverage.
    ModeRig rig(slab_scene(RayMode::adaptive_additive, RelevanceDesc{}), slab(16));
    EXPECT_STREQ(rig.integrator->name(), "adaptive_additive");
    const PixelSample s = trace_pixel(rig, 4.5f, 4.5f);
    std::printf("additive: grey %.9f (hand 8/9 = 0.888888889), alpha %.9f (hand 1)\n", s.rgba.r, s.rgba.a);
    EXPECT_NEAR(s.rgba.r, 8.0 / 9.0, 1e-6);
    EXPECT_NEAR(s.rgba.a, 1.0, 1e-6);
}

TEST(AdaptiveDvr, DownsampledMapIsUpsampledBilinearly) {
    // A 40^3 slab (x, y in [-19.5, 19.5]): the 4x4 map of an 8x8 film samples the rays at film
    // raster 1, 3, 5, 7, i.e. x = -24, -8, 8, 24 mm: the middle 2x2 hit (n = 9), the rim misses.
    RelevanceDesc rel;
    rel.t_max = 1.f;
    rel.downsample = 2;
    ModeRig rig(slab_scene(RayMode::adaptive_dvr, rel), slab(40));
    const RelevanceMap m = relevance_map(rig.scene, *rig.camera);
    ASSERT_EQ(m.width, 4);
    ASSERT_EQ(m.height, 4);
    EXPECT_FLOAT_EQ(m.at(1, 1), 9.f);
    EXPECT_FLOAT_EQ(m.at(2, 2), 9.f);
    EXPECT_FLOAT_EQ(m.at(0, 1), 0.f);
    // Pixel (4, 4): map raster (2.25, 2.25), all four neighbours 9: as the full map.
    EXPECT_NEAR(trace_pixel(rig, 4.5f, 4.5f).rgba.a, 0.653560584, 1e-6);
    // Pixel (2, 4): map raster (1.25, 2.25): 3/4 of the way from 0 to 9 -> n = 6.75, while the
    // ray itself (x = -12) meets 9 relevant samples: alpha = 1 - (1 - 1/6.75)^9 = 0.763801766.
    const float a = trace_pixel(rig, 2.5f, 4.5f).rgba.a;
    std::printf("downsample 2: pixel (2,4) alpha %.9f (hand 0.763801766)\n", a);
    EXPECT_NEAR(a, 0.763801766, 1e-6);
}

TEST(AdaptiveDvr, GaussianFilterIsAppliedToTheMap) {
    RelevanceDesc rel;
    ModeRig plain(slab_scene(RayMode::adaptive_dvr, rel), slab(16));
    rel.filter = RelevanceFilter::gaussian;
    rel.sigma = 0.7f;
    ModeRig blurred(slab_scene(RayMode::adaptive_dvr, rel), slab(16));
    const RelevanceMap want = gaussian_blur(relevance_map(plain.scene, *plain.camera), 0.7f);
    const RelevanceMap got = relevance_map(blurred.scene, *blurred.camera);
    ASSERT_EQ(got.sums.size(), want.sums.size());
    double worst = 0.0;
    for (size_t i = 0; i < got.sums.size(); ++i) worst = std::max(worst, double(std::abs(got.sums[i] - want.sums[i])));
    std::printf("filtered map vs blur of the unfiltered map: max |diff| %.3g\n", worst);
    EXPECT_LT(worst, 1e-5);
    EXPECT_LT(got.at(4, 4), 9.f) << "the slab's 2x2 footprint loses relevance to its rim";
    EXPECT_GT(got.at(2, 4), 0.f);
}
