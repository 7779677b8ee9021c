// Swept distances against brute force (dense sampling of t) and against the closed forms of
// simple sweeps: a ball moving horizontally is a capsule, a flat end mill a stadium prism, a
// ball on any ramp below its centres a capsule.
#include <gtest/gtest.h>

#include <random>

#include "voxray/mill/cutting/swept_volume.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

// min over t of the part's distance, by sampling t densely and refining around the best sample.
double brute_swept(const Profile& pr, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    auto f = [&](double t) {
        const Vec3d p = x - a - t * (b - a);
        return profile_sdf(pr, std::hypot(p.x, p.y), p.z);
    };
    const int n = 4000;
    int best = 0;
    double fb = f(0.0);
    for (int i = 1; i <= n; ++i)
        if (double v = f(double(i) / n); v < fb) fb = v, best = i;
    double lo = std::max(0.0, double(best - 1) / n), hi = std::min(1.0, double(best + 1) / n);
    for (int i = 0; i <= 4000; ++i) fb = std::min(fb, f(lo + (hi - lo) * i / 4000.0));
    return fb;
}

double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
    const Vec3d d = b - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(p - a - t * d);
}

const Tool& test_tool(int i) {
    static const Tool tools[] = {flat_end_mill(6, 10), ball_end_mill(6, 10), bull_nose_mill(8, 1.5, 12)};
    return tools[i];
}

}  // namespace

TEST(MillSweep, MatchesBruteForceOnRampsHorizontalAndVerticalMoves) {
    std::mt19937 rng(88);
    std::uniform_real_distribution<double> u(-6.0, 6.0);
    int outside = 0, inside = 0;
    for (int kind = 0; kind < 3; ++kind)
        for (int m = 0; m < 40; ++m) {
            const Tool& tool = test_tool(m % 3);
            const Vec3d a(u(rng), u(rng), u(rng));
            Vec3d b(u(rng), u(rng), u(rng));
            if (kind == 1) b.z = a.z;               // horizontal
            if (kind == 2) b.x = a.x, b.y = a.y;    // vertical
            for (int n = 0; n < 25; ++n) {
                const Vec3d x(u(rng) * 1.5, u(rng) * 1.5, u(rng) * 2.0);
                const double s = swept_sdf(tool, a, b, x), ref = brute_swept(tool.cutter(), a, b, x);
                if (kind == 2 && ref < 0.0) {
                    // Vertical moves give the exact distance of the swept solid, which inside is
                    // deeper than the deepest single position.
                    EXPECT_LE(s, ref + 1e-12);
                    EXPECT_LT(s, 0.0);
                    ++inside;
                    continue;
                }
                // The brute force overestimates by at most |d| / 4000^2-ish; the sweep by 1e-6.
                EXPECT_NEAR(s, ref, 2e-6) << "kind " << kind << " tool " << m % 3 << " a=(" << a.x << "," << a.y << ","
                                          << a.z << ") b=(" << b.x << "," << b.y << "," << b.z << ") x=(" << x.x << ","
                                          << x.y << "," << x.z << ")";
                ++(ref < 0.0 ? inside : outside);
            }
        }
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 1000);
}

TEST(MillSweep, VerticalMoveIsTheLengthenedCutter) {
    const Tool flat = flat_end_mill(6, 10);
    const Vec3d top(1, 2, 5), bottom(1, 2, -3);
    for (const Vec3d& x : {Vec3d(1, 2, -4), Vec3d(5, 2, 0), Vec3d(1, 2, 17), Vec3d(1, 2, 0), Vec3d(1, 4.5, 9)}) {
        // The solid is rho <= 3, -3 <= z <= 15.
        Profile tall = flat.cutter();
        tall.h1 = 18;
        const double expected = profile_sdf(tall, std::hypot(x.x - 1, x.y - 2), x.z + 3);
        EXPECT_DOUBLE_EQ(swept_sdf(flat, top, bottom, x), expected);
        EXPECT_DOUBLE_EQ(swept_sdf(flat, bottom, top, x), expected);  // direction does not matter
    }
    EXPECT_DOUBLE_EQ(swept_sdf(flat, top, bottom, Vec3d(1, 2, -4)), 1.0);
    EXPECT_DOUBLE_EQ(swept_sdf(flat, top, bottom, Vec3d(1, 2, 0)), -3.0);  // 3 from the side
}

TEST(MillSweep, HorizontalBallIsACapsuleAndFlatIsAStadiumPrism) {
    const Tool ball = ball_end_mill(6, 10), flat = flat_end_mill(4, 8);
    const Vec3d a(-3, 1, 0.5), b(7, -2, 0.5);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-8.0, 10.0), z(-4.0, 3.5);
    for (int n = 0; n < 2000; ++n) {
        const Vec3d x(u(rng), u(rng), z(rng));
        // Below the ball centres (z < 3.5) the sweep is the capsule about the centre segment.
        const double capsule = segment_distance(x, a + Vec3d(0, 0, 3), b + Vec3d(0, 0, 3)) - 3.0;
        EXPECT_NEAR(swept_sdf(ball, a, b, x), capsule, 1e-12);
        // The flat end mill: the 2-D stadium of radius 2 about a.xy-b.xy, extruded over 0.5..8.5.
        const double d2 = segment_distance(Vec3d(x.x, x.y, 0), Vec3d(a.x, a.y, 0), Vec3d(b.x, b.y, 0)) - 2.0;
        const double dz = std::max(0.5 - x.z, x.z - 8.5);
        const double prism = std::hypot(std::max(d2, 0.0), std::max(dz, 0.0)) + std::min(std::max(d2, dz), 0.0);
        EXPECT_NEAR(swept_sdf(flat, a, b, x), prism, 1e-12);
    }
}

TEST(MillSweep, BallRampBelowItsCentresIsACapsule) {
    // For points below every ball centre the cutter's distance is the ball's, so any sweep is
    // the capsule about the segment of centres: the ramp minimiser against a closed form.
    const Tool ball = ball_end_mill(6, 10);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-8.0, 8.0);
    double worst = 0.0;
    for (int m = 0; m < 50; ++m) {
        const Vec3d a(u(rng), u(rng), u(rng) * 0.3), b(u(rng), u(rng), u(rng) * 0.3);
        const double zmax = std::min(a.z, b.z) + 3.0;
        for (int n = 0; n < 40; ++n) {
            const Vec3d x(u(rng), u(rng), zmax - std::abs(u(rng)) * 0.6);
            const double capsule = segment_distance(x, a + Vec3d(0, 0, 3), b + Vec3d(0, 0, 3)) - 3.0;
            const double s = swept_sdf(ball, a, b, x);
            EXPECT_GE(s, capsule - 1e-12);  // never below the minimum
            worst = std::max(worst, s - capsule);
        }
    }
    EXPECT_LE(worst, kSweptTolerance);
}

TEST(MillSweep, BallRampNearTheFluteTopMatchesBruteForce) {
    // A ball's ramps take a closed form (the parallelogram of sphere centres) certified by the
    // cutter's own distance; near the flat top of the flutes the certificate fails and the
    // general minimiser answers. Both must agree with brute force there.
    const Tool ball = ball_end_mill(6, 8);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec3d a(0, 0, 0), b(6, 2, -1.5);
    double worst = 0.0;
    for (int n = 0; n < 400; ++n) {
        const double t = 0.5 + 0.5 * u(rng);
        const Vec3d x = a + t * (b - a) + Vec3d(4.0 * u(rng), 4.0 * u(rng), 8.0 + 1.5 * u(rng));
        worst = std::max(worst, std::abs(swept_sdf(ball, a, b, x) - brute_swept(ball.cutter(), a, b, x)));
    }
    EXPECT_LE(worst, 2e-6);
}

TEST(MillSweep, BodyIsTheShankAndHolder) {
    Tool t = flat_end_mill(6, 10);
    t.shank_length = 20;
    const Vec3d a(0, 0, 0), b(10, 0, 0);
    EXPECT_NEAR(swept_body_sdf(t, a, b, Vec3d(5, 4, 15)), 1.0, 1e-12);   // beside the shank
    EXPECT_NEAR(swept_body_sdf(t, a, b, Vec3d(5, 0, 8)), 2.0, 1e-12);    // below it, in the flutes
    EXPECT_NEAR(swept_body_sdf(t, a, b, Vec3d(5, 0, 35)), 5.0, 1e-12);
    t.holder_diameter = 30, t.holder_length = 10;
    EXPECT_NEAR(swept_body_sdf(t, a, b, Vec3d(5, 0, 35)), -5.0, 1e-12);  // now inside the holder
}
