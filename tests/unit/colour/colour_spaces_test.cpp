#include <gtest/gtest.h>

#include <array>

#include "voxray/colour/colour_spaces.h"

using namespace voxray;

namespace {

constexpr std::array<ColourSpace, 4> kAllSpaces{ColourSpace::linear_rec709, ColourSpace::acescg,
                                                ColourSpace::rec2020, ColourSpace::cie_xyz_d65};

// Published matrices are printed row by row; GLM indexes m[column][row].
void expect_matrix_near(const Mat3d& got, const std::array<std::array<double, 3>, 3>& rows,
                        double tolerance) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(got[c][r], rows[r][c], tolerance) << "row " << r << ", column " << c;
}

// A space's white as a value in that space: (1, 1, 1) in RGB, the white's own XYZ in XYZ.
Vec3d white_value(ColourSpace space) {
    return space == ColourSpace::cie_xyz_d65 ? xy_to_xyz(kWhiteD65) : Vec3d(1.0);
}

void expect_vec_near(const Vec3d& got, const Vec3d& want, double tolerance) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << "component " << i;
}

}  // namespace

// IEC 61966-2-1:1999 (sRGB) prints its RGB -> XYZ matrix to four decimals, so the derived one can
// agree only to half a unit in the last place.
TEST(ColourSpaces, DerivedSrgbMatrixMatchesIec61966) {
    expect_matrix_near(rgb_to_xyz(ColourSpace::linear_rec709),
                       {{{0.4124, 0.3576, 0.1805},
                         {0.2126, 0.7152, 0.0722},
                         {0.0193, 0.1192, 0.9505}}},
                       1e-4);
}

// Academy S-2014-004 prints AP1 -> XYZ to ten decimals.
TEST(ColourSpaces, DerivedAp1MatrixMatchesS2014004) {
    expect_matrix_near(rgb_to_xyz(ColourSpace::acescg),
                       {{{0.6624541811, 0.1340042065, 0.1561876870},
                         {0.2722287168, 0.6740817658, 0.0536895174},
                         {-0.0055746495, 0.0040607335, 1.0103391003}}},
                       1e-9);
}

// ITU-R BT.2087-0 gives linear Rec.709 -> Rec.2020 (same white, no adaptation) to four decimals.
TEST(ColourSpaces, Rec709ToRec2020MatchesBt2087) {
    expect_matrix_near(conversion_matrix(ColourSpace::linear_rec709, ColourSpace::rec2020),
                       {{{0.6274, 0.3293, 0.0433},
                         {0.0691, 0.9195, 0.0114},
                         {0.0164, 0.0880, 0.8956}}},
                       1e-4);
}

// The Bradford-adapted ACEScg -> linear Rec.709 matrix as OpenColorIO publishes it in the builtin
// transform "UTILITY - ACES-AP1_to_LINEAR-REC709_BFD" (and MaterialX in cmlib's
// acescg_to_lin_rec709), printed to twelve decimals.
TEST(ColourSpaces, AcescgToRec709MatchesPublishedBradfordMatrix) {
    expect_matrix_near(conversion_matrix(ColourSpace::acescg, ColourSpace::linear_rec709),
                       {{{1.705050992658, -0.621792120657, -0.083258872001},
                         {-0.130256417507, 1.140804736575, -0.010548319068},
                         {-0.024003356805, -0.128968976065, 1.152972332870}}},
                       1e-9);
}

TEST(ColourSpaces, WhiteMapsToTheXyzOfItsOwnWhite) {
    for (ColourSpace space : kAllSpaces) {
        Vec3d white = rgb_to_xyz(space) * white_value(space);
        expect_vec_near(white, xy_to_xyz(white_point(space)), 1e-12);
        EXPECT_NEAR(white.y, 1.0, 1e-12);
    }
}

TEST(ColourSpaces, ConvertedWhiteIsTheTargetWhite) {
    for (ColourSpace from : kAllSpaces)
        for (ColourSpace to : kAllSpaces)
            expect_vec_near(convert(white_value(from), from, to), white_value(to), 1e-12);
}

TEST(ColourSpaces, RoundTripsAreExactToRounding) {
    const Vec3d colour(0.8, 0.25, 0.05);
    for (ColourSpace space : kAllSpaces) {
        expect_matrix_near(xyz_to_rgb(space) * rgb_to_xyz(space),
                           {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, 1e-12);
        for (ColourSpace other : kAllSpaces)
            expect_vec_near(convert(convert(colour, space, other), other, space), colour, 1e-12);
    }
}

TEST(ColourSpaces, ConversionThroughXyzEqualsTheDirectOne) {
    Mat3d via_xyz = conversion_matrix(ColourSpace::cie_xyz_d65, ColourSpace::linear_rec709) *
                    conversion_matrix(ColourSpace::acescg, ColourSpace::cie_xyz_d65);
    Mat3d direct = conversion_matrix(ColourSpace::acescg, ColourSpace::linear_rec709);
    for (int c = 0; c < 3; ++c) expect_vec_near(via_xyz[c], direct[c], 1e-12);
}

TEST(ColourSpaces, BradfordCarriesWhiteToWhiteAndIsIdentityForOne) {
    Mat3d aces_to_d65 = bradford_adaptation(kWhiteAces, kWhiteD65);
    expect_vec_near(aces_to_d65 * xy_to_xyz(kWhiteAces), xy_to_xyz(kWhiteD65), 1e-12);
    expect_matrix_near(bradford_adaptation(kWhiteD65, kWhiteD65),
                       {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, 0.0);
}
