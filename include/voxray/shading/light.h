// Lights for ray-cast shading. Directional lights are given by the direction the light travels
// (pbrt's from -> to); a point light by its position, without distance falloff (the ray-casting
// convention: a point light only changes the light direction). Radiance is colour x intensity.
#pragma once

#include <memory>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

class Spectrum;

enum class LightType { directional, point, ambient };

struct Light {
    LightType type = LightType::directional;
    Vec3f direction{0.f, 0.f, -1.f};  // directional: travel direction (normalised on load)
    Vec3f position{0.f};              // point
    Vec3f color{1.f};
    float intensity = 1.f;
    // A light that follows the camera (a headlight): direction = camera forward.
    bool headlight = false;
    // The light's spectrum (unit luminance) when the scene gives one; `color` is then its
    // Rec.709 colour, which the RGB modes use.
    std::shared_ptr<const Spectrum> spectrum;

    Vec3f radiance() const { return color * intensity; }
};

}  // namespace voxray
