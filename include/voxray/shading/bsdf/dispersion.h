// A glass's index of refraction as a function of wavelength, for dispersion in the dielectric
// BSDF (docs/spectral-paths.md). Coefficients are in the optics catalogues' units, wavelength
// in micrometres:
//   cauchy     n(l) = A + B / l^2 + C / l^4                      (B in um^2, C in um^4)
//   sellmeier  n(l)^2 = 1 + sum_i B_i l^2 / (l^2 - C_i)          (C_i in um^2)
// A scene gives one as material.ior = { cauchy = [A, B(, C)] }, { sellmeier = { b = [..],
// c = [..] } } or { glass = "BK7" }. Spectral path passes refract each wavelength by its own
// index; everything else (rgb, the ray caster, the plastic coat) uses the index at the
// Fraunhofer d line, 587.56 nm, the wavelength catalogues quote n_d at.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace voxray {

constexpr double kDLineNm = 587.56;

struct Dispersion {
    enum class Form { cauchy, sellmeier };
    Form form = Form::cauchy;
    std::array<double, 3> b{};  // cauchy: A, B, C; sellmeier: B1, B2, B3
    std::array<double, 3> c{};  // sellmeier: C1, C2, C3 (unused by cauchy)

    double index(double nm) const;
};

// Schott N-BK7 and fused silica (Malitson 1965), Sellmeier forms.
bool named_glass(const std::string& name, Dispersion& out);
const std::vector<std::string>& named_glasses();

}  // namespace voxray
