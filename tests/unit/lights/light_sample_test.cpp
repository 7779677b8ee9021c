// The sample/eval/pdf contract of every light type (path_light.h): a sample's pdf equals
// pdf(p, wi) and its radiance equals emitted(p, wi) (relative 1e-3), area lights are found
// again by intersect() at the sample's distance, and delta lights say so and cannot be hit.
#include <gtest/gtest.h>

#include <string>

#include "lights_test_util.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

void expect_close(float got, float want, double rel, const std::string& what) {
    EXPECT_LE(std::abs(double(got) - double(want)), rel * std::max(std::abs(double(want)), 1e-30)) << what;
}

// N samples from p; every one must agree with the light's own eval. Returns how many had pdf > 0.
int check_sample_matches_eval(const PathLight& light, const Vec3f& p, int n, uint64_t seed, const std::string& name) {
    Rng rng(seed, 2, 0);
    int valid = 0, mismatches = 0;
    for (int i = 0; i < n && mismatches < 5; ++i) {
        const LightSample s = light.sample(p, next2(rng));
        EXPECT_FALSE(s.delta) << name;
        if (!(s.pdf > 0.f)) continue;
        ++valid;
        const std::string what = name + ", sample " + std::to_string(i);
        EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-5) << what;
        const float pdf = light.pdf(p, s.wi);
        const Vec3f L = light.emitted(p, s.wi);
        const bool ok = std::abs(pdf - s.pdf) <= 1e-3f * s.pdf &&
                        glm::all(glm::lessThanEqual(glm::abs(L - s.radiance), 1e-3f * glm::abs(s.radiance) + 1e-30f));
        if (!ok) {
            ++mismatches;
            ADD_FAILURE() << what << ": sample pdf " << s.pdf << " radiance " << s.radiance.x << " vs pdf() " << pdf
                          << " emitted() " << L.x << " (wi " << s.wi.x << ", " << s.wi.y << ", " << s.wi.z << ")";
        }
        if (!light.is_infinite()) {
            float t = 0.f;
            const bool hit = light.intersect(Ray{p, s.wi}, kInfinity, t);
            EXPECT_TRUE(hit) << what;
            if (hit) expect_close(t, s.distance, 1e-3, what + " distance");
        } else {
            EXPECT_EQ(s.distance, kInfinity) << what;
        }
    }
    return valid;
}

}  // namespace

TEST(LightSampleMatchesEval, DeltaLights) {
    const PathLight point = PointLight(Vec3f(100, 200, 300), Vec3f(5.f));
    const LightSample s = point.sample(Vec3f(100, 200, 0), Vec2f(0.3f, 0.6f));
    EXPECT_TRUE(s.delta);
    EXPECT_TRUE(point.is_delta());
    EXPECT_FALSE(point.is_infinite());
    EXPECT_EQ(s.pdf, 1.f);
    EXPECT_NEAR(s.distance, 300.f, 1e-3);
    EXPECT_NEAR(s.wi.z, 1.f, 1e-6);
    EXPECT_NEAR(s.radiance.x, 5.f / (0.3f * 0.3f), 1e-3);  // I / d^2, d = 0.3 m
    EXPECT_EQ(point.pdf(Vec3f(0.f), s.wi), 0.f);
    EXPECT_EQ(point.emitted(Vec3f(0.f), s.wi), Vec3f(0.f));

    for (float radius : {0.f, 5e-5f}) {  // 5e-5 rad is below kDeltaBelowRad: still a delta light
        const PathLight sun = DirectionalLight(Vec3f(0, 0, -2), Vec3f(3.f), radius);
        const LightSample d = sun.sample(Vec3f(1, 2, 3), Vec2f(0.9f, 0.1f));
        EXPECT_TRUE(d.delta && sun.is_delta() && sun.is_infinite());
        EXPECT_EQ(d.pdf, 1.f);
        EXPECT_EQ(d.distance, kInfinity);
        EXPECT_NEAR(d.wi.z, 1.f, 1e-6);
        EXPECT_EQ(d.radiance, Vec3f(3.f));
        EXPECT_EQ(sun.pdf(Vec3f(0.f), Vec3f(0, 0, 1)), 0.f);
        EXPECT_EQ(sun.emitted(Vec3f(0.f), Vec3f(0, 0, 1)), Vec3f(0.f));
    }
}

TEST(LightSampleMatchesEval, Suns) {
    const float radii[] = {0.27f * float(kPi) / 180.f, 5.f * float(kPi) / 180.f, 1e-4f};
    for (float r : radii)
        for (const Vec3f& travel : {Vec3f(0, 0, -1), Vec3f(1, 2, -3), Vec3f(0.3f, -1, 0.2f)}) {
            const PathLight sun = DirectionalLight(travel, Vec3f(2.f, 1.f, 0.5f), r);
            EXPECT_FALSE(sun.is_delta());
            EXPECT_EQ(check_sample_matches_eval(sun, Vec3f(0.f), 20000, 21, "sun r=" + std::to_string(r)), 20000);
            // Outside the cone: nothing.
            const Vec3f away = glm::normalize(travel);
            EXPECT_EQ(sun.pdf(Vec3f(0.f), away), 0.f);
            EXPECT_EQ(sun.emitted(Vec3f(0.f), away), Vec3f(0.f));
        }
}

TEST(LightSampleMatchesEval, Spheres) {
    const PathLight sphere = SphereLight(Vec3f(10, -20, 30), 5.f, Vec3f(1.f, 2.f, 3.f));
    EXPECT_FALSE(sphere.is_delta() || sphere.is_infinite());
    const Vec3f points[] = {Vec3f(10, -20, 37.5f), Vec3f(100, 50, -30), Vec3f(10, -20, 30.2f), Vec3f(11, -21, 32)};
    for (const Vec3f& p : points)
        EXPECT_EQ(check_sample_matches_eval(sphere, p, 20000, 22, "sphere from (" + std::to_string(p.x) + ", " +
                                                                    std::to_string(p.y) + ", " + std::to_string(p.z) + ")"),
                  20000);
    // A small sphere far away: 1 mm at 10 m, a cone of 1e-4 rad.
    const PathLight far = SphereLight(Vec3f(0, 0, 1e4f), 1.f, Vec3f(1.f));
    EXPECT_EQ(check_sample_matches_eval(far, Vec3f(0.f), 20000, 23, "far sphere"), 20000);
}

TEST(LightSampleMatchesEval, Rects) {
    const PathLight rect = RectLight(Vec3f(0, 0, 100), Vec3f(40, 0, 0), Vec3f(0, 20, 0), Vec3f(3.f), false);
    // cross(u, v) = +z: the front faces up, so a point below sees the back.
    EXPECT_EQ(check_sample_matches_eval(rect, Vec3f(0, 0, 150), 20000, 24, "rect front"), 20000);
    EXPECT_EQ(check_sample_matches_eval(rect, Vec3f(300, -50, 101), 20000, 25, "rect grazing"), 20000);
    Rng rng(26, 0, 0);
    for (int i = 0; i < 1000; ++i) {
        const LightSample s = rect.sample(Vec3f(5, 5, 0), next2(rng));
        ASSERT_GT(s.pdf, 0.f);
        EXPECT_EQ(s.radiance, Vec3f(0.f)) << "behind a one-sided rect";
        EXPECT_EQ(rect.emitted(Vec3f(5, 5, 0), s.wi), Vec3f(0.f));
        EXPECT_NEAR(rect.pdf(Vec3f(5, 5, 0), s.wi), s.pdf, 1e-3f * s.pdf);
    }
    const PathLight two = RectLight(Vec3f(0, 0, 100), Vec3f(40, 0, 0), Vec3f(0, 20, 0), Vec3f(3.f), true);
    EXPECT_EQ(check_sample_matches_eval(two, Vec3f(5, 5, 0), 20000, 27, "two-sided rect, back"), 20000);
    // A parallelogram, tilted.
    const PathLight skew = RectLight(Vec3f(10, 20, 30), Vec3f(30, 5, 10), Vec3f(-4, 25, 3), Vec3f(1.f), false);
    const Vec3f front = Vec3f(10, 20, 30) + 80.f * glm::normalize(glm::cross(Vec3f(30, 5, 10), Vec3f(-4, 25, 3)));
    EXPECT_EQ(check_sample_matches_eval(skew, front, 20000, 28, "parallelogram"), 20000);
    // In the rect's plane: no sample.
    EXPECT_EQ(rect.sample(Vec3f(100, 0, 100), Vec2f(0.5f)).pdf, 0.f);
}

TEST(LightSampleMatchesEval, Environments) {
    const PathLight uniform = EnvironmentLight(Vec3f(0.5f, 1.f, 2.f));
    EXPECT_TRUE(uniform.is_infinite() && !uniform.is_delta());
    EXPECT_EQ(check_sample_matches_eval(uniform, Vec3f(0.f), 20000, 31, "uniform sky"), 20000);
    const auto map = test_sky_map(64);
    const PathLight sky = EnvironmentLight(map, Vec3f(2.f), 0.f);
    const int valid = check_sample_matches_eval(sky, Vec3f(0.f), 20000, 32, "map");
    EXPECT_GE(valid, 19990);  // only a sample that lands exactly on a pole has pdf 0
    EXPECT_GE(check_sample_matches_eval(EnvironmentLight(map, Vec3f(1.f), 37.f), Vec3f(5.f), 20000, 33, "rotated map"),
              19990);
    const PathLight mixed = EnvironmentLight(map, Vec3f(1.f), 90.f, Vec3f(0.05f));
    EXPECT_EQ(check_sample_matches_eval(mixed, Vec3f(0.f), 20000, 34, "map + ambient"), 20000);
}
