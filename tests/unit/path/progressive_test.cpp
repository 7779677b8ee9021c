// Progressive rendering (integrator/progressive.h): the half-buffer error estimate is an
// unbiased estimate of the variance of a pixel's mean (closed form on known values; a Monte
// Carlo check on synthetic samples), it tracks the true RMSE of a path-traced render against
// its converged reference, and the budgets stop where they say.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "../../render/image_compare.h"
#include "path_test_util.h"
#include "voxray/integrator/progressive.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

std::string source(const std::string& rel) { return std::string(VOXRAY_SOURCE_DIR) + "/" + rel; }

Film constant_film(float v) {
    Film f(2, 1, AovSet{});
    for (Vec4f& c : f.rgba) c = Vec4f(v, v, v, 1.f);
    return f;
}

}  // namespace

TEST(Progressive, HalfBufferVarianceOnKnownValues) {
    // Halves of 4 samples of mean 1.0 and 12 of mean 0.5: (a - b)^2 nA nB / (nA + nB)^2 =
    // 0.25 * 48 / 256 = 0.046875 per channel; the mean is (4 + 6) / 16 = 0.625.
    HalfBuffers h(2, 1);
    EXPECT_TRUE(std::isnan(h.relative_error()));
    h.add_pass(constant_film(1.0f), 4, 0);
    EXPECT_TRUE(std::isnan(h.relative_error())) << "one half says nothing about the noise";
    h.add_pass(constant_film(0.5f), 12, 1);
    EXPECT_NEAR(h.pixel_variance(0), 0.046875, 1e-12);
    EXPECT_NEAR(h.relative_error(), std::sqrt(0.046875) / 0.625, 1e-12);
    Film out(2, 1, AovSet{});
    h.resolve(out);
    EXPECT_NEAR(out.rgba[1].g, 0.625, 1e-7);
}

TEST(Progressive, HalfBufferVarianceIsUnbiased) {
    // Samples of variance 1 in passes of 4, 6 passes (3 per half): the estimated variance of the
    // 24-sample mean has expected value 1/24. Over 20000 pixels its mean has a standard error
    // of sqrt(2) / 24 / sqrt(20000) (a chi-square of 1 degree of freedom per pixel and channel,
    // averaged over 3 channels: smaller still); asserted within k = 4 of the larger bound.
    constexpr int kPixels = 20000, kPass = 4, kPasses = 6;
    std::mt19937_64 rng(42);
    std::normal_distribution<double> g(0.3, 1.0);
    HalfBuffers h(kPixels, 1);
    Film pass(kPixels, 1, AovSet{});
    for (int p = 0; p < kPasses; ++p) {
        for (Vec4f& c : pass.rgba) {
            glm::dvec3 m(0.0);
            for (int s = 0; s < kPass; ++s) m += glm::dvec3(g(rng), g(rng), g(rng));
            c = Vec4f(Vec3f(m / double(kPass)), 1.f);
        }
        h.add_pass(pass, kPass, p & 1);
    }
    double mean = 0;
    for (int i = 0; i < kPixels; ++i) mean += h.pixel_variance(size_t(i)) / kPixels;
    const double expected = 1.0 / (kPass * kPasses), se = std::sqrt(2.0) * expected / std::sqrt(double(kPixels));
    std::printf("mean estimated variance of the mean %.6f, expected %.6f, se %.6f\n", mean, expected, se);
    EXPECT_NEAR(mean, expected, 4 * se);
}

TEST(Progressive, ErrorEstimateMatchesTheTrueRmse) {
    // The heterogeneous scattering scene against its 65,536-spp reference (whose own noise adds
    // under 0.1 % to the RMSE at these sample counts). The estimate is the relative RMSE from the
    // render alone; the truth is sqrt(mean (render - reference)^2) / mean(reference).
    const test_images::LinearImage ref = test_images::read_exr(source("reference/path-heterogeneous.exr"));
    for (int spp : {16, 64}) {
        const PathRig rig(load_scene_file(source("tests/data/path/heterogeneous.toml"), {"film.seed=7", "film.spp=" + std::to_string(spp)}));
        Film film(rig.scene.desc.film.width, rig.scene.desc.film.height, AovSet{});
        RenderOptions o;
        o.quiet = true;
        const RenderStats s = render(rig.scene, film, o);
        double se = 0, value = 0;
        const size_t n = film.rgba.size();
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                const double d = double(film.rgba[i][c]) - ref.rgba[i][c];
                se += d * d / (3.0 * double(n));
                value += ref.rgba[i][c] / (3.0 * double(n));
            }
        const double truth = std::sqrt(se) / value;
        std::printf("%d spp: estimated relative RMSE %.4f, true %.4f (ratio %.3f), %zu passes\n", spp, s.error_estimate, truth,
                    s.error_estimate / truth, s.passes.size());
        EXPECT_EQ(s.passes.size(), size_t(spp / 4));
        EXPECT_EQ(s.stopped_by, "spp");
        EXPECT_GT(s.error_estimate / truth, 0.75);
        EXPECT_LT(s.error_estimate / truth, 1.33);
    }
}

TEST(Progressive, BudgetsStopWhereTheySay) {
    const std::string scene = source("tests/data/path/heterogeneous.toml");
    // Noise: stops at the first pass whose estimate is at or below the target, well before the cap.
    {
        const PathRig rig(load_scene_file(scene, {"film.spp=4096"}));
        Film film(32, 32, AovSet{});
        RenderOptions o;
        o.quiet = true;
        o.budget.noise = 0.05;
        const RenderStats s = render(rig.scene, film, o);
        std::printf("noise 5 %%: stopped at %d spp, estimate %.4f\n", s.passes.back().spp, s.error_estimate);
        EXPECT_EQ(s.stopped_by, "noise");
        EXPECT_LE(s.error_estimate, 0.05);
        ASSERT_GE(s.passes.size(), 3u);
        EXPECT_GT(s.passes[s.passes.size() - 2].error, 0.05) << "the pass before was still above the target";
        EXPECT_LT(s.passes.back().spp, 4096);
    }
    // Time: whole passes, the last one ending at or after the budget, the one before it earlier.
    {
        const PathRig rig(load_scene_file(scene, {"film.spp=65536"}));
        Film film(32, 32, AovSet{});
        RenderOptions o;
        o.quiet = true;
        o.budget.seconds = 0.5;
        const RenderStats s = render(rig.scene, film, o);
        std::printf("time 0.5 s: %zu passes, %d spp in %.3f s\n", s.passes.size(), s.passes.back().spp, s.seconds);
        EXPECT_EQ(s.stopped_by, "time");
        EXPECT_GE(s.passes.back().seconds, 0.5);
        if (s.passes.size() > 1) EXPECT_LT(s.passes[s.passes.size() - 2].seconds, 0.5);
        EXPECT_EQ(s.passes.back().spp % 4, 0);
    }
    // Samples: an spp that is not a multiple of the pass size ends with a shorter pass.
    {
        const PathRig rig(load_scene_file(scene, {"film.spp=10"}));
        Film film(32, 32, AovSet{});
        RenderOptions o;
        o.quiet = true;
        const RenderStats s = render(rig.scene, film, o);
        ASSERT_EQ(s.passes.size(), 3u);
        EXPECT_EQ(s.passes.back().spp, 10);
        EXPECT_EQ(s.stopped_by, "spp");
    }
}
