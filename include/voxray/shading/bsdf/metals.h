// Named metals for the conductor BSDF: complex indices of refraction eta + i k at three
// wavelengths standing in for linear RGB (about 650, 550 and 450 nm), the values commonly
// cited for RGB renderers. They drive the exact conductor Fresnel (fresnel.h); their normal
// incidence reflectances match the usual "F0" tables (gold ~ (0.94, 0.78, 0.37)).
//
// Spectral renderers integrate the measured curves instead; three samples give the familiar
// tints but not the exact colour of, say, copper at grazing angles.
#pragma once

#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

// The metal's RGB complex index relative to air. Returns false (eta, k untouched) for an
// unknown name; names are lower case ("gold", "aluminium" or "aluminum", "steel").
bool conductor_ior(const std::string& name, Vec3f& eta, Vec3f& k);

// The same at one wavelength (nm), for spectral renders: linear in wavelength between the
// three tabulated ones, held constant beyond them (the table says nothing outside). A coarse
// reading of the measured curves, but a wavelength's own one -- the RGB triple's entries do
// not stand for a spectral channel's wavelength.
bool conductor_ior_at(const std::string& name, double nm, float& eta, float& k);

// Every name conductor_ior accepts, sorted, for the scene parser's "did you mean".
const std::vector<std::string>& known_metals();

}  // namespace voxray
