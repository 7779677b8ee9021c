// The rect light's two strategies: spherical-rectangle sampling is uniform in solid angle (a
// 4 x 4 histogram of the sampled points over the rect against each cell's solid angle from the
// Van Oosterom-Strackee triangle formula, independent of the sampler's own; within 5 sigma per
// cell) and picks up where area sampling leaves off (1e-4 sr), each matching eval and the closed
// form on its side of the switch.
#include <gtest/gtest.h>

#include "lights_test_util.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

// Solid angle of the triangle a, b, c seen from the origin (Van Oosterom & Strackee 1983).
double triangle_solid_angle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = std::abs(glm::dot(a, glm::cross(b, c)));
    const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    return 2.0 * std::atan2(num, den);
}

double quad_solid_angle(const Vec3f& p, const Vec3f& corner, const Vec3f& eu, const Vec3f& ev) {
    const glm::dvec3 o(p), c(corner), u(eu), v(ev);
    const glm::dvec3 a = c - o, b = c + u - o, d = c + u + v - o, e = c + v - o;
    return triangle_solid_angle(a, b, d) + triangle_solid_angle(a, d, e);
}

}  // namespace

TEST(LightRectSampling, SphericalSamplingIsUniformInSolidAngle) {
    const Vec3f centre(0, 0, 30), eu(60, 0, 0), ev(0, 40, 0);
    const Vec3f corner = centre - 0.5f * (eu + ev);
    const RectLight rect(centre, eu, ev, Vec3f(1.f), false);
    for (const Vec3f& p : {Vec3f(0, 0, 28), Vec3f(-40, 10, 20), Vec3f(5, -3, 31)}) {
        const double total = quad_solid_angle(p, corner, eu, ev);
        ASSERT_TRUE(rect.spherical_from(p).has_value());
        EXPECT_NEAR(rect.spherical_from(p)->solid_angle(), total, 1e-6 * total);
        const int n = 4, N = 100000;
        std::vector<double> counts(n * n, 0.0);
        Rng rng(91, 0, 0);
        for (int i = 0; i < N; ++i) {
            const LightSample s = rect.sample(p, next2(rng));
            ASSERT_NEAR(s.pdf, 1.0 / total, 1e-5 / total);
            const Vec3f q = p + s.distance * s.wi - corner;
            const int a = std::clamp(int(q.x / eu.x * n), 0, n - 1), b = std::clamp(int(q.y / ev.y * n), 0, n - 1);
            counts[size_t(b * n + a)] += 1;
        }
        double worst = 0.0;
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a) {
                const double pc =
                    quad_solid_angle(p, corner + (float(a) / n) * eu + (float(b) / n) * ev, eu / float(n), ev / float(n)) /
                    total;
                worst = std::max(worst, std::abs(counts[size_t(b * n + a)] - N * pc) / std::sqrt(N * pc * (1 - pc)));
            }
        figure("spherical rect 4x4 histogram vs solid angle, max deviation (sigma)", worst, 0, 5);
        EXPECT_LT(worst, 5.0);
    }
}

TEST(LightRectSampling, BothSidesOfTheSwitch) {
    // A 10 mm square: at 300 mm (1.1e-3 sr) spherical, at 2 m (2.5e-5 sr) by area.
    const PathLight rect = RectLight(Vec3f(0.f), Vec3f(0, 10, 0), Vec3f(10, 0, 0), Vec3f(2.f), false);
    const auto* r = rect.get<RectLight>();
    for (float h : {300.f, 2000.f}) {
        const Vec3f p(0, 0, -h);
        EXPECT_EQ(r->spherical_from(p).has_value(), h < 1000.f);
        const double x = 5.0 / h;
        const double sx = std::sqrt(1 + x * x), f = 4 * (x / sx * std::atan(x / sx) * 2) / (2 * kPi);
        const MeanVar e = irradiance_by_sampling(rect, p, Vec3f(0, 0, 1), 20000, 92);
        const double want = kPi * 2 * f, tol = 4 * e.std_error() + 1e-4 * want;
        figure(("10 mm square at " + std::to_string(int(h)) + " mm").c_str(), e.mean, want, tol);
        EXPECT_NEAR(e.mean, want, tol);
        Rng rng(93, 0, 0);
        for (int i = 0; i < 2000; ++i) {
            const LightSample s = rect.sample(p, next2(rng));
            ASSERT_GT(s.pdf, 0.f);
            ASSERT_NEAR(rect.pdf(p, s.wi), s.pdf, 1e-3f * s.pdf);
        }
    }
    // A parallelogram never samples spherically; a point in the plane gets no sample.
    const RectLight skew(Vec3f(0.f), Vec3f(10, 0, 0), Vec3f(3, 10, 0), Vec3f(1.f), false);
    EXPECT_FALSE(skew.spherical_from(Vec3f(0, 0, 5)).has_value());
    EXPECT_EQ(r->sample(Vec3f(20, 0, 0), Vec2f(0.3f, 0.3f)).pdf, 0.f);
}
