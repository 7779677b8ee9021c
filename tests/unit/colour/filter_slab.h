// The colour issue's backlit slab of two band-pass filters (Beer-Lambert per wavelength) and its
// closed form, shared by the ray caster's spectral test (tests/unit/colour/spectral_render_test)
// and the path tracer's (tests/unit/path/coloured_absorption_test).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/spectrum.h"
#include "voxray/volume/volume.h"

namespace voxray::test_slab {

// Two filters in a backlit slab: 20 slices of value 1 (filter 1) then 20 of value 2 (filter
// 2), nearest reconstruction, seen along +z by an orthographic camera. The grid box spans
// voxel centres 0..39, so each layer is 19.5 voxels = 1.95 mm thick. TAIL says how it is
// rendered (the ray caster: [render] mode = "absorption", absorption_length = 1).
inline constexpr const char* kSlab = R"(
[film]
width = 4
height = 4
background = 1
colour = "MODE"
SPECTRAL
[camera]
projection = "orthographic"
position = [0.35, 0.35, -10]
look_at = [0.35, 0.35, 10]
up = [0, 1, 0]
view_height = 0.3
[[volume]]
phantom = { kind = "sphere", dims = 8 }
reconstruction = "nearest"
step = 0.01
[volume.opacity]
points = [{ value = 0.5, alpha = 1 }, { value = 2.5, alpha = 1 }]
[volume.material]
points = [{ value = 0.5, color = FILTER1 }, { value = 1.5, color = FILTER1 }, { value = 1.51, color = FILTER2 }, { value = 2.5, color = FILTER2 }]
TAIL
)";

// Smooth band-pass filters (transmittance of 1 mm), tabulated every 10 nm: a yellow one and a
// cyan one whose pass bands overlap in the green.
inline double filter1(double nm) { return 0.08 + 0.9 / (1.0 + std::exp(-(nm - 520.0) / 12.0)); }
inline double filter2(double nm) { return 0.1 + 0.85 * std::exp(-std::pow((nm - 500.0) / 45.0, 2.0)); }

inline std::string table_of(double (*f)(double)) {
    std::string s = "{ spectrum = [";
    for (int nm = 360; nm <= 830; nm += 10) s += "[" + std::to_string(nm) + ", " + std::to_string(f(nm)) + "], ";
    return s + "] }";
}

inline Volume two_layers() {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 40);
    g.spacing = Vec3d(0.1);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v.set_value(i, j, k, k < 20 ? 1.0 : 2.0);
    v.update_range();
    return v;
}

// The closed form as the renderer defines its colour: white backlight = unit-luminance D65,
// XYZ relative to D65, white-balanced onto D65's matrix white, then Rec.709.
inline Vec3d closed_form_rgb(double d1, double d2) {
    const Spectrum backlight = normalised_to_unit_luminance(cie_illuminant(CieIlluminant::D65));
    auto table = [](double (*f)(double)) {
        std::vector<std::pair<double, double>> t;
        for (int nm = 360; nm <= 830; nm += 10) t.push_back({double(nm), f(nm)});
        return Spectrum::from_table(t);
    };
    const Spectrum tau1 = table(filter1), tau2 = table(filter2);
    std::vector<std::pair<double, double>> out;
    for (int nm = Spectrum::kFirstNm; nm <= Spectrum::kLastNm; ++nm)
        out.push_back({double(nm), backlight(nm) * std::pow(tau1(nm), d1) * std::pow(tau2(nm), d2)});
    const Vec3d white = emission_to_xyz(backlight);
    const Vec3d d65 = rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0);
    return xyz_to_rgb(ColourSpace::linear_rec709) * (emission_to_xyz(Spectrum::from_table(out)) * d65 / white);
}

// The slab's text: film.colour = mode, `film_extra` lines in [film], `tail` at the end.
inline std::string slab_scene(const std::string& mode, const std::string& film_extra, const std::string& tail) {
    std::string text = kSlab;
    auto put = [&](const std::string& key, const std::string& value) {
        for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) text.replace(at, key.size(), value);
    };
    put("MODE", mode);
    put("SPECTRAL", film_extra);
    put("FILTER1", table_of(filter1));
    put("FILTER2", table_of(filter2));
    put("TAIL", tail);
    return text;
}

}  // namespace voxray::test_slab
