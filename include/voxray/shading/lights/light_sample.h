// What every path-tracer light returns when sampled from a shading point, the unit conversion
// the lights share, and the cone test of the sun and the sphere light. World space is in millimetres; light.h gives radiant quantities
// per square metre (irradiance W/m^2, radiance W/m^2/sr) and radiant intensity in W/sr, so the
// only light whose value depends on a length -- the point light's I / d^2 -- takes d in metres,
// and so do the powers the light sampler weighs (areas in m^2). Solid angles need no unit.
#pragma once

#include <glm/geometric.hpp>

#include "voxray/core/math.h"

namespace voxray {

constexpr float kMetresPerMm = 1e-3f;

// One sample of incident light at a point p (lights/path_light.h documents the contract).
struct LightSample {
    Vec3f wi{0.f, 0.f, 1.f};  // unit direction from p towards the light
    float distance = kInfinity;  // mm from p to the sampled point; kInfinity for directional/environment
    // Radiance arriving at p along -wi (not divided by pdf). Delta lights: the irradiance at
    // normal incidence they deliver (W/m^2), to be used with pdf 1. 0 when p is behind a
    // one-sided emitter or the sample failed; the integrator then skips the shadow ray.
    Vec3f radiance{0.f};
    // Solid-angle density of wi at p (1/sr); 1 for a delta light. 0 means "no sample" (the
    // sample fell on a pole of a map, or p lies in a rect's plane): skip it.
    float pdf = 0.f;
    bool delta = false;

    bool valid() const { return pdf > 0.f && (radiance.x > 0.f || radiance.y > 0.f || radiance.z > 0.f); }
};

// Is the unit direction w inside the cone of unit axis `axis` whose edge lies at chord length
// `chord` = |edge direction - axis| = 2 sin(theta_max / 2) = sqrt(2 (1 - cos theta_max))? The
// chord |w - axis| keeps its relative precision for tiny cones (the Sun's 0.27 degrees), where
// 1 - dot(w, axis) would cancel. kConeChordSlack (absolute) absorbs the float error of a
// direction sampled right at the edge, so that pdf(p, sample(p, u).wi) never reads 0; it grows
// the cone by 3e-7 rad, a relative 1e-4 in solid angle for the Sun, 0.6 % for the smallest
// cone the lights keep (1e-4 rad; below that a sun is a delta light).
constexpr float kConeChordSlack = 3e-7f;
inline bool in_cone(const Vec3f& w, const Vec3f& axis, float chord) {
    const Vec3f d = w - axis;
    const float c = chord + kConeChordSlack;
    return glm::dot(d, d) <= c * c;
}

}  // namespace voxray
