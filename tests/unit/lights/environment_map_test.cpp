// The lat-long environment map: Blender's mapping (checked against Cycles' formula itself),
// maps that are bright in one place light the direction the convention says, rotation turns
// them as documented, importance sampling agrees with uniform sampling (within 4 sigma of their
// combined standard error) at several normals, samples stay in the one bright texel, and poles
// and seam give finite densities.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "lights_test_util.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

// Irradiance from uniformly drawn directions, reading only emitted(): independent of the map's
// importance sampling.
MeanVar irradiance_uniform(const PathLight& light, const Vec3f& n, int samples, uint64_t seed) {
    Rng rng(seed, 3, 0);
    MeanVar mv;
    for (int i = 0; i < samples; ++i) {
        const Vec3f w = sample_uniform_sphere(next2(rng));
        mv.add(double(light.emitted(Vec3f(0.f), w).x) * std::max(0.0, double(glm::dot(w, n))) / double(uniform_sphere_pdf()));
    }
    return mv;
}

// A map black but for the texels `bright` says.
std::shared_ptr<const EnvironmentMap> spot_map(int height, const std::function<bool(int, int)>& bright) {
    auto t = make_texels(2 * height, height, [&](int x, int y) { return bright(x, y) ? Vec3f(10.f) : Vec3f(0.f); });
    return std::make_shared<const EnvironmentMap>(std::move(t), 2 * height, height);
}

// The mean direction of the light's samples.
Vec3f mean_sample_direction(const PathLight& light, int n, uint64_t seed) {
    Rng rng(seed, 4, 0);
    Vec3f sum(0.f);
    for (int i = 0; i < n; ++i) sum += light.sample(Vec3f(0.f), next2(rng)).wi;
    return glm::normalize(sum);
}

}  // namespace

TEST(EnvironmentMap, BlenderEquirectangularConvention) {
    auto near = [](Vec2f a, Vec2f b) { return std::abs(a.x - b.x) < 1e-6f && std::abs(a.y - b.y) < 1e-6f; };
    EXPECT_TRUE(near(equirect_uv(Vec3f(1, 0, 0)), Vec2f(0.5f, 0.5f)));   // image centre: +x
    EXPECT_TRUE(near(equirect_uv(Vec3f(0, 1, 0)), Vec2f(0.25f, 0.5f)));  // +y a quarter from the left
    EXPECT_TRUE(near(equirect_uv(Vec3f(0, -1, 0)), Vec2f(0.75f, 0.5f)));
    EXPECT_TRUE(near(equirect_uv(Vec3f(-1, 0, 0)), Vec2f(0.f, 0.5f)));   // the seam, wrapped to u = 0
    EXPECT_NEAR(equirect_uv(Vec3f(0, 0, 1)).y, 1.f, 1e-6);                // top row: +z
    EXPECT_NEAR(equirect_uv(Vec3f(0, 0, -1)).y, 0.f, 1e-6);
    // Cycles (intern/cycles/kernel/camera/projection.h): direction_to_equirectangular uses the
    // range (-2 pi, pi, -pi, pi): u = (atan2(y, x) - pi) / (-2 pi), v = (acos(z) - pi) / (-pi).
    Rng rng(61, 0, 0);
    for (int i = 0; i < 1000; ++i) {
        const Vec3f d = sample_uniform_sphere(next2(rng));
        const double u = (std::atan2(double(d.y), double(d.x)) - kPi) / (-2 * kPi);
        const double v = (std::acos(double(d.z)) - kPi) / (-kPi);
        const Vec2f uv = equirect_uv(d);
        ASSERT_NEAR(uv.x, u, 1e-5) << i;
        ASSERT_NEAR(uv.y, v, 1e-5) << i;
        const Vec3f back = equirect_direction(uv);
        ASSERT_NEAR(glm::dot(back, d), 1.f, 1e-5) << i;
    }
}

TEST(EnvironmentMap, TopRowsLightPlusZ) {
    // The top 4 of 32 rows (theta < pi/8) at radiance 10: a cap around +z.
    const auto map = spot_map(32, [](int, int y) { return y < 4; });
    const PathLight sky = EnvironmentLight(map, Vec3f(1.f), 0.f);
    const double cap = kPi / 8, want = 10 * kPi * std::sin(cap) * std::sin(cap);  // \int_cap L cos dw
    const MeanVar up = irradiance_by_sampling(sky, Vec3f(0.f), Vec3f(0, 0, 1), 20000, 62);
    figure("cap map, irradiance at +z", up.mean, want, 4 * up.std_error() + 1e-5 * want);
    EXPECT_NEAR(up.mean, want, 4 * up.std_error() + 1e-5 * want);
    EXPECT_EQ(irradiance_by_sampling(sky, Vec3f(0.f), Vec3f(0, 0, -1), 2000, 63).mean, 0.0);
    EXPECT_NEAR(map->mean_radiance().x, 10 * (1 - std::cos(cap)) / 2, 1e-5);
}

TEST(EnvironmentMap, CentreOfTheImageLightsPlusX) {
    // 66 x 33: texels 32 and 33 of row 16 straddle u = 0.5 and are centred on v = 0.5.
    const auto map = spot_map(33, [](int x, int y) { return y == 16 && (x == 32 || x == 33); });
    const PathLight sky = EnvironmentLight(map, Vec3f(1.f), 0.f);
    const Vec3f mean = mean_sample_direction(sky, 5000, 64);
    EXPECT_GT(mean.x, 0.999f) << mean.y << " " << mean.z;
    EXPECT_NEAR(mean.y, 0.f, 1e-2);
    EXPECT_NEAR(mean.z, 0.f, 1e-2);
    EXPECT_EQ(sky.emitted(Vec3f(0.f), Vec3f(1, 0, 0)), Vec3f(10.f));
    EXPECT_EQ(sky.emitted(Vec3f(0.f), Vec3f(-1, 0, 0)), Vec3f(0.f));
    EXPECT_EQ(sky.emitted(Vec3f(0.f), Vec3f(0, 1, 0)), Vec3f(0.f));
    EXPECT_GT(irradiance_by_sampling(sky, Vec3f(0.f), Vec3f(1, 0, 0), 1000, 65).mean, 0.0);
    EXPECT_EQ(irradiance_by_sampling(sky, Vec3f(0.f), Vec3f(-1, 0, 0), 1000, 66).mean, 0.0);
}

TEST(EnvironmentMap, RotationTurnsCounterClockwiseAboutZ) {
    const auto map = spot_map(33, [](int x, int y) { return y == 16 && (x == 32 || x == 33); });
    const PathLight plus90 = EnvironmentLight(map, Vec3f(1.f), 90.f);
    const Vec3f m = mean_sample_direction(plus90, 5000, 67);
    EXPECT_GT(m.y, 0.999f) << "what +x showed appears along +y";
    EXPECT_EQ(plus90.emitted(Vec3f(0.f), Vec3f(0, 1, 0)), Vec3f(10.f));
    EXPECT_EQ(plus90.emitted(Vec3f(0.f), Vec3f(1, 0, 0)), Vec3f(0.f));
    const PathLight minus90 = EnvironmentLight(map, Vec3f(1.f), -90.f);
    EXPECT_LT(mean_sample_direction(minus90, 5000, 68).y, -0.999f);
    const PathLight half = EnvironmentLight(map, Vec3f(1.f), 180.f);
    EXPECT_LT(mean_sample_direction(half, 5000, 69).x, -0.999f);
}

TEST(EnvironmentMap, SamplesStayInTheOneBrightTexel) {
    const int w = 64, h = 32, bx = 10, by = 5;
    const auto map = spot_map(h, [&](int x, int y) { return x == bx && y == by; });
    const PathLight sky = EnvironmentLight(map, Vec3f(1.f), 0.f);
    // The texel's solid angle: E[1 / pdf] over its samples must equal it.
    const double t0 = kPi * by / h, t1 = kPi * (by + 1) / h;
    const double omega = 2 * kPi / w * (std::cos(t0) - std::cos(t1));
    Rng rng(70, 0, 0);
    MeanVar inv_pdf;
    for (int i = 0; i < 20000; ++i) {
        const LightSample s = sky.sample(Vec3f(0.f), next2(rng));
        ASSERT_GT(s.pdf, 0.f);
        const Vec2f uv = equirect_uv(s.wi);
        ASSERT_GE(uv.x, float(bx) / w - 1e-6f);
        ASSERT_LE(uv.x, float(bx + 1) / w + 1e-6f);
        ASSERT_GE(1.f - uv.y, float(by) / h - 1e-6f);
        ASSERT_LE(1.f - uv.y, float(by + 1) / h + 1e-6f);
        ASSERT_EQ(s.radiance, Vec3f(10.f));
        inv_pdf.add(1.0 / double(s.pdf));
    }
    const double tol = 4 * inv_pdf.std_error() + 1e-5 * omega;
    figure("one bright texel, E[1/pdf] = its solid angle", inv_pdf.mean, omega, tol);
    EXPECT_NEAR(inv_pdf.mean, omega, tol);
}

TEST(EnvironmentMap, ImportanceAndUniformSamplingAgree) {
    const auto map = test_sky_map(64);
    const PathLight sky = EnvironmentLight(map, Vec3f(1.f), 30.f);
    for (const Vec3f& n : {Vec3f(0, 0, 1), Vec3f(0, 0, -1), Vec3f(1, 0, 0), glm::normalize(Vec3f(-1, 1, 1))}) {
        const MeanVar is = irradiance_by_sampling(sky, Vec3f(0.f), n, 40000, 71);
        const MeanVar uni = irradiance_uniform(sky, n, 400000, 72);
        const double tol = 4 * std::sqrt(is.std_error() * is.std_error() + uni.std_error() * uni.std_error());
        const std::string what = "map irradiance, importance vs uniform, n = (" + std::to_string(n.x).substr(0, 5) +
                                 ", " + std::to_string(n.y).substr(0, 5) + ", " + std::to_string(n.z).substr(0, 5) + ")";
        figure(what.c_str(), is.mean, uni.mean, tol);
        EXPECT_NEAR(is.mean, uni.mean, tol) << what;
        // The point of importance sampling: far less variance per sample where the sun is seen.
        if (n.z > 0.f) {
            EXPECT_LT(is.variance(), 0.1 * uni.variance()) << what;
        }
    }
}

TEST(EnvironmentMap, PolesAndSeamHaveFiniteDensity) {
    const auto map = test_sky_map(32);
    const PathLight sky = EnvironmentLight(map, Vec3f(1.f), 0.f);
    for (const Vec3f& d : {Vec3f(0, 0, 1), Vec3f(0, 0, -1), Vec3f(-0.f, 0.f, 1.f)}) {
        EXPECT_EQ(sky.pdf(Vec3f(0.f), d), 0.f) << "a pole has no density";
        EXPECT_TRUE(std::isfinite(sky.emitted(Vec3f(0.f), d).x));
    }
    for (const Vec3f& d : {Vec3f(1e-7f, 0, 1), Vec3f(0, -1e-6f, -1), Vec3f(-1, 0, 0), Vec3f(-1, -0.f, 0),
                           Vec3f(-1, 1e-8f, 0), Vec3f(-1, -1e-8f, 0), Vec3f(-1, 0, 1e-3f)}) {
        const Vec3f w = glm::normalize(d);
        const float pdf = sky.pdf(Vec3f(0.f), w);
        EXPECT_TRUE(std::isfinite(pdf) && pdf >= 0.f) << w.x << " " << w.y << " " << w.z;
        EXPECT_TRUE(std::isfinite(sky.emitted(Vec3f(0.f), w).x));
    }
    // Extreme random numbers: every sample finite, unit and self-consistent.
    const float us[] = {0.f, 1e-7f, 0.5f, 1.f - 6e-8f};
    for (float a : us)
        for (float b : us) {
            const LightSample s = sky.sample(Vec3f(0.f), Vec2f(a, b));
            EXPECT_TRUE(std::isfinite(s.pdf) && s.pdf >= 0.f) << a << " " << b;
            EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-5);
            EXPECT_TRUE(std::isfinite(s.radiance.x));
            if (s.pdf > 0.f) {
                EXPECT_EQ(s.pdf, sky.pdf(Vec3f(0.f), s.wi));
            }
        }
}

TEST(EnvironmentMap, MeanRadianceAndSize) {
    const auto flat = std::make_shared<const EnvironmentMap>(
        make_texels(40, 20, [](int, int) { return Vec3f(0.25f, 0.5f, 2.f); }), 40, 20);
    EXPECT_NEAR(flat->mean_radiance().x, 0.25f, 1e-6);
    EXPECT_NEAR(flat->mean_radiance().z, 2.f, 1e-5);
    EXPECT_GE(flat->size_bytes(), size_t(40 * 20) * (sizeof(Vec3f) + 2 * sizeof(float)));
    const EnvironmentLight light(flat, Vec3f(2.f), 0.f, Vec3f(0.1f));
    EXPECT_NEAR(light.mean_radiance().y, 2 * 0.5f + 0.1f, 1e-5);
    // A constant map lights a plane like a uniform sky: pi L.
    const MeanVar e = irradiance_by_sampling(PathLight(light), Vec3f(0.f), Vec3f(0, 1, 0), 20000, 73);
    EXPECT_NEAR(e.mean, kPi * (2 * 0.25 + 0.1), 4 * e.std_error() + 1e-5);
}
