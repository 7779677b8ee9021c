// Delta tracking and ratio tracking against closed forms and quadrature: Beer-Lambert through a
// homogeneous slab, the exponential law of free-flight distances, and the transmittance of a
// heterogeneous field by fine quadrature of its sigma_t (the truth does not involve the
// trackers or the majorants). Every estimate is a mean of N independent samples with fixed
// seeds; each assertion allows k = 4 standard errors, stated in the message.
#include <gtest/gtest.h>

#include "integrator/path/tracking.h"
#include "medium_test_util.h"

using namespace voxray;
using namespace voxray::test_media;

namespace {

constexpr double kSigmas = 4.0;

// exp(-int sigma_t) along the ray over its index interval, by the midpoint rule in n steps.
double quadrature_transmittance(const VolumeMedium<float>& m, const IndexRay& r, int n = 20000) {
    const double t0 = r.iv.t0, t1 = r.iv.t1, dt = (t1 - t0) / n;
    double tau = 0.0;
    for (int i = 0; i < n; ++i) tau += m.sigma_t(r.at(float(t0 + (i + 0.5) * dt))) * dt;
    return std::exp(-tau);
}

// A smooth heterogeneous field, 0 to 0.25 per mm, with an empty corner region.
double smooth_field(const Vec3d& p) {
    const double v = 0.12 * (1.0 + std::sin(p.x / 3.0) * std::cos(p.y / 4.0)) * std::exp(-glm::dot(p, p) / 300.0);
    return p.x + p.y > 12.0 ? 0.0 : v;
}

struct Estimate {
    double mean = 0, stderr_ = 0;
};

Estimate delta_escape(const VolumeMedium<float>& m, const IndexRay& r, int n, uint64_t seed, TrackingCounters& c) {
    int escaped = 0;
    for (int i = 0; i < n; ++i) {
        Rng rng(seed, uint64_t(i), 0);
        if (sample_collision(m, r, r.iv.t0, r.iv.t1, rng, c) == kInfinity) ++escaped;
    }
    const double p = double(escaped) / n;
    return {p, std::sqrt(std::max(p * (1 - p), 1.0 / n) / n)};
}

Estimate ratio_mean(const VolumeMedium<float>& m, const IndexRay& r, int n, uint64_t seed, TrackingCounters& c) {
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        Rng rng(seed, uint64_t(i), 1);
        const double t = ratio_transmittance(m, r, r.iv.t0, r.iv.t1, rng, c);
        sum += t;
        sum2 += t * t;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(sum2 / n - mean * mean, 1e-12) / n)};
}

}  // namespace

TEST(Tracking, BeerLambertThroughHomogeneousSlab) {
    // sigma_t = 0.05 per mm over a 40 mm cube: T = exp(-0.05 L) along any chord of length L.
    MediumRig rig(field_volume(41, 1.0, [](const Vec3d&) { return 0.05; }));
    TrackingCounters c;
    for (const Vec3f dir : {Vec3f(1, 0, 0), glm::normalize(Vec3f(1, 0.3f, 0.2f))}) {
        const Ray ray{Vec3f(0.5f, -0.25f, 0.1f) - 100.f * dir, dir};
        const IndexRay r = rig.medium->index_ray(ray);
        ASSERT_FALSE(r.iv.empty());
        const double expected = std::exp(-0.05 * (r.iv.t1 - r.iv.t0));
        const Estimate e = delta_escape(*rig.medium, r, 40000, 11, c);
        EXPECT_NEAR(e.mean, expected, kSigmas * e.stderr_) << "delta tracking, chord " << r.iv.t1 - r.iv.t0 << " mm";
    }
    EXPECT_EQ(c.bound_violations, 0u);
}

TEST(Tracking, FreeFlightDistancesAreExponential) {
    // In a homogeneous medium P(t < s) = 1 - exp(-sigma s): the empirical CDF at five distances.
    MediumRig rig(field_volume(41, 1.0, [](const Vec3d&) { return 0.08; }));
    const IndexRay r = rig.medium->index_ray(Ray{Vec3f(-100.f, 0.f, 0.f), Vec3f(1, 0, 0)});
    const int n = 40000;
    std::vector<float> d;
    TrackingCounters c;
    for (int i = 0; i < n; ++i) {
        Rng rng(5, uint64_t(i), 0);
        const float t = sample_collision(*rig.medium, r, r.iv.t0, r.iv.t1, rng, c);
        d.push_back(t == kInfinity ? kInfinity : t - r.iv.t0);
    }
    for (float s : {2.f, 5.f, 10.f, 20.f, 35.f}) {
        const double p = double(std::count_if(d.begin(), d.end(), [&](float t) { return t < s; })) / n;
        const double expected = 1.0 - std::exp(-0.08 * s);
        EXPECT_NEAR(p, expected, kSigmas * std::sqrt(expected * (1 - expected) / n)) << "P(t < " << s << ")";
    }
}

TEST(Tracking, DeltaAndRatioTrackingAgreeWithQuadratureOnHeterogeneousField) {
    MediumRig rig(field_volume(48, 0.75, smooth_field));
    TrackingCounters c;
    const Vec3f dirs[] = {Vec3f(1, 0, 0), glm::normalize(Vec3f(1, 1, 0)), glm::normalize(Vec3f(0.2f, -0.5f, 1)),
                          glm::normalize(Vec3f(-1, 0.1f, 0.3f))};
    for (const Vec3f& dir : dirs) {
        const Ray ray{Vec3f(1.f, -2.f, 0.5f) - 80.f * dir, dir};
        const IndexRay r = rig.medium->index_ray(ray);
        ASSERT_FALSE(r.iv.empty());
        const double truth = quadrature_transmittance(*rig.medium, r);
        const Estimate delta = delta_escape(*rig.medium, r, 30000, 21, c);
        const Estimate ratio = ratio_mean(*rig.medium, r, 30000, 22, c);
        EXPECT_NEAR(delta.mean, truth, kSigmas * delta.stderr_) << "delta tracking vs quadrature " << truth;
        EXPECT_NEAR(ratio.mean, truth, kSigmas * ratio.stderr_) << "ratio tracking vs quadrature " << truth;
        // Ratio tracking is the lower-variance estimator of the two here.
        EXPECT_LT(ratio.stderr_, delta.stderr_);
    }
    EXPECT_EQ(c.bound_violations, 0u);
}

TEST(Tracking, EmptySpaceCostsNoCollisions) {
    // Material only in x < 0: a ray along +x in x > 0 crosses only cells of majorant 0.
    MediumRig rig(field_volume(65, 1.0, [](const Vec3d& p) { return p.x < -9.0 ? 0.2 : 0.0; }));
    const IndexRay r = rig.medium->index_ray(Ray{Vec3f(0.f, 0.f, 0.f), Vec3f(1, 0, 0)});
    TrackingCounters c;
    for (int i = 0; i < 1000; ++i) {
        Rng rng(3, uint64_t(i), 0);
        EXPECT_EQ(sample_collision(*rig.medium, r, r.iv.t0, r.iv.t1, rng, c), kInfinity);
        EXPECT_EQ(ratio_transmittance(*rig.medium, r, r.iv.t0, r.iv.t1, rng, c), 1.f);
    }
    EXPECT_EQ(c.tentative, 0u);
}
