// The ColorChecker test of the colour modes (issue 6, docs/colour-checker.md): a scene of the
// 24 patches (Ohta's reflectances, colour/colour_checker.h) as CSG tiles lit head-on by a CIE
// illuminant, and each patch's CIEDE2000 error against the closed form -- the reflectance times
// the illuminant through the CIE 1931 observer at 1 nm, with the renderer's white balance onto
// D65 (a 1e-4 effect) -- in CIELAB of the illuminant's own white (an observer adapted to the
// light). bench/colour_checker tabulates it per mode; tests/unit/colour pins it.
#pragma once

#include <string>
#include <vector>

#include "voxray/colour/spectrum.h"
#include "voxray/film/film.h"

namespace voxray {

// The scene file text (600 x 400 px, orthographic, spectral with 18 bins unless overridden).
std::string colour_checker_scene(CieIlluminant illuminant);

struct PatchErrors {
    std::vector<double> delta_e;  // per patch, chart order
    double mean = 0.0, max = 0.0;
    size_t worst = 0;             // the patch with the largest error
};

// The errors of a rendered colour_checker_scene (its film, scene-linear Rec.709): each patch's
// mean over its central 10 x 10 mm.
PatchErrors colour_checker_errors(const Film& film, CieIlluminant illuminant);

}  // namespace voxray
