// A colour value in a scene file, as RGB or as a spectrum (docs/scene-format.md, "Colours"):
//   color = [0.8, 0.3, 0.2]                      linear Rec.709 (one number: a grey)
//   color = {spectrum = [[400, 0.1], [700, 0.9]]}  tabulated (nm, value) pairs
//   color = {illuminant = "A"}                    a CIE standard illuminant: D50, D65, A, F2
//   color = {blackbody = 3200}                    Planck's law at that temperature (kelvin)
// each table with an optional `scale` (default 1). Emitters (lights, the background) are
// normalised to unit luminance before the scale, so a spectrum sets a light's colour and
// `intensity` its brightness as with RGB; reflectances (materials) are taken as given.
// A spectrum also gets its Rec.709 colour (a reflectance as seen under D65), which the RGB
// modes use; only film.colour = "spectral" renders the spectrum itself.
#pragma once

#include <memory>
#include <optional>

#include "voxray/colour/spectrum.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

enum class ColourRole { reflectance, emission };

struct ParsedColour {
    Vec3f rgb{0.f};
    std::shared_ptr<const Spectrum> spectrum;  // null for an RGB value
};

// The value at `key`, or nullopt when absent. RGB components must not be negative.
std::optional<ParsedColour> parse_colour(TableReader& r, const char* key, ColourRole role);

}  // namespace voxray::scene
