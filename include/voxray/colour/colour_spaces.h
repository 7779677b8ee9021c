// Linear RGB working spaces, each defined by the published chromaticities of its primaries and
// white, and the 3x3 matrices between them and CIE XYZ. The matrices are derived from those xy
// pairs in code rather than typed in, so each space rests on its standard's own numbers and a test
// against a published matrix checks the derivation, not a copy.
#pragma once

#include "voxray/core/math.h"

namespace voxray {

// CIE 1931 xy chromaticity coordinates.
struct Chromaticity {
    double x = 0.0;
    double y = 0.0;
};

// The red, green and blue primaries and the white that RGB (1, 1, 1) stands for.
struct RgbPrimaries {
    Chromaticity red, green, blue, white;
};

// ITU-R BT.709-6 item 1.4 and BT.2020-2 table 3: D65 as four-digit xy.
inline constexpr Chromaticity kWhiteD65{0.3127, 0.3290};
// SMPTE ST 2065-1:2012 / Academy S-2014-004: the ACES white, "approximately D60".
inline constexpr Chromaticity kWhiteAces{0.32168, 0.33767};

enum class ColourSpace {
    linear_rec709,  // ITU-R BT.709-6 primaries, D65; the same primaries as sRGB (IEC 61966-2-1)
    acescg,         // ACES AP1 primaries (S-2014-004), ACES white
    rec2020,        // ITU-R BT.2020-2 primaries, D65
    cie_xyz_d65,    // CIE XYZ with D65 as its adopted white (as OCIO's "CIE-XYZ-D65")
};

// XYZ of the chromaticity xy at luminance Y; with Y = 1 the XYZ of a white.
Vec3d xy_to_xyz(Chromaticity xy, double Y = 1.0);

// RGB -> XYZ for any primaries, scaled so that RGB (1, 1, 1) maps to the white's XYZ with Y = 1
// (SMPTE RP 177-1993, "Derivation of Basic Television Color Equations").
Mat3d rgb_to_xyz(const RgbPrimaries& primaries);

// The chromaticities that define a space, as an image file's header records them (OpenEXR's
// chromaticities attribute). For cie_xyz_d65 these are OpenEXR's convention for XYZ files, red
// (1, 0), green (0, 1), blue (0, 0) with D65 white: a label, not RGB primaries to feed
// rgb_to_xyz(const RgbPrimaries&) (its blue has y = 0); use rgb_to_xyz(ColourSpace) instead.
RgbPrimaries primaries(ColourSpace space);

// The white a space's (1, 1, 1) stands for; for cie_xyz_d65, D65 (there the white's value is
// D65's XYZ, not (1, 1, 1)).
Chromaticity white_point(ColourSpace space);

// A space's own RGB -> XYZ and back, without chromatic adaptation: the space's white goes to that
// white's XYZ (for ACEScg, the ACES white, not D65). Identity for cie_xyz_d65.
Mat3d rgb_to_xyz(ColourSpace space);
Mat3d xyz_to_rgb(ColourSpace space);

// Bradford chromatic adaptation of XYZ from one adopted white to another: Lam's (1985) transform in
// the linearised form ICC.1:2010 recommends, reviewed in CIE 160:2004. Identity for equal whites.
Mat3d bradford_adaptation(Chromaticity from_white, Chromaticity to_white);

// from-RGB -> to-RGB, Bradford-adapting when the whites differ, so that the white of `from` lands
// on the white of `to`. Transitive: ACEScg -> XYZ-D65 -> Rec.709 equals ACEScg -> Rec.709.
// Take the matrix once for a loop over pixels; convert() builds it on every call.
Mat3d conversion_matrix(ColourSpace from, ColourSpace to);
Vec3d convert(const Vec3d& colour, ColourSpace from, ColourSpace to);

}  // namespace voxray
