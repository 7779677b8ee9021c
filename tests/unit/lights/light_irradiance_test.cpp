// Irradiance by each light's own sampling against closed forms: the estimator mean of
// L max(0, cos) / pdf, as next-event estimation forms it, must land within 4 standard errors
// of the exact value (plus 1e-5 relative, the float rounding floor, which matters only where the
// estimator is nearly constant). 100k samples per case, fixed seeds.
//   sphere of radius r at distance d, fully above the horizon at angle a: pi L (r/d)^2 cos a
//     (a uniform sphere lights a plane like a point at its centre); inside it: pi L
//   parallel rect a x b at height c, point under a corner: pi L F, with the form factor
//     F = 1/(2 pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + Y/sqrt(1+Y^2) atan(X/sqrt(1+Y^2))],
//     X = a/c, Y = b/c; under the centre four such quarters
//   sun (0.27 and 5 degrees) at incidence i: E cos i; point light: I cos / d^2 (d in metres);
//   uniform sky: pi L on any plane
#include <gtest/gtest.h>

#include <string>

#include "lights_test_util.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

constexpr int kSamples = 100000;

void expect_irradiance(const PathLight& light, const Vec3f& p, const Vec3f& n, double want, uint64_t seed,
                       const std::string& what) {
    const MeanVar e = irradiance_by_sampling(light, p, glm::normalize(n), kSamples, seed);
    const double tol = 4.0 * e.std_error() + 1e-5 * std::abs(want);
    figure(what.c_str(), e.mean, want, tol);
    EXPECT_NEAR(e.mean, want, tol) << what << " (standard error " << e.std_error() << ")";
}

// Form factor from a point to a parallel a x b rectangle at height c, the point under a corner.
double corner_form_factor(double a, double b, double c) {
    const double x = a / c, y = b / c;
    const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
    return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * kPi);
}

}  // namespace

TEST(LightIrradiance, SphereSeenHeadOnAndTilted) {
    const float L = 2.f;
    const Vec3f c(0, 0, 0);
    struct Case { float r, d; const char* name; };
    for (const Case& k : {Case{10, 50, "sphere r=10 d=50"}, Case{10, 10.5f, "sphere r=10 d=10.5 (72 deg cone)"},
                          Case{1, 1e4f, "sphere r=1 d=1e4 (1e-4 rad cone)"}}) {
        const PathLight sphere = SphereLight(c, k.r, Vec3f(L));
        const Vec3f p(0, 0, -k.d);
        const double want = kPi * L * double(k.r) * k.r / (double(k.d) * k.d);
        expect_irradiance(sphere, p, Vec3f(0, 0, 1), want, 41, std::string(k.name) + ", head-on");
    }
    // Tilted by 30 degrees, the cone (11.5 degrees) still above the horizon.
    const PathLight sphere = SphereLight(c, 10.f, Vec3f(L));
    const float a = 30.f * float(kPi) / 180.f;
    expect_irradiance(sphere, Vec3f(0, 0, -50), Vec3f(std::sin(a), 0, std::cos(a)),
                      kPi * L * 0.04 * std::cos(double(a)), 42, "sphere r=10 d=50, normal tilted 30 deg");
}

TEST(LightIrradiance, InsideASphereIsAFurnace) {
    const PathLight sphere = SphereLight(Vec3f(1, 2, 3), 20.f, Vec3f(1.5f));
    expect_irradiance(sphere, Vec3f(5, -4, 10), Vec3f(1, 1, 0), kPi * 1.5, 43, "inside a sphere (pi L)");
}

TEST(LightIrradiance, ParallelRect) {
    const float L = 3.f, a = 40.f, b = 20.f, h = 30.f;
    // cross(edge_u, edge_v) = -z: the front faces the points below.
    const PathLight rect = RectLight(Vec3f(0, 0, h), Vec3f(0, b, 0), Vec3f(a, 0, 0), Vec3f(L), false);
    expect_irradiance(rect, Vec3f(0.f), Vec3f(0, 0, 1), kPi * L * 4 * corner_form_factor(a / 2, b / 2, h), 44,
                      "rect 40x20 at 30, under the centre");
    expect_irradiance(rect, Vec3f(-a / 2, -b / 2, 0), Vec3f(0, 0, 1), kPi * L * corner_form_factor(a, b, h), 45,
                      "rect 40x20 at 30, under a corner");
    // The unit square one unit above a corner: F = atan(1/sqrt 2) / (pi sqrt 2) = 0.1385316.
    const PathLight unit = RectLight(Vec3f(0.5f, 0.5f, 1.f), Vec3f(0, 1, 0), Vec3f(1, 0, 0), Vec3f(1.f), false);
    EXPECT_NEAR(corner_form_factor(1, 1, 1), 0.1385316, 1e-7);
    expect_irradiance(unit, Vec3f(0.f), Vec3f(0, 0, 1), kPi * 0.1385316, 46, "unit square above a corner");
    // From behind a one-sided rect: nothing; a two-sided one lights both ways alike.
    expect_irradiance(rect, Vec3f(0, 0, 2 * h), Vec3f(0, 0, -1), 0.0, 47, "rect from behind (one-sided)");
    const PathLight two = RectLight(Vec3f(0, 0, h), Vec3f(0, b, 0), Vec3f(a, 0, 0), Vec3f(L), true);
    expect_irradiance(two, Vec3f(0, 0, 2 * h), Vec3f(0, 0, -1), kPi * L * 4 * corner_form_factor(a / 2, b / 2, h), 48,
                      "rect from behind (two-sided)");
}

TEST(LightIrradiance, SunsAtIncidence) {
    const float E = 1000.f;
    for (float deg : {0.27f, 5.f})
        for (float inc : {0.f, 40.f}) {
            const float r = deg * float(kPi) / 180.f, i = inc * float(kPi) / 180.f;
            const PathLight sun = DirectionalLight(Vec3f(0, 0, -1), Vec3f(E), r);
            expect_irradiance(sun, Vec3f(0.f), Vec3f(std::sin(i), 0, std::cos(i)), E * std::cos(double(i)), 49,
                              "sun " + std::to_string(deg).substr(0, 4) + " deg at incidence " +
                                  std::to_string(int(inc)) + " deg");
        }
    const PathLight delta = DirectionalLight(Vec3f(0, -1, -1), Vec3f(E), 0.f);
    expect_irradiance(delta, Vec3f(0.f), Vec3f(0, 0, 1), E * std::sqrt(0.5), 50, "delta sun at 45 deg");
}

TEST(LightIrradiance, PointLightInverseSquare) {
    const float I = 4.f;
    const PathLight point = PointLight(Vec3f(0, 300, 400), Vec3f(I));  // 500 mm away, cos = 0.8 about +z
    expect_irradiance(point, Vec3f(0.f), Vec3f(0, 0, 1), I * 0.8 / (0.5 * 0.5), 51, "point light I cos / d^2");
}

TEST(LightIrradiance, UniformSkyOnAPlane) {
    const PathLight sky = EnvironmentLight(Vec3f(0.7f));
    expect_irradiance(sky, Vec3f(0.f), Vec3f(1, 2, 3), kPi * 0.7, 52, "uniform sky (pi L)");
}
