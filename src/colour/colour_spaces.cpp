#include "voxray/colour/colour_spaces.h"

#include <stdexcept>

namespace voxray {

namespace {

// ITU-R BT.709-6, Part 1, item 1.3 (primaries) and 1.4 (white).
constexpr RgbPrimaries kRec709{{0.640, 0.330}, {0.300, 0.600}, {0.150, 0.060}, kWhiteD65};
// Academy S-2014-004 (ACEScg): the AP1 primaries.
constexpr RgbPrimaries kAcesAp1{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, kWhiteAces};
// ITU-R BT.2020-2, table 3, items 3.3 and 3.4.
constexpr RgbPrimaries kRec2020{{0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}, kWhiteD65};

const RgbPrimaries& primaries_of(ColourSpace space) {
    switch (space) {
        case ColourSpace::linear_rec709: return kRec709;
        case ColourSpace::acescg: return kAcesAp1;
        case ColourSpace::rec2020: return kRec2020;
        case ColourSpace::cie_xyz_d65: break;  // XYZ has no RGB primaries: callers handle it first
    }
    throw std::logic_error("primaries_of: not an RGB space");
}

// Cone-like responses from XYZ: Lam (1985) as CIE 160:2004 gives it. Typed as published, row by
// row, and transposed because GLM's constructor takes columns.
const Mat3d kBradford = glm::transpose(Mat3d(
    0.8951, 0.2664, -0.1614,
    -0.7502, 1.7135, 0.0367,
    0.0389, -0.0685, 1.0296));

}  // namespace

Vec3d xy_to_xyz(Chromaticity xy, double Y) {
    return Vec3d(xy.x / xy.y * Y, Y, (1.0 - xy.x - xy.y) / xy.y * Y);
}

Mat3d rgb_to_xyz(const RgbPrimaries& p) {
    // Columns are the primaries' XYZ at unit luminance; scale each so that they sum to the white.
    Mat3d unscaled(xy_to_xyz(p.red), xy_to_xyz(p.green), xy_to_xyz(p.blue));
    Vec3d scale = glm::inverse(unscaled) * xy_to_xyz(p.white);
    return Mat3d(unscaled[0] * scale.x, unscaled[1] * scale.y, unscaled[2] * scale.z);
}

RgbPrimaries primaries(ColourSpace space) {
    // OpenEXR ImfChromaticities.h / "Technical Introduction": XYZ data is tagged with these.
    if (space == ColourSpace::cie_xyz_d65) return {{1.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}, kWhiteD65};
    return primaries_of(space);
}

Chromaticity white_point(ColourSpace space) {
    if (space == ColourSpace::cie_xyz_d65) return kWhiteD65;
    return primaries_of(space).white;
}

Mat3d rgb_to_xyz(ColourSpace space) {
    if (space == ColourSpace::cie_xyz_d65) return Mat3d(1.0);
    return rgb_to_xyz(primaries_of(space));
}

Mat3d xyz_to_rgb(ColourSpace space) { return glm::inverse(rgb_to_xyz(space)); }

Mat3d bradford_adaptation(Chromaticity from_white, Chromaticity to_white) {
    if (from_white.x == to_white.x && from_white.y == to_white.y) return Mat3d(1.0);
    Vec3d from_cone = kBradford * xy_to_xyz(from_white);
    Vec3d to_cone = kBradford * xy_to_xyz(to_white);
    Vec3d gain = to_cone / from_cone;  // von Kries scaling in the cone space
    Mat3d scale(Vec3d(gain.x, 0, 0), Vec3d(0, gain.y, 0), Vec3d(0, 0, gain.z));
    return glm::inverse(kBradford) * scale * kBradford;
}

Mat3d conversion_matrix(ColourSpace from, ColourSpace to) {
    Mat3d adapt = bradford_adaptation(white_point(from), white_point(to));
    return xyz_to_rgb(to) * adapt * rgb_to_xyz(from);
}

Vec3d convert(const Vec3d& colour, ColourSpace from, ColourSpace to) {
    return conversion_matrix(from, to) * colour;
}

}  // namespace voxray
