// Surface shading models; the per-light loop is shared, the models differ in the lobe.
#include <cmath>

#include "voxray/shading/surface_material.h"

namespace voxray {

namespace {

Vec3f direction_to_light(const Light& light, const Vec3f& position) {
    if (light.type == LightType::point) {
        const Vec3f d = light.position - position;
        const float len = glm::length(d);
        return len > 0.f ? d / len : Vec3f(0.f, 0.f, 1.f);
    }
    return -light.direction;
}

// GGX / Trowbridge-Reitz normal distribution and Smith's separable masking (Walter et al. 2007),
// Schlick's Fresnel: the usual "simple PBR" lobe, energy not compensated for multiple scattering.
Vec3f pbr_lobe(const SurfaceMaterial& m, const Vec3f& n, const Vec3f& l, const Vec3f& v, float ndl) {
    const float a = std::max(m.roughness * m.roughness, 1e-4f), a2 = a * a;
    const Vec3f h = glm::normalize(l + v);
    const float ndh = std::max(0.f, glm::dot(n, h)), ndv = std::max(1e-4f, glm::dot(n, v));
    const float denom = ndh * ndh * (a2 - 1.f) + 1.f;
    const float d = a2 / (float(kPi) * denom * denom);
    auto g1 = [a2](float c) { return 2.f * c / (c + std::sqrt(a2 + (1.f - a2) * c * c)); };
    const Vec3f f0 = glm::mix(Vec3f(0.04f), m.color, m.metallic);
    const float vdh = std::max(0.f, glm::dot(v, h));
    const Vec3f fresnel = f0 + (Vec3f(1.f) - f0) * std::pow(1.f - vdh, 5.f);
    const Vec3f specular = fresnel * (d * g1(ndl) * g1(ndv) / (4.f * ndl * ndv));
    const Vec3f diffuse = (1.f - m.metallic) * (Vec3f(1.f) - fresnel) * m.color / float(kPi);
    // Light radiance is irradiance at normal incidence (the ray-casting convention), so the
    // BRDF is scaled by pi: a white Lambertian surface facing the light has radiance 1, like
    // Blinn-Phong with diffuse = 1.
    return float(kPi) * (diffuse + specular) * ndl;
}

}  // namespace

Vec3f shade_surface(const SurfaceMaterial& m, const Vec3f& n, const Vec3f& position, const ShadingContext& ctx,
                    const float* visibility) {
    Vec3f out = m.color * m.ambient * ctx.ambient_light;
    for (int i = 0; i < ctx.light_count; ++i) {
        const Light& light = ctx.lights[i];
        const float vis = visibility ? visibility[i] : 1.f;
        if (vis <= 0.f) continue;
        const Vec3f l = direction_to_light(light, position);
        const float ndl = glm::dot(n, l);
        if (ndl <= 0.f) continue;
        const Vec3f radiance = light.radiance() * vis;
        if (m.model != SurfaceModel::blinn_phong) {  // the path tracer's models shade with the pbr lobe here
            out += radiance * pbr_lobe(m, n, l, ctx.to_viewer, ndl);
        } else {
            const Vec3f h = glm::normalize(l + ctx.to_viewer);
            const float spec = m.specular > 0.f ? std::pow(std::max(0.f, glm::dot(n, h)), m.shininess) : 0.f;
            out += radiance * (m.color * (m.diffuse * ndl) + Vec3f(m.specular * spec));
        }
    }
    return out;
}

}  // namespace voxray
