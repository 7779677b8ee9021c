// CIEDE2000 against Sharma, Wu & Dalal (2005), Table 1 (pairs 1, 2, 3, 7, 11, 13, 17, 25), and
// the Lab conversion at known points.
#include <gtest/gtest.h>

#include "voxray/analysis/sweep.h"

using namespace voxray;

TEST(DeltaE2000, SharmaTestPairs) {
    struct Row { Lab a, b; double de; };
    const Row rows[] = {
        {{50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
        {{50.0, 3.1571, -77.2803}, {50.0, 0.0, -82.7485}, 2.8615},
        {{50.0, 2.8361, -74.0200}, {50.0, 0.0, -82.7485}, 3.4412},
        {{50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},
        {{50.0, 2.4900, -0.0010}, {50.0, -2.4900, 0.0009}, 7.1792},
        {{50.0, 2.4900, -0.0010}, {50.0, -2.4900, 0.0011}, 7.2195},
        {{50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
        {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    };
    for (const Row& r : rows) {
        EXPECT_NEAR(delta_e_2000(r.a, r.b), r.de, 5e-5) << r.a.L << " " << r.a.a << " " << r.a.b;
        EXPECT_NEAR(delta_e_2000(r.b, r.a), r.de, 5e-5) << "symmetric";
    }
    EXPECT_EQ(delta_e_2000(Lab{40, 10, -5}, Lab{40, 10, -5}), 0.0);
}

TEST(DeltaE2000, LabOfWhiteBlackAndGrey) {
    const Lab w = lab_from_linear_srgb(Vec3d(1.0));
    EXPECT_NEAR(w.L, 100.0, 1e-3);
    EXPECT_NEAR(w.a, 0.0, 1e-2);
    EXPECT_NEAR(w.b, 0.0, 1e-2);
    EXPECT_NEAR(lab_from_linear_srgb(Vec3d(0.0)).L, 0.0, 1e-9);
    EXPECT_NEAR(lab_from_linear_srgb(Vec3d(0.18)).L, 49.496, 1e-2);  // 18% grey: L* = 116 * 0.18^(1/3) - 16
}
