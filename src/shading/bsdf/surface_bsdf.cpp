// SurfaceMaterial -> Bsdf (shading/bsdf/surface_bsdf.h).
#include "voxray/shading/bsdf/surface_bsdf.h"

#include "voxray/core/error.h"
#include "voxray/shading/bsdf/metals.h"

namespace voxray {

float blinn_phong_alpha(float shininess) { return std::sqrt(2.f / (std::max(shininess, 0.f) + 2.f)); }

template <class C>
DiffuseSpecularT<C> make_diffuse_specular(const C& diffuse, const C& f0, float alpha) {
    C rho = glm::max(diffuse, C(0.f)), spec = glm::clamp(f0, C(0.f), C(1.f));
    float sum = 0.f;
    for (int k = 0; k < C::length(); ++k) sum = std::max(sum, rho[k] + spec[k]);
    if (sum > 1.f) {
        rho /= sum;
        spec /= sum;
    }
    return DiffuseSpecularT<C>(rho, spec, alpha);
}

Bsdf make_surface_bsdf(const SurfaceMaterial& m, const Vec3f& color) {
    if (m.channel_metal_eta.x > 0.f) return make_surface_bsdf(m, color, m.channel_metal_eta, m.channel_metal_k);
    Vec3f eta(1.f), k(0.f);
    if (m.model == SurfaceModel::conductor && !m.metal.empty() && !conductor_ior(m.metal, eta, k)) {
        const std::string hint = did_you_mean(m.metal, known_metals());
        throw Error("unknown metal '" + m.metal + "'" + (hint.empty() ? "" : "; " + hint));
    }
    return make_surface_bsdf(m, color, eta, k);
}

template <class C>
BsdfT<C> make_surface_bsdf(const SurfaceMaterial& m, const C& color, const C& metal_eta, const C& metal_k) {
    const float r = std::clamp(m.roughness, 0.f, 1.f);
    const float alpha = r * r;
    switch (m.model) {
    case SurfaceModel::lambertian:
        return LambertianT<C>(color);
    case SurfaceModel::conductor:
        if (m.metal.empty()) return RoughConductorT<C>(alpha, ConductorFresnelT<C>::schlick(color));
        return RoughConductorT<C>(alpha, ConductorFresnelT<C>::complex_ior(metal_eta, metal_k));
    case SurfaceModel::dielectric:
        return RoughDielectricT<C>(m.ior, alpha, color);
    case SurfaceModel::plastic:
        return RoughPlasticT<C>(color, m.ior, alpha);
    case SurfaceModel::blinn_phong:
        return make_diffuse_specular(color * m.diffuse, C(m.specular), blinn_phong_alpha(m.shininess));
    case SurfaceModel::pbr: {
        const float metallic = std::clamp(m.metallic, 0.f, 1.f);
        if (metallic >= 1.f) return RoughConductorT<C>(alpha, ConductorFresnelT<C>::schlick(color));
        return make_diffuse_specular(color * (1.f - metallic), glm::mix(C(0.04f), color, metallic), alpha);
    }
    }
    return LambertianT<C>(color);
}

template BsdfT<Vec3f> make_surface_bsdf(const SurfaceMaterial&, const Vec3f&, const Vec3f&, const Vec3f&);
template BsdfT<Vec4f> make_surface_bsdf(const SurfaceMaterial&, const Vec4f&, const Vec4f&, const Vec4f&);
template DiffuseSpecularT<Vec3f> make_diffuse_specular(const Vec3f&, const Vec3f&, float);
template DiffuseSpecularT<Vec4f> make_diffuse_specular(const Vec4f&, const Vec4f&, float);

}  // namespace voxray
