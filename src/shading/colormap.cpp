#include "voxray/shading/colormap.h"

#include <algorithm>
#include <cmath>

namespace voxray {

namespace {

struct Stop {
    float u;
    Vec3f srgb;
};

// Five stops of each map, sampled from matplotlib's tables (sRGB); linear interpolation in sRGB
// between them stays within about 1/255 of the full 256-entry tables.
const Stop kCoolWarm[] = {{0.00f, {0.2298f, 0.2987f, 0.7537f}},
                          {0.25f, {0.5543f, 0.6901f, 0.9955f}},
                          {0.50f, {0.8674f, 0.8644f, 0.8626f}},
                          {0.75f, {0.9580f, 0.6032f, 0.4818f}},
                          {1.00f, {0.7057f, 0.0156f, 0.1502f}}};
const Stop kViridis[] = {{0.00f, {0.2670f, 0.0049f, 0.3294f}},
                         {0.25f, {0.2291f, 0.3222f, 0.5457f}},
                         {0.50f, {0.1281f, 0.5651f, 0.5509f}},
                         {0.75f, {0.3692f, 0.7889f, 0.3829f}},
                         {1.00f, {0.9932f, 0.9062f, 0.1439f}}};

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

}  // namespace

const char* color_map_name(ColorMapKind k) { return k == ColorMapKind::viridis ? "viridis" : "cool-warm"; }

const std::vector<std::string>& color_map_names() {
    static const std::vector<std::string> names = {"cool-warm", "viridis"};
    return names;
}

bool parse_color_map(const std::string& name, ColorMapKind& out) {
    if (name == "cool-warm") return out = ColorMapKind::cool_warm, true;
    if (name == "viridis") return out = ColorMapKind::viridis, true;
    return false;
}

Vec3f color_map_srgb(ColorMapKind k, float u) {
    const Stop* stops = k == ColorMapKind::viridis ? kViridis : kCoolWarm;
    u = std::clamp(std::isfinite(u) ? u : 0.f, 0.f, 1.f);
    int i = 0;
    while (i < 3 && u > stops[i + 1].u) ++i;
    const float w = (u - stops[i].u) / (stops[i + 1].u - stops[i].u);
    return glm::mix(stops[i].srgb, stops[i + 1].srgb, w);
}

Vec3f color_for(const ColorByDesc& c, float value) {
    if (!std::isfinite(value)) return c.to_film * c.no_data_color;
    if (c.band && std::abs(value) <= *c.band) return c.to_film * c.band_color;
    const float u = c.hi > c.lo ? (value - c.lo) / (c.hi - c.lo) : 0.5f;
    const Vec3f s = color_map_srgb(c.map, u);
    return c.to_film * Vec3f(srgb_to_linear(s.r), srgb_to_linear(s.g), srgb_to_linear(s.b));
}

}  // namespace voxray
