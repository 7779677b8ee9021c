// Swept distances against brute force (dense sampling of t) and against the closed forms of
// simple sweeps: a ball moving horizontally is a capsule, a flat end mill a stadium prism, a
// ball on any ramp below its centres a capsule.
#include <gtest/gtest.h>

#include <random>

#include "voxray/mill/cutting/swept_volume.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

// min over t of the part's distance, by sampling t densely (n + 1 samples), then golden-section
// search on the bracket of the best sample (f is convex, so the minimum lies there) to ~1e-12 mm.
double brute_swept(const Profile& pr, const Vec3d& a, const Vec3d& b, const Vec3d& x, int n = 4000) {
    auto f = [&](double t) {
        const Vec3d p = x - a - t * (b - a);
        return profile_sdf(pr, std::hypot(p.x, p.y), p.z);
    };
    int best = 0;
    double fb = f(0.0);
    for (int i = 1; i <= n; ++i)
        if (double v = f(double(i) / n); v < fb) fb = v, best = i;
    double lo = std::max(0.0, double(best - 1) / n), hi = std::min(1.0, double(best + 1) / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo), f1 = f(t1), f2 = f(t2);
    for (int it = 0; it < 80; ++it) {
        if (f1 < f2) hi = t2, t2 = t1, f2 = f1, t1 = hi - g * (hi - lo), f1 = f(t1);
        else lo = t1, t1 = t2, f1 = f2, t2 = lo + g * (hi - lo), f2 = f(t2);
    }
    return std::min({fb, f1, f2});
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

TEST(MillSweep, FlatAndBullNoseRampsMatchADenseMinimum) {
    // The ramp closed forms (lower end, side, flat's side/bottom kink, corner circle) and their
    // certificates, against brute force: never below the minimum, at most kSweptTolerance above.
    // Points around the tool at a random t: anywhere near it, near the bottom rim or corner arc,
    // near the top of the flutes, on the axis.
    struct Case {
        const char* name;
        Profile pr;
    };
    const Case cases[] = {{"flat 6", flat_end_mill(6, 10).cutter()},
                          {"bull 6 r1", bull_nose_mill(6, 1, 10).cutter()},
                          {"bull 8 r1.5", bull_nose_mill(8, 1.5, 12).cutter()},
                          {"shank 6 at 10", flat_end_mill(6, 10).shank()}};
    struct Move {
        const char* name;
        Vec3d d;
    };
    const Move moves[] = {{"shallow 0.1 over 4", Vec3d(4, 0, -0.1)},   {"shallow diagonal up", Vec3d(2.5, -3, 0.1)},
                          {"45 deg down", Vec3d(2, 2, -2.8284)},       {"45 deg up", Vec3d(-3, 1, 3.1623)},
                          {"nearly vertical", Vec3d(0.01, 0.005, -3)}, {"steep up", Vec3d(-0.3, 0.4, 5)}};
    std::mt19937 rng(1818);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int inside = 0, outside = 0;
    double worst = 0.0;
    for (const Case& c : cases)
        for (const Move& m : moves)
            for (int n = 0; n < 400; ++n) {
                const Profile& pr = c.pr;
                const Vec3d a(u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 2 - 1), b = a + m.d;
                double rho, hz;
                switch (n % 5) {
                    case 0: rho = u(rng) * (pr.radius + 1.5), hz = pr.h0 - 1.5 + u(rng) * (pr.h1 - pr.h0 + 3); break;
                    case 1: {  // within 0.4 of the corner arc (a flat end's rim)
                        const double ang = u(rng) * 1.5707963, dist = pr.corner_radius + 0.8 * u(rng) - 0.4;
                        rho = pr.radius - pr.corner_radius + dist * std::cos(ang);
                        hz = pr.h0 + pr.corner_radius - dist * std::sin(ang);
                        break;
                    }
                    case 2: rho = u(rng) * (pr.radius + 0.5), hz = pr.h1 + 0.6 * u(rng) - 0.3; break;
                    case 3: rho = 0.0, hz = pr.h0 - 1 + u(rng) * (pr.h1 - pr.h0 + 2); break;
                    default: rho = u(rng) * pr.radius, hz = pr.h0 + u(rng) * (pr.h1 - pr.h0); break;  // inside
                }
                const double ang = u(rng) * 6.2831853, t = u(rng);
                const Vec3d x = a + t * m.d + Vec3d(rho * std::cos(ang), rho * std::sin(ang), hz);
                const double s = swept_profile_sdf(pr, a, b, x), ref = brute_swept(pr, a, b, x, 20000);
                ASSERT_GE(s, ref - 1e-9) << c.name << ", " << m.name << ": below the minimum at x=(" << x.x << "," << x.y << ","
                                         << x.z << ") a=(" << a.x << "," << a.y << "," << a.z << ")";
                ASSERT_LE(s, ref + kSweptTolerance + 1e-9) << c.name << ", " << m.name << " at x=(" << x.x << "," << x.y << ","
                                                           << x.z << ") a=(" << a.x << "," << a.y << "," << a.z << ")";
                worst = std::max(worst, s - ref);
                ++(ref < 0.0 ? inside : outside);
            }
    EXPECT_GT(inside, 5000);
    EXPECT_GT(outside, 1500);
    std::printf("[ figure ] flat/bull ramps: worst excess over the dense minimum %.2e mm\n", worst);
}
