// Blinn-Phong shading of a volume sample from its recovered gradient (seed 003 §4.4 material
// coefficients). The normal is -grad f / |grad f| (outward from dense material), flipped to face
// the viewer: a volume boundary is lit from whichever side it is seen (two-sided).
// Where |grad f| is below the zero-gradient threshold there is no surface to shade and the
// sample takes ambient + diffuse unattenuated (as if lit head-on) -- the defined behaviour at
// grad f = 0, pinned in tests/unit/render_core/shading_test.cpp.
#pragma once

#include <cmath>
#include <vector>

#include "voxray/classify/material.h"
#include "voxray/shading/light.h"

namespace voxray {

struct ShadingContext {
    Vec3f to_viewer;          // unit vector from the sample towards the eye
    const Light* lights;      // resolved: headlights already point along the view
    int light_count;
    Vec3f ambient_light{0.f}; // sum of ambient lights' radiance
    const float* visibility = nullptr;  // per light: transmittance to the point (shadows), or null
    Vec3f white{1.f};         // unit white light (ScenePalette::white): what lights a zero-gradient sample
};

// x^s for the specular lobe: by squaring when s is a whole number up to 128 (the shininess
// scenes give; powf was 7 % of a shaded ray-cast frame), std::pow otherwise. Squaring rounds
// differently from powf by a few ulps.
inline float specular_power(float x, float s) {
    const int n = int(s);
    if (float(n) != s || n < 0 || n > 128) return std::pow(x, s);
    float r = 1.f, b = x;
    for (int e = n; e != 0; e >>= 1, b *= b)
        if (e & 1) r *= b;
    return r;
}

inline Vec3f shade_blinn_phong(const Material& m, const Vec3f& gradient_world, float zero_gradient,
                               const Vec3f& position, const ShadingContext& ctx) {
    const float g = glm::length(gradient_world);
    if (!(g > zero_gradient)) return m.color * (m.ambient * ctx.ambient_light + m.diffuse * ctx.white);
    Vec3f n = -gradient_world / g;
    if (glm::dot(n, ctx.to_viewer) < 0.f) n = -n;
    Vec3f diffuse(0.f), specular(0.f);
    for (int i = 0; i < ctx.light_count; ++i) {
        const Light& light = ctx.lights[i];
        Vec3f to_light;
        Vec3f radiance = light.radiance();
        if (ctx.visibility) {
            if (ctx.visibility[i] <= 0.f) continue;
            radiance *= ctx.visibility[i];
        }
        if (light.type == LightType::point) {
            Vec3f d = light.position - position;
            float dist2 = glm::dot(d, d);
            to_light = d / std::sqrt(dist2);
        } else {
            to_light = -light.direction;
        }
        const float ndl = glm::dot(n, to_light);
        if (ndl <= 0.f) continue;
        diffuse += ndl * radiance;
        const Vec3f h = glm::normalize(to_light + ctx.to_viewer);
        const float ndh = std::max(0.f, glm::dot(n, h));
        if (m.specular > 0.f) specular += specular_power(ndh, m.shininess) * radiance;
    }
    return m.color * (m.ambient * ctx.ambient_light + m.diffuse * diffuse) + m.specular * specular;
}

}  // namespace voxray
