// What the projection modes (mip, minip, sum, average; seed 003 §4.8-4.9) share: one scalar
// per ray turned into a pixel. With colour = "window" the scalar maps to grey g through the
// value window and the pixel is (g, g, g, g) premultiplied -- the grey is also coverage, so an
// empty ray, or one whose value sits at the bottom of the window, shows the background, and
// on a black background the image is exactly the grey ramp. With colour = "classified" the
// pixel is the volume's classification of the value (opacity at gradient magnitude 0, not
// step-corrected: one value, not an integral).
#pragma once

#include <algorithm>
#include <cmath>

#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

struct ValueWindow {
    float lo = 0.f, hi = 1.f;
    float map(float v) const { return std::clamp((v - lo) / (hi - lo), 0.f, 1.f); }
};

// The [render] window, or the volume's value range times `scale` (a degenerate range becomes
// [lo, lo + 1] so a constant volume maps to 0 rather than NaN).
inline ValueWindow projection_window(const RenderDesc& render, const VolumeObject& obj, float scale = 1.f) {
    ValueWindow w;
    if (render.window_lo) {
        w.lo = *render.window_lo;
        w.hi = *render.window_hi;
        return w;
    }
    w.lo = float(obj.volume.min_value()) * scale;
    w.hi = float(obj.volume.max_value()) * scale;
    if (!(w.hi > w.lo)) w.hi = w.lo + 1.f;
    return w;
}

// The longest path through the grid: its diagonal in world mm (the "max" normalisation).
inline float longest_path(const VolumeObject& obj) {
    const GridGeometry& g = obj.volume.geometry();
    const Vec3d corner = g.world_from_index(Vec3d(g.dims - 1)) - g.world_from_index(Vec3d(0.0));
    return float(glm::length(corner));
}

// The colours a projection pixel takes from the palette: the volume's material (colour =
// "classified") and the white that the window's grey and the unlit material colour are seen in.
struct ProjectionColours {
    LinearMaterial material;
    Vec3f white{1.f};
};
inline ProjectionColours projection_colours(const ScenePalette& palette) {
    return ProjectionColours{palette.volume_materials.at(0), palette.white};
}

inline PixelSample projection_pixel(const RenderDesc& render, const VolumeObject& obj, const ProjectionColours& colours,
                                    const ValueWindow& window, float value) {
    PixelSample out;
    if (render.colour == ProjectionColour::classified) {
        const float a = std::clamp(obj.opacity(value, 0.f), 0.f, 1.f);
        out.rgba = Vec4f(a * colours.material(value).color * colours.white, a);
    } else {
        const float g = window.map(value);
        out.rgba = Vec4f(g * colours.white, g);
    }
    out.object_id = obj.object_id;
    return out;
}

}  // namespace voxray
