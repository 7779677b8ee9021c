// Blinn-Phong shading of a volume sample from its recovered gradient (seed 003 §4.4 material
// coefficients). The normal is -grad f / |grad f| (outward from dense material), flipped to face
// the viewer: a volume boundary is lit from whichever side it is seen (two-sided).
// Where |grad f| is below the zero-gradient threshold there is no surface to shade and the
// sample takes ambient + diffuse unattenuated (as if lit head-on) -- the defined behaviour at
// grad f = 0, pinned in tests/unit/render_core/shading_test.cpp.
#pragma once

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
        if (m.specular > 0.f) specular += std::pow(ndh, m.shininess) * radiance;
    }
    return m.color * (m.ambient * ctx.ambient_light + m.diffuse * diffuse) + m.specular * specular;
}

}  // namespace voxray
