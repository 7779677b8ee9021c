// Exact optical depth for trilinear sigma_t (src/integrator/path/analytic_tracking.h) against
// truths that do not use it:
// - the cubic along a ray in one lattice cell against the trilinear interpolant itself,
//   integrated by fine quadrature;
// - transmittance along whole rays against midpoint quadrature of the medium's sigma_t;
// - free flights against the inverse of that quadrature;
// - the law of free-flight distances against delta tracking's, within k = 4 standard errors
//   of N independent samples with fixed seeds.
#include <gtest/gtest.h>

#include <random>

#include "integrator/path/analytic_tracking.h"
#include "medium_test_util.h"

using namespace voxray;
using namespace voxray::test_media;

namespace {

constexpr double kSigmas = 4.0;

// A smooth heterogeneous field, 0 to 0.25 per mm, with an empty corner region.
double smooth_field(const Vec3d& p) {
    const double v = 0.12 * (1.0 + std::sin(p.x / 3.0) * std::cos(p.y / 4.0)) * std::exp(-glm::dot(p, p) / 300.0);
    return p.x + p.y > 12.0 ? 0.0 : v;
}

// The physical medium sigma_t = value, pre-classified (an f32 sigma_t grid, trilinear).
MediumDesc pre_classified() {
    MediumDesc m = MediumRig::identity_medium();
    m.classification = MediumClassification::pre;
    return m;
}

// int sigma_t over [t0, t1] by the midpoint rule in n steps.
double quadrature_depth(const VolumeMedium<float>& m, const IndexRay& r, double t0, double t1, int n = 40000) {
    const double dt = (t1 - t0) / n;
    double tau = 0.0;
    for (int i = 0; i < n; ++i) tau += m.sigma_t(r.at(float(t0 + (i + 0.5) * dt))) * dt;
    return tau;
}

const Vec3f kDirections[] = {Vec3f(1, 0, 0), glm::normalize(Vec3f(1, 1, 0)), glm::normalize(Vec3f(0.2f, -0.5f, 1)),
                             glm::normalize(Vec3f(-1, 0.1f, 0.3f))};

}  // namespace

TEST(AnalyticTracking, CellCubicIntegratesTheTrilinearInterpolantExactly) {
    std::mt19937 gen(5);
    std::uniform_real_distribution<float> unit(0.f, 1.f);
    for (int trial = 0; trial < 200; ++trial) {
        float v[2][2][2];
        float* f = &v[0][0][0];
        for (int i = 0; i < 8; ++i) f[i] = 3.f * unit(gen);
        const Vec3f local(unit(gen), unit(gen), unit(gen));
        const Vec3f d = glm::normalize(Vec3f(unit(gen) - 0.5f, unit(gen) - 0.5f, unit(gen) - 0.5f)) * (0.5f + unit(gen));
        // The longest s keeping local + d s inside the cell.
        float len = kInfinity;
        for (int a = 0; a < 3; ++a) {
            if (d[a] > 0.f) len = std::min(len, (1.f - local[a]) / d[a]);
            if (d[a] < 0.f) len = std::min(len, -local[a] / d[a]);
        }
        const CellPolynomial p = CellPolynomial::of(v, local, d);
        double truth = 0.0;
        const int n = 4000;
        for (int i = 0; i < n; ++i) {
            const float s = (float(i) + 0.5f) * len / n;
            truth += trilinear_in_cell(v, local + d * s) * double(len) / n;
            if (i % 400 == 0) ASSERT_NEAR(p.value(s), trilinear_in_cell(v, local + d * s), 1e-4) << "trial " << trial;
        }
        ASSERT_NEAR(p.integral(len), truth, 1e-4 * (1.0 + truth)) << "trial " << trial;
        // solve() inverts it: integral(solve(x)) = x.
        for (const float fraction : {0.01f, 0.3f, 0.5f, 0.77f, 0.999f}) {
            const float target = fraction * p.integral(len);
            ASSERT_NEAR(p.integral(p.solve(target, len)), target, 1e-5 * (1.0 + target)) << "trial " << trial;
        }
    }
}

TEST(AnalyticTracking, TransmittanceEqualsQuadratureOfTheField) {
    // Half the field: every ray keeps T > 0.1, above the roulette, where the estimate is exact.
    MediumRig rig(field_volume(48, 0.75, [](const Vec3d& p) { return 0.5 * smooth_field(p); }), pre_classified());
    const TrilinearF32* sigma = rig.medium->sigma_trilinear();
    ASSERT_NE(sigma, nullptr);
    TrackingCounters c;
    Rng rng(1, 2, 3);
    for (const Vec3f& dir : kDirections) {
        const Ray ray{Vec3f(1.f, -2.f, 0.5f) - 80.f * dir, dir};
        const IndexRay r = rig.medium->index_ray(ray);
        ASSERT_FALSE(r.iv.empty());
        const double truth = std::exp(-quadrature_depth(*rig.medium, r, r.iv.t0, r.iv.t1));
        ASSERT_GT(truth, 0.1) << "the ray must stay above the roulette for the comparison to be exact";
        const float t = analytic_transmittance(*sigma, rig.medium->majorants(), r, r.iv.t0, r.iv.t1, rng, c);
        EXPECT_NEAR(t, truth, 2e-5) << "direction " << dir.x << ", " << dir.y << ", " << dir.z;
    }
}

TEST(AnalyticTracking, FreeFlightsInvertTheOpticalDepth) {
    // Thicker: sigma_t up to 1 per mm, so most flights end inside.
    MediumRig rig(field_volume(48, 0.75, [](const Vec3d& p) { return 4.0 * smooth_field(p); }), pre_classified());
    const TrilinearF32* sigma = rig.medium->sigma_trilinear();
    TrackingCounters c;
    for (const Vec3f& dir : kDirections) {
        const Ray ray{Vec3f(1.f, -2.f, 0.5f) - 80.f * dir, dir};
        const IndexRay r = rig.medium->index_ray(ray);
        const double total = quadrature_depth(*rig.medium, r, r.iv.t0, r.iv.t1);
        for (const double u : {0.02, 0.2, 0.5, 0.8, 0.95, 0.999}) {
            float left = float(-std::log(1.0 - u));
            const float t = analytic_collision(*sigma, rig.medium->majorants(), r, r.iv.t0, r.iv.t1, left, c);
            if (-std::log(1.0 - u) > total) {
                EXPECT_EQ(t, kInfinity) << "u " << u << ": the flight leaves (optical depth " << total << ")";
                EXPECT_NEAR(left, -std::log(1.0 - u) - total, 1e-4) << "what is left to spend";
                continue;
            }
            ASSERT_LT(t, kInfinity) << "u " << u;
            EXPECT_NEAR(quadrature_depth(*rig.medium, r, r.iv.t0, t), -std::log(1.0 - u), 2e-4) << "u " << u;
        }
    }
}

TEST(AnalyticTracking, FreeFlightLawEqualsDeltaTrackings) {
    // The mean of min(t, end) and the escape probability over N flights of each method.
    MediumRig rig(field_volume(48, 0.75, [](const Vec3d& p) { return 4.0 * smooth_field(p); }), pre_classified());
    const TrilinearF32* sigma = rig.medium->sigma_trilinear();
    TrackingCounters c;
    constexpr int n = 40000;
    for (const Vec3f& dir : kDirections) {
        const Ray ray{Vec3f(1.f, -2.f, 0.5f) - 80.f * dir, dir};
        const IndexRay r = rig.medium->index_ray(ray);
        double sum[2] = {0, 0}, sum2[2] = {0, 0};
        int escaped[2] = {0, 0};
        for (int i = 0; i < n; ++i) {
            Rng rng(77, uint64_t(i), 0);
            float left = -std::log(1.f - rng.uniform());
            const float ta = analytic_collision(*sigma, rig.medium->majorants(), r, r.iv.t0, r.iv.t1, left, c);
            const float td = sample_collision(*rig.medium, r, r.iv.t0, r.iv.t1, rng, c);
            const float t[2] = {ta, td};
            for (int m = 0; m < 2; ++m) {
                const double x = std::min(t[m], r.iv.t1) - r.iv.t0;
                sum[m] += x, sum2[m] += x * x;
                escaped[m] += t[m] == kInfinity;
            }
        }
        double mean[2], se[2];
        for (int m = 0; m < 2; ++m) {
            mean[m] = sum[m] / n;
            se[m] = std::sqrt(std::max(sum2[m] / n - mean[m] * mean[m], 0.0) / n);
        }
        EXPECT_NEAR(mean[0], mean[1], kSigmas * std::hypot(se[0], se[1])) << "mean flight, analytic vs delta";
        const double truth = std::exp(-quadrature_depth(*rig.medium, r, r.iv.t0, r.iv.t1));
        for (int m = 0; m < 2; ++m)
            EXPECT_NEAR(double(escaped[m]) / n, truth, kSigmas * std::sqrt(truth * (1 - truth) / n) + 1e-4)
                << (m ? "delta" : "analytic") << " escape probability vs exp(-tau) " << truth;
    }
    EXPECT_EQ(c.bound_violations, 0u);
}
