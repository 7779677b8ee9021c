#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "voxray/colour/cie_lab_luv.h"
#include "voxray/colour/colour_spaces.h"

using namespace voxray;

namespace {

const Vec3d kD65 = xy_to_xyz(kWhiteD65);

// Dark colours below the linear-toe threshold, mid tones, a saturated one and one brighter than
// the white.
const std::array<Vec3d, 6> kSamples{Vec3d(0.001, 0.0008, 0.002), Vec3d(0.004, 0.005, 0.003),
                                    Vec3d(0.2, 0.18, 0.25),       Vec3d(0.41, 0.21, 0.02),
                                    Vec3d(0.18, 0.07, 0.95),      Vec3d(1.3, 1.4, 1.2)};

struct SharmaPair {
    Lab first, second;
    double delta_e;
};

// Sharma, Wu and Dalal (2005), "The CIEDE2000 Color-Difference Formula: Implementation Notes,
// Supplementary Test Data, and Mathematical Observations", Color Res. Appl. 30(1), 21-30,
// Table 1: all 34 pairs, printed to four decimals. Pairs 7-16 sit on the formula's hue
// discontinuities (mean and difference of hues near 180 degrees apart, achromatic colours).
constexpr std::array<SharmaPair, 34> kSharmaTable1{{
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
}};

}  // namespace

TEST(ColourDeltaE2000, MatchesSharmaWuDalalTable1BothWays) {
    for (size_t i = 0; i < kSharmaTable1.size(); ++i) {
        const SharmaPair& pair = kSharmaTable1[i];
        EXPECT_NEAR(delta_e_2000(pair.first, pair.second), pair.delta_e, 1e-4) << "pair " << i + 1;
        EXPECT_NEAR(delta_e_2000(pair.second, pair.first), pair.delta_e, 1e-4) << "pair " << i + 1;
    }
}

TEST(ColourDeltaE2000, IsZeroForEqualColoursIncludingGrey) {
    EXPECT_EQ(delta_e_2000(Lab{50, 0, 0}, Lab{50, 0, 0}), 0.0);
    EXPECT_EQ(delta_e_2000(Lab{40, 20, -30}, Lab{40, 20, -30}), 0.0);
}

// Above the toe, L* = 116 (Y/Yn)^(1/3) - 16.
TEST(ColourLab, LightnessOfHalfLuminanceIsTheClosedForm) {
    const double expected = 116.0 * std::cbrt(0.5) - 16.0;  // 76.0692...
    Vec3d half_white = 0.5 * kD65;
    EXPECT_NEAR(xyz_to_lab(half_white, kD65).L, expected, 1e-12);
    EXPECT_NEAR(xyz_to_luv(half_white, kD65).L, expected, 1e-12);
    EXPECT_NEAR(xyz_to_lab(half_white, kD65).a, 0.0, 1e-12);
    EXPECT_NEAR(xyz_to_luv(half_white, kD65).u, 0.0, 1e-12);
}

// With the exact constants the toe meets the cube root at Y/Yn = 216/24389, where L* = 8.
TEST(ColourLab, ToeMeetsTheCubeRootWithoutAJump) {
    const double epsilon = 216.0 / 24389.0;
    Vec3d at(0.0, epsilon, 0.0), above(0.0, epsilon * (1 + 1e-12), 0.0);
    EXPECT_NEAR(xyz_to_lab(at, Vec3d(1.0)).L, 8.0, 1e-12);
    EXPECT_NEAR(xyz_to_lab(above, Vec3d(1.0)).L, 8.0, 1e-9);
}

TEST(ColourLab, WhiteIsLightness100WithNoChroma) {
    Lab lab = xyz_to_lab(kD65, kD65);
    Luv luv = xyz_to_luv(kD65, kD65);
    EXPECT_NEAR(lab.L, 100.0, 1e-12);
    EXPECT_NEAR(std::hypot(lab.a, lab.b), 0.0, 1e-12);
    EXPECT_NEAR(luv.L, 100.0, 1e-12);
    EXPECT_NEAR(std::hypot(luv.u, luv.v), 0.0, 1e-12);
}

TEST(ColourLab, LabAndLuvRoundTrip) {
    for (const Vec3d& xyz : kSamples) {
        Vec3d via_lab = lab_to_xyz(xyz_to_lab(xyz, kD65), kD65);
        Vec3d via_luv = luv_to_xyz(xyz_to_luv(xyz, kD65), kD65);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(via_lab[i], xyz[i], 1e-10) << "Lab, sample Y " << xyz.y;
            EXPECT_NEAR(via_luv[i], xyz[i], 1e-10) << "Luv, sample Y " << xyz.y;
        }
    }
}

TEST(ColourLab, BlackIsZeroInLuvBothWays) {
    Luv black = xyz_to_luv(Vec3d(0.0), kD65);
    EXPECT_EQ(black.L, 0.0);
    EXPECT_EQ(black.u, 0.0);
    EXPECT_EQ(black.v, 0.0);
    EXPECT_EQ(luv_to_xyz(black, kD65), Vec3d(0.0));
}
