// The scene's lights ([[light]]), as both integrators read them. Directional lights are given by
// the direction the light travels (pbrt's from -> to).
//
// The ray caster (Blinn-Phong) takes colour x intensity as the light's strength without
// distance falloff: a point light only changes the light direction, an ambient light adds a
// constant term. The path tracer (mode = "path") reads the same numbers physically:
//   directional  intensity = irradiance at normal incidence (W/m^2); with angular_radius > 0 a
//                disk of that angular radius (a sun) whose radiance gives that irradiance
//   point        intensity = radiant intensity (W/sr), inverse-square falloff
//   sphere       intensity = radiance of its surface (W/m^2/sr); the ray caster: a point light
//   rect         intensity = radiance of its front (cross(edge_u, edge_v)) side, or both sides;
//                the ray caster: a point light at its centre facing the same way
//   environment  intensity = radiance of the sky (uniform, or x the map's texel values); the
//                ray caster: an ambient light of the map's mean radiance
//   ambient      the path tracer reads it as a uniform environment of that radiance
// shading/lights/ builds the path tracer's lights from these (docs/path-tracing.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray {

class Spectrum;

enum class LightType { directional, point, ambient, sphere, rect, environment };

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
    // Path tracer only (see above); the ray caster ignores them.
    float angular_radius = 0.f;        // directional: radians; 0 = a delta light
    float radius = 0.f;                // sphere: mm (position is its centre)
    Vec3f edge_u{0.f}, edge_v{0.f};    // rect: its two edges (mm); position is its centre
    bool two_sided = false;            // rect: emits from both sides
    std::string file;                  // environment: a lat-long map (resolved path), empty = uniform
    float rotation_deg = 0.f;          // environment: turns the map about world +z
    SourceLoc loc;                     // the [[light]] table, for errors found when building

    Vec3f radiance() const { return color * intensity; }
};

}  // namespace voxray
