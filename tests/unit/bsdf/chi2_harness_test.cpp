// The chi-square harness itself (chi2.h, chi2_stats.h): the p-value against tabulated
// quantiles, and the test accepting a correct sampler but rejecting near misses, so that a
// BSDF's pass means something.
#include <gtest/gtest.h>

#include "chi2.h"
#include "voxray/core/sampling.h"
#include "voxray/shading/bsdf/phase_function.h"

using namespace voxray;
using namespace voxray::test;

TEST(Chi2Stats, PValueMatchesTabulatedQuantiles) {
    // Upper 5% and 1% quantiles of chi^2 (the printed tables, to more digits; checked with mpmath)
    // and the closed form exp(-x/2) for 2 dof.
    EXPECT_NEAR(chi2_p_value(3.841458820694124, 1), 0.05, 1e-9);
    EXPECT_NEAR(chi2_p_value(6.634896601021214, 1), 0.01, 1e-9);
    EXPECT_NEAR(chi2_p_value(23.209251158954356, 10), 0.01, 1e-9);
    EXPECT_NEAR(chi2_p_value(135.80672317102676, 100), 0.01, 1e-8);
    EXPECT_NEAR(chi2_p_value(4.0, 2), std::exp(-2.0), 1e-12);
    // Both sides of the series / continued fraction split, against mpmath.
    EXPECT_NEAR(chi2_p_value(100.0, 100), 0.48119168, 1e-6);
    EXPECT_NEAR(chi2_p_value(103.0, 100), 0.39855330, 1e-6);
    // Large dof (a 40 x 80 grid): the median is about k (1 - 2/(9k))^3.
    const double k = 3000.0, median = k * std::pow(1.0 - 2.0 / (9.0 * k), 3.0);
    EXPECT_NEAR(chi2_p_value(median, 3000), 0.5, 1e-3);
    EXPECT_NEAR(chi2_p_value(3400.0, 3000), 3.5368343e-7, 1e-12);
}

namespace {
Chi2Result cosine_test(double (*pdf)(const Vec3f&), long samples = 200000) {
    const auto sample = [](Rng& rng) {
        const Vec3f w = sample_cosine_hemisphere(Vec2f(rng.uniform(), rng.uniform()));
        return w.z > 0.f ? Chi2Sample{w, Chi2Sample::regular} : Chi2Sample{};
    };
    Chi2Options opt;
    opt.samples = samples;
    return chi2_test(sample, pdf, opt);
}
}  // namespace

TEST(Chi2Harness, AcceptsAnExactSampler) {
    const Chi2Result r = cosine_test([](const Vec3f& w) { return double(cosine_hemisphere_pdf(w.z)); });
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4) << r.message;
}

TEST(Chi2Harness, RejectsTheWrongDensity) {
    // cos^1.1 instead of cos, normalised: a 5% tilt of the histogram.
    const Chi2Result r = cosine_test([](const Vec3f& w) {
        return w.z > 0.f ? 2.1 / (2.0 * kPi) * std::pow(double(w.z), 1.1) : 0.0;
    });
    EXPECT_FALSE(r.passed) << r.message;
    EXPECT_LT(r.p_value, 1e-6) << r.message;
}

TEST(Chi2Harness, RejectsMissingAndExcessMass) {
    // A pdf 3% low: the sampled non-delta fraction (1) no longer matches its integral.
    const Chi2Result low = cosine_test([](const Vec3f& w) { return 0.97 * cosine_hemisphere_pdf(w.z); });
    EXPECT_FALSE(low.passed) << low.message;
    EXPECT_LT(low.p_value, 1e-6) << low.message;  // the "elsewhere" cell expects 6000 and gets 0
    // A pdf 2% high integrates above 1 + 1e-2.
    const Chi2Result high = cosine_test([](const Vec3f& w) { return 1.02 * cosine_hemisphere_pdf(w.z); });
    EXPECT_FALSE(high.passed) << high.message;
    EXPECT_GT(high.pdf_integral, 1.01);
}

TEST(Chi2Harness, RejectsANearbyHenyeyGreensteinAndResolvesASharpLobe) {
    // g = 0.9 sampled, g = 0.88 claimed: the warped grid sees the difference in the peak.
    const HenyeyGreenstein sampled(0.9f), claimed(0.88f);
    const Vec3f wo(0.f, 0.f, 1.f);
    const auto sample = [&](Rng& rng) {
        return Chi2Sample{sampled.sample(wo, Vec2f(rng.uniform(), rng.uniform())).wi, Chi2Sample::regular};
    };
    Chi2Options opt;
    opt.axis = -wo;
    opt.scale = 0.2;
    const Chi2Result wrong = chi2_test(sample, [&](const Vec3f& wi) { return claimed.eval(wo, wi); }, opt);
    EXPECT_FALSE(wrong.passed) << wrong.message;
    EXPECT_LT(wrong.p_value, 1e-6) << wrong.message;
    const Chi2Result right = chi2_test(sample, [&](const Vec3f& wi) { return sampled.eval(wo, wi); }, opt);
    EXPECT_TRUE(right.passed) << right.message;
}

TEST(Chi2Harness, WarpedGridIsConsistent) {
    // Directions and coordinates invert each other, and the Jacobian integrates to 4 pi.
    const SphereGrid grid(glm::normalize(Vec3f(0.2f, -0.4f, 0.9f)), 0.05);
    for (double x : {0.01, 0.3, 0.5, 0.77, 0.99})
        for (double y : {0.0, 0.2, 0.61, 0.95}) {
            double x2, y2;
            grid.coords(grid.direction(x, y), x2, y2);
            EXPECT_NEAR(x2, x, 1e-9);
            EXPECT_NEAR(std::remainder(y2 - y, 1.0), 0.0, 1e-9);  // phi wraps at 0
        }
    double sum = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) sum += grid.jacobian((i + 0.5) / n);
    EXPECT_NEAR(sum / n, 4.0 * kPi, 1e-4);
}
