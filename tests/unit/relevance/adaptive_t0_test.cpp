// T₀ of seed 000 (eq. 4-7) against its closed form, and the T_max bound (§V).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/integrator/relevance.h"

using namespace voxray;

namespace {

// The visible opacity of the furthest of n relevant contributions at opacity T (seed eq. 4).
double furthest(double t, double n) { return t * std::pow(1.0 - t, n - 1.0); }

}  // namespace

TEST(RelevanceT0, MatchesClosedFormForCounts) {
    // Unbounded (T_max = 1): T₀ = 1/n; the furthest contribution then has (1/n)(1 - 1/n)^(n-1).
    struct Case { double n, t0, furthest; };
    const Case cases[] = {
        {1, 1.0, 1.0},
        {2, 0.5, 0.25},
        {4, 0.25, 0.10546875},               // 0.25 * 0.75^3
        {17, 1.0 / 17, 0.022299137171643},   // the seed's figure 1: 17 of 22 samples relevant
        {100, 0.01, 0.003697296376497},      // 0.01 * 0.99^99
    };
    for (const Case& c : cases) {
        const float t0 = adaptive_t0(c.n, 1.f);
        std::printf("n = %5.0f: T0 = %.9f (closed form %.9f), furthest opacity %.12f (hand %.12f)\n", c.n, t0, c.t0,
                    furthest(t0, c.n), c.furthest);
        EXPECT_NEAR(t0, c.t0, 1e-7) << "n = " << c.n;
        EXPECT_NEAR(furthest(t0, c.n), c.furthest, 1e-8) << "n = " << c.n;
    }
}

TEST(RelevanceT0, MaximisesTheFurthestContribution) {
    // The derivative (1 - nT)(1 - T)^(n-2) vanishes at T = 1/n: no T on a fine grid does better.
    for (double n : {2.0, 3.0, 9.0, 17.0, 50.0}) {
        const double t0 = adaptive_t0(n, 1.f), best = furthest(t0, n);
        double grid_best = 0.0, grid_t = 0.0;
        for (int i = 1; i < 100000; ++i) {
            const double t = i / 100000.0;
            if (furthest(t, n) > grid_best) { grid_best = furthest(t, n); grid_t = t; }
        }
        std::printf("n = %4.0f: argmax on grid %.5f vs 1/n %.5f; max %.9f vs %.9f\n", n, grid_t, t0, grid_best, best);
        EXPECT_LE(grid_best, best + 1e-9) << "n = " << n;
        EXPECT_NEAR(grid_t, 1.0 / n, 1e-5) << "n = " << n;
    }
}

TEST(RelevanceT0, BoundedByTmax) {
    // Few relevant samples would make 1/n large: T_max caps it (seed: 0.1-0.2 works).
    EXPECT_FLOAT_EQ(adaptive_t0(2.0, 0.12f), 0.12f);
    EXPECT_FLOAT_EQ(adaptive_t0(8.0, 0.12f), 0.12f);            // 1/8 = 0.125 > 0.12
    EXPECT_FLOAT_EQ(adaptive_t0(9.0, 0.12f), 1.f / 9.f);         // 0.111 < 0.12
    EXPECT_FLOAT_EQ(adaptive_t0(0.5, 1.f), 1.f);                 // n < 1: never above 1
    EXPECT_FLOAT_EQ(adaptive_t0(0.0, 0.12f), 0.12f);             // nothing on the map: the bound
    for (double n = 0.25; n < 1000.0; n *= 1.7) {
        const float t0 = adaptive_t0(n, 0.2f);
        EXPECT_LE(t0, 0.2f) << "n = " << n;
        EXPECT_GT(t0, 0.f) << "n = " << n;
    }
}
