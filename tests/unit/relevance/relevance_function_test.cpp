// Every relevance function of seed 000 §IV on analytic fields, as a ray's relevance sum on the
// map (pass 1). The rig (../render_core/ray_mode_util.h): a 16^3 grid of 1 mm centred on the
// origin, an orthographic 8x8 view along -z of 64 mm; map pixel (4, 4) is the ray at x = +4,
// (3, 4) the ray at x = -4. Each crosses z in [-7.5, 7.5] with 31 samples at step 0.5 mm.
#include <gtest/gtest.h>

#include <cstdio>

#include "../render_core/ray_mode_util.h"
#include "../render_core/test_volumes.h"
#include "voxray/integrator/relevance.h"
#include "voxray/volume/sampler.h"

using namespace voxray;
using namespace voxray::test_modes;

namespace {

RelevanceMap map_of(RelevanceFunction f, Volume v, float t1 = 0.5f, float t2 = 0.05f) {
    RenderDesc r;
    r.mode = RayMode::adaptive_dvr;
    r.relevance.function = f;
    r.relevance.gradient_threshold = t1;
    r.relevance.laplacian_threshold = t2;
    ModeRig rig(mode_scene(r), std::move(v));
    return relevance_map(rig.scene, *rig.camera);
}

Volume field(double (*f)(double)) {
    return test_fields::sample_field(16, 1.0, VoxelType::f32, [f](const Vec3d& p) { return f(p.x); });
}

double ramp(double x) { return x; }
double kinked(double x) { return x < 0.0 ? x : 3.0 * x; }  // slope 1, then 3: max voxel gradient 3
double quadratic(double x) { return x * x; }               // Laplacian 2; gradient 2x, max voxel 14

void expect_sums(const RelevanceMap& m, const char* what, double left, double right) {
    std::printf("%-34s n(x=-4) = %.6f (hand %.6f), n(x=+4) = %.6f (hand %.6f)\n", what, m.at(3, 4), left, m.at(4, 4), right);
    EXPECT_NEAR(m.at(3, 4), left, 1e-4) << what;
    EXPECT_NEAR(m.at(4, 4), right, 1e-4) << what;
    EXPECT_EQ(m.at(0, 0), 0.f) << what << ": a ray that misses the grid";
}

}  // namespace

TEST(RelevanceFunctions, TagsOnInputs) {
    RelevanceDesc d;
    d.gradient_threshold = 0.3f;
    d.laplacian_threshold = 0.2f;
    auto rel = [&](auto tag, float a, float g, float l) { return relevance(tag, d, RelevanceInputs{a, g, l}); };
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::binary>{}, 0.f, 1.f, 1.f), 0.f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::binary>{}, 0.01f, 0.f, 0.f), 1.f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::gradient>{}, 0.f, 0.42f, 0.f), 0.42f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::gradient_threshold>{}, 0.f, 0.3f, 0.f), 0.f);  // strictly above t
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::gradient_threshold>{}, 0.f, 0.31f, 0.f), 1.f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::laplacian>{}, 0.f, 0.f, 0.7f), 0.7f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::boundary>{}, 0.f, 0.5f, 0.1f), 1.f);
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::boundary>{}, 0.f, 0.5f, 0.2f), 0.f);  // |Laplacian| not below t2
    EXPECT_EQ(rel(RelevanceTag<RelevanceFunction::boundary>{}, 0.f, 0.2f, 0.0f), 0.f);  // gradient not above t1
    EXPECT_STREQ(name_of(RelevanceFunction::gradient_threshold), "gradient_threshold");
}

TEST(RelevanceFunctions, LaplacianOfAQuadraticIsExact) {
    // f = i^2 + 2 j^2 on a grid of spacing (2, 1, 1) mm: in world terms f = x^2/4 + 2 y^2, so
    // the Laplacian is 1/2 + 4 = 4.5 per mm^2 anywhere in the interior, also between voxels
    // (trilinear interpolation commutes with whole-voxel shifts).
    GridGeometry g;
    g.dims = Vec3i(12);
    g.spacing = Vec3d(2.0, 1.0, 1.0);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 12; ++i) v.set_value(i, j, k, double(i * i + 2 * j * j));
    const Sampler<float> s(v);
    const Vec3f inv2(0.25f, 1.f, 1.f);
    for (const Vec3f p : {Vec3f(5.3f, 6.7f, 4.2f), Vec3f(2.f, 3.f, 4.f), Vec3f(8.9f, 1.1f, 10.f)}) {
        const float l = laplacian_at(s, p, inv2);
        std::printf("Laplacian at (%.1f, %.1f, %.1f) = %.6f (hand 4.5)\n", p.x, p.y, p.z, l);
        EXPECT_NEAR(l, 4.5f, 2e-3f);
    }
}

TEST(RelevanceFunctions, LaplacianWeighsEachAxisByItsOwnSpacing) {
    // Every axis its own curvature and weight, so any axis or weight mix-up reads a value of its
    // own: f = i^2 + 2 j^2 + 3 k^2 at spacing (2, 1, 0.5) mm is x^2/4 + 2 y^2 + 12 z^2 in world
    // terms, Laplacian 0.5 + 4 + 24 = 28.5; weights (1, 1, 1) give 12, x weighted 1 gives 30,
    // the lanes reversed 13.5. The weights are read through volatile so the compiler cannot
    // fold them (the test runs in the release build, -O3 -march=native).
    GridGeometry g;
    g.dims = Vec3i(12);
    g.spacing = Vec3d(2.0, 1.0, 0.5);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 12; ++i) v.set_value(i, j, k, double(i * i + 2 * j * j + 3 * k * k));
    const Sampler<float> s(v);
    volatile float w[3] = {0.25f, 1.f, 4.f};
    const Vec3f inv2(w[0], w[1], w[2]);
    for (const Vec3f p : {Vec3f(5.3f, 6.7f, 4.2f), Vec3f(2.f, 3.f, 4.f), Vec3f(8.9f, 1.1f, 9.5f)}) {
        const float l = laplacian_at(s, p, inv2);
        std::printf("Laplacian at (%.1f, %.1f, %.1f) = %.6f (hand 28.5)\n", p.x, p.y, p.z, l);
        EXPECT_NEAR(l, 28.5f, 1e-2f);
    }
}

TEST(RelevanceFunctions, GradientMagnitudeOfALinearRamp) {
    // f = x: |grad f| = 1 everywhere = the largest voxel gradient, so every sample has δ = 1.
    expect_sums(map_of(RelevanceFunction::gradient, field(ramp)), "gradient, ramp", 31.0, 31.0);
    // Slope 1 then 3: δ = 1/3 on the left, 1 on the right.
    expect_sums(map_of(RelevanceFunction::gradient, field(kinked)), "gradient, kinked ramp", 31.0 / 3.0, 31.0);
    // f = x^2: |grad f| = 2|x| = 8 at x = +-4; the largest voxel gradient is the one-sided
    // difference at the face, 7.5^2 - 6.5^2 = 14.
    expect_sums(map_of(RelevanceFunction::gradient, field(quadratic)), "gradient, quadratic", 31.0 * 8 / 14, 31.0 * 8 / 14);
}

TEST(RelevanceFunctions, ThresholdedGradient) {
    expect_sums(map_of(RelevanceFunction::gradient_threshold, field(kinked), 0.5f), "gradient > 0.5, kinked", 0.0, 31.0);
    expect_sums(map_of(RelevanceFunction::gradient_threshold, field(kinked), 0.2f), "gradient > 0.2, kinked", 31.0, 31.0);
}

TEST(RelevanceFunctions, LaplacianOfAQuadraticOnTheMap) {
    // Laplacian 2 = the largest interior voxel Laplacian: δ = 1; a ramp has none.
    expect_sums(map_of(RelevanceFunction::laplacian, field(quadratic)), "laplacian, quadratic", 31.0, 31.0);
    expect_sums(map_of(RelevanceFunction::laplacian, field(kinked)), "laplacian, kinked ramp (0 off the kink)", 0.0, 0.0);
}

TEST(RelevanceFunctions, BoundaryNeedsGradientAndNoLaplacian) {
    // Kinked ramp: Laplacian 0 off the kink; gradient 1/3 (left) fails t1 = 0.5, 1 (right) passes.
    expect_sums(map_of(RelevanceFunction::boundary, field(kinked), 0.5f, 0.05f), "boundary, kinked ramp", 0.0, 31.0);
    // Quadratic: gradient 8/14 > 0.5 but |Laplacian| = 1 (normalised) is not below t2.
    expect_sums(map_of(RelevanceFunction::boundary, field(quadratic), 0.5f, 0.05f), "boundary, quadratic", 0.0, 0.0);
}

TEST(AdaptiveDvr, WeightedRelevanceKeepsThePrintedPowerForm) {
    // Seed eq. 3 read as T0 (1 - T0)^(Σ_{j<i} δ(j)) (docs/seed-readings.md), not the product
    // Π (1 - T0 δ(j)); the two agree for binary δ only. Kinked ramp, ray at x = -4: 31 samples
    // of δ = 1/3, n = 31/3, T0 = 3/31. Power form: alpha = Σ_{i<31} (1/3) T0 (1 - T0)^(i/3)
    // = 0.629211485; the product form would give Σ (1/3) T0 (1 - T0/3)^i = 0.638135160.
    RenderDesc r;
    r.mode = RayMode::adaptive_dvr;
    r.relevance.function = RelevanceFunction::gradient;
    r.relevance.t_max = 1.f;
    SceneDesc d = mode_scene(r);
    d.volumes[0].shading = false;
    ModeRig rig(d, field(kinked));
    Rng rng(1, 0, 0);
    SampleCounters c;
    const float a = rig.integrator->trace(rig.camera->generate(3.5f, 4.5f), rng, c).rgba.a;
    std::printf("weighted δ: alpha %.9f (power form 0.629211485, product form 0.638135160)\n", a);
    EXPECT_NEAR(a, 0.629211485, 2e-6);
    EXPECT_GT(std::abs(a - 0.638135160), 5e-3);
}
