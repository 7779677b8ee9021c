// LightSampler picks lights in proportion to power (histogram within 5 sigma per light),
// never a light of zero power (even at u on a CDF edge), and hands back a uniform u; the
// lights' power estimates follow pbrt's Phi.
#include <gtest/gtest.h>

#include "lights_test_util.h"
#include "voxray/shading/lights/light_sampler.h"

using namespace voxray;
using namespace voxray::lights_test;

TEST(LightSampler, PmfProportionalToPower) {
    const std::vector<float> powers = {1.f, 0.f, 3.f, 6.f, 0.f};
    const LightSampler sampler(powers);
    ASSERT_FALSE(sampler.empty());
    const double want[] = {0.1, 0.0, 0.3, 0.6, 0.0};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(sampler.pmf(i), want[i], 1e-7) << i;
    const int N = 200000;
    std::vector<double> counts(5, 0.0);
    MeanVar u_rest;
    Rng rng(81, 0, 0);
    for (int s = 0; s < N; ++s) {
        const LightSampler::Pick p = sampler.pick(rng.uniform());
        ASSERT_GE(p.index, 0);
        ASSERT_GT(powers[size_t(p.index)], 0.f) << "picked a light of zero power";
        ASSERT_FLOAT_EQ(p.pmf, sampler.pmf(p.index));
        ASSERT_GE(p.u_remapped, 0.f);
        ASSERT_LT(p.u_remapped, 1.f);
        counts[size_t(p.index)] += 1;
        u_rest.add(p.u_remapped);
    }
    double worst = 0.0;
    for (int i = 0; i < 5; ++i) {
        if (want[i] == 0.0) {
            EXPECT_EQ(counts[size_t(i)], 0.0);
            continue;
        }
        worst = std::max(worst, std::abs(counts[size_t(i)] - N * want[i]) / std::sqrt(N * want[i] * (1 - want[i])));
    }
    figure("light sampler histogram, max deviation (sigma)", worst, 0, 5);
    EXPECT_LT(worst, 5.0);
    EXPECT_NEAR(u_rest.mean, 0.5, 4 * u_rest.std_error());
    // The CDF edges: u = 0.1 is where light 1 (zero power) would start.
    for (float u : {0.f, 0.1f, std::nextafter(0.1f, 0.f), 0.4f, 0x1.fffffep-1f})
        EXPECT_GT(powers[size_t(sampler.pick(u).index)], 0.f) << "u = " << u;
}

TEST(LightSampler, NoPowerNoPick) {
    const LightSampler none(std::vector<float>{0.f, 0.f});
    EXPECT_TRUE(none.empty());
    EXPECT_EQ(none.pick(0.5f).index, -1);
    EXPECT_EQ(none.pmf(0), 0.f);
    const LightSampler empty(std::vector<PathLight>{}, 100.f);
    EXPECT_TRUE(empty.empty());
    EXPECT_EQ(empty.pick(0.3f).index, -1);
}

TEST(LightSampler, PowersOfEachLight) {
    const float R = 500.f, Rm = 0.5f;  // scene radius, mm and m
    EXPECT_NEAR(PathLight(PointLight(Vec3f(0.f), Vec3f(2.f))).power(R), 4 * kPi * 2, 1e-4);
    EXPECT_NEAR(PathLight(SphereLight(Vec3f(0.f), 100.f, Vec3f(3.f))).power(R), 3 * kPi * 4 * kPi * 0.01, 1e-5);
    EXPECT_NEAR(PathLight(RectLight(Vec3f(0.f), Vec3f(200, 0, 0), Vec3f(0, 100, 0), Vec3f(1.f), true)).power(R),
                kPi * 0.02 * 2, 1e-6);
    EXPECT_NEAR(PathLight(DirectionalLight(Vec3f(0, 0, -1), Vec3f(10.f), 0.01f)).power(R), 10 * kPi * Rm * Rm, 1e-4);
    EXPECT_NEAR(PathLight(EnvironmentLight(Vec3f(0.5f))).power(R), 4 * kPi * kPi * Rm * Rm * 0.5, 1e-4);
    // Picking among real lights: zero-radiance ones are never chosen.
    const std::vector<PathLight> lights = {PointLight(Vec3f(0.f), Vec3f(1.f)), SphereLight(Vec3f(0.f), 5.f, Vec3f(0.f)),
                                           EnvironmentLight(Vec3f(0.f)), DirectionalLight(Vec3f(0, 0, -1), Vec3f(1.f), 0.f)};
    const LightSampler sampler(lights, R);
    EXPECT_EQ(sampler.pmf(1), 0.f);
    EXPECT_EQ(sampler.pmf(2), 0.f);
    const double p0 = 4 * kPi, p3 = kPi * Rm * Rm;
    EXPECT_NEAR(sampler.pmf(0), p0 / (p0 + p3), 1e-6);
    Rng rng(82, 0, 0);
    for (int i = 0; i < 10000; ++i) {
        const int k = sampler.pick(rng.uniform()).index;
        ASSERT_TRUE(k == 0 || k == 3) << k;
    }
}
