// Phase functions by hand: normalisation, the isotropic constant, Henyey-Greenstein's mean
// cosine with the stated convention (E[dot(wo, wi)] = -g), and sample() agreeing with eval().
// Their chi-square tests are in bsdf_chi2_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/core/rng.h"
#include "voxray/shading/bsdf/phase_function.h"

using namespace voxray;

TEST(PhaseFunction, IntegratesToOne) {
    // 2 pi integral of p over mu = cos theta in [-1, 1], composite Simpson on 200000 intervals
    // (the peak of g = 0.95 is (1 - g)^2 = 2.5e-3 wide in mu).
    for (float g : {-0.7f, 0.f, 0.3f, 0.9f, 0.95f}) {
        const HenyeyGreenstein hg(g);
        const int n = 200000;
        double sum = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double mu = -1.0 + 2.0 * i / n;
            const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            sum += w * hg.density(float(mu));
        }
        EXPECT_NEAR(2.0 * kPi * sum * (2.0 / n) / 3.0, 1.0, 1e-4) << "g " << g;
    }
}

TEST(PhaseFunction, IsotropicIsOneOverFourPi) {
    const PhaseFunction iso;  // default: isotropic
    Rng rng(3, 0, 0);
    for (int k = 0; k < 100; ++k) {
        const Vec3f wo = sample_uniform_sphere(Vec2f(rng.uniform(), rng.uniform()));
        const PhaseSample s = iso.sample(wo, Vec2f(rng.uniform(), rng.uniform()));
        EXPECT_FLOAT_EQ(iso.eval(wo, s.wi), float(1.0 / (4.0 * kPi)));
        EXPECT_EQ(s.value, s.pdf);
        EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-6f);
    }
    EXPECT_FLOAT_EQ(HenyeyGreenstein(0.f).density(0.3f), float(1.0 / (4.0 * kPi)));
}

TEST(PhaseFunction, HenyeyGreensteinMeanCosineIsMinusG) {
    // Var(cos theta) = E[mu^2] - g^2 = (1 + 2 g^2) / 3 - g^2 = (1 - g^2) / 3 (HG's second
    // Legendre moment is g^2), so the mean over N samples is within 4 sigma = 4 sqrt((1 - g^2) / 3N).
    const long n = 200000;
    for (float g : {-0.7f, 0.3f, 0.9f})
        for (const Vec3f& wo : {Vec3f(0.f, 0.f, 1.f), glm::normalize(Vec3f(-0.5f, 0.2f, 0.7f))}) {
            const PhaseFunction hg = HenyeyGreenstein(g);
            Rng rng(11, uint64_t(g * 1000.f + 1000.f), 0);
            double sum = 0.0;
            for (long k = 0; k < n; ++k) {
                const PhaseSample s = hg.sample(wo, Vec2f(rng.uniform(), rng.uniform()));
                sum += glm::dot(wo, s.wi);
                if (k < 1000) {
                    EXPECT_NEAR(s.value, hg.eval(wo, s.wi), 2e-4f * s.value + 1e-6f);
                    EXPECT_EQ(s.value, s.pdf);
                    EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-5f);
                }
            }
            const double sigma = std::sqrt((1.0 - double(g) * g) / 3.0 / n);
            EXPECT_NEAR(sum / n, -g, 4.0 * sigma) << "g " << g;
            EXPECT_EQ(hg.mean_cosine(), g);
        }
}

TEST(PhaseFunction, ForwardScatteringKeepsTheLightsDirection) {
    // Light travelling along +x (so arriving from wi = -x) seen by a viewer down the beam
    // (wo = +x): g > 0 favours it over the viewer looking back at the source.
    const HenyeyGreenstein hg(0.8f);
    const Vec3f wo(1.f, 0.f, 0.f);
    EXPECT_GT(hg.eval(wo, Vec3f(-1.f, 0.f, 0.f)), 100.f * hg.eval(wo, Vec3f(1.f, 0.f, 0.f)));
    const double peak = (1.0 - 0.64) / (4.0 * kPi * std::pow(0.2, 3.0));  // (1 - g^2) / (4 pi (1 - g)^3)
    EXPECT_NEAR(hg.eval(wo, Vec3f(-1.f, 0.f, 0.f)), peak, 1e-5 * peak);
}
