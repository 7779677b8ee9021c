// Colour maps for per-vertex scalars (a compare's signed deviation, a mill's residue thickness,
// any scalar a PLY file carries): a diverging map for signed quantities, a sequential one for
// magnitudes, an optional tolerance band drawn in its own colour as metrology tools show it,
// and a colour for "no data" (NaN) so missing values are never confused with zero.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

enum class ColorMapKind {
    cool_warm,  // Moreland's diverging blue - grey - red (matplotlib "coolwarm"): signed values
    viridis,    // perceptually uniform sequential (matplotlib "viridis"): magnitudes
};
const char* color_map_name(ColorMapKind k);
bool parse_color_map(const std::string& name, ColorMapKind& out);
const std::vector<std::string>& color_map_names();

struct ColorByDesc {
    std::string scalar;                       // the vertex property it reads (e.g. "deviation")
    ColorMapKind map = ColorMapKind::cool_warm;
    float lo = -1.f, hi = 1.f;                // the map's range; values outside are clamped
    std::optional<float> band;                // |value| <= band is drawn in band_color
    Vec3f band_color{0.12f, 0.55f, 0.18f};    // linear RGB
    Vec3f no_data_color{0.35f, 0.35f, 0.35f}; // NaN values
    glm::mat3 to_film{1.f};                   // Rec.709 -> the film's colour mode (set by the scene)
};

// The colour of `value` in scene-linear RGB (the maps are defined in sRGB and decoded, so a
// display shows them as designed), then through to_film.
Vec3f color_for(const ColorByDesc& c, float value);

// The map's sRGB-encoded colour at u in [0, 1] (for legends drawn outside the renderer).
Vec3f color_map_srgb(ColorMapKind k, float u);

}  // namespace voxray
