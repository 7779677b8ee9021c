// The 24 patches of the ColorChecker (Macbeth / X-Rite ColorChecker Classic) as spectral
// reflectance factors, measured by N. Ohta, "The Basis of Color Reproduction Engineering"
// (Corona, Tokyo, 1997), 380..780 nm at 5 nm (81 values a patch, reflectance in [0, 1]).
//
// The numbers are transcribed from the table DATA_COLORCHECKER_N_OHTA of colour-science
// (colour/characterisation/datasets/colour_checkers/sds.py; Copyright 2013 Colour Developers,
// New BSD License / BSD-3-Clause), which tabulates Ohta's measurements; the patch names are that
// table's. Measured data are facts: only the numbers are taken, no code.
// scripts/check-colour-checker-data.py checks the transcription against colour-science's own
// published sRGB of a patch.
//
// Chart layout: patch i of colour_checker_ohta() sits at row i / 6, column i % 6 of the chart as
// it is normally held (4 rows of 6, dark skin top left, black 2 bottom right; the bottom row is the
// neutral series white 9.5 .. black 2).
#pragma once

#include <array>

namespace voxray {

inline constexpr int kColourCheckerFirstNm = 380;
inline constexpr int kColourCheckerStepNm = 5;

struct ColourCheckerPatch {
    const char* name;
    std::array<float, 81> reflectance;  // 380..780 nm step 5
};

// The 24 patches in chart order (see above).
const std::array<ColourCheckerPatch, 24>& colour_checker_ohta();

}  // namespace voxray
