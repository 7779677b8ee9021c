// SurfaceMaterial -> Bsdf (shading/bsdf/surface_bsdf.h).
#include "voxray/shading/bsdf/surface_bsdf.h"

#include "voxray/core/error.h"
#include "voxray/shading/bsdf/metals.h"

namespace voxray {

float blinn_phong_alpha(float shininess) { return std::sqrt(2.f / (std::max(shininess, 0.f) + 2.f)); }

DiffuseSpecular make_diffuse_specular(const Vec3f& diffuse, const Vec3f& f0, float alpha) {
    Vec3f rho = glm::max(diffuse, Vec3f(0.f)), spec = glm::clamp(f0, Vec3f(0.f), Vec3f(1.f));
    const float sum = max_component(rho + spec);
    if (sum > 1.f) {
        rho /= sum;
        spec /= sum;
    }
    return DiffuseSpecular(rho, spec, alpha);
}

Bsdf make_surface_bsdf(const SurfaceMaterial& m, const Vec3f& color) {
    const float r = std::clamp(m.roughness, 0.f, 1.f);
    const float alpha = r * r;
    switch (m.model) {
    case SurfaceModel::lambertian:
        return Lambertian(color);
    case SurfaceModel::conductor: {
        if (m.metal.empty()) return RoughConductor(alpha, ConductorFresnel::schlick(color));
        Vec3f eta, k;
        if (!conductor_ior(m.metal, eta, k)) {
            const std::string hint = did_you_mean(m.metal, known_metals());
            throw Error("unknown metal '" + m.metal + "'" + (hint.empty() ? "" : "; " + hint));
        }
        return RoughConductor(alpha, ConductorFresnel::complex_ior(eta, k));
    }
    case SurfaceModel::dielectric:
        return RoughDielectric(m.ior, alpha, color);
    case SurfaceModel::plastic:
        return RoughPlastic(color, m.ior, alpha);
    case SurfaceModel::blinn_phong:
        return make_diffuse_specular(color * m.diffuse, Vec3f(m.specular), blinn_phong_alpha(m.shininess));
    case SurfaceModel::pbr: {
        const float metallic = std::clamp(m.metallic, 0.f, 1.f);
        if (metallic >= 1.f) return RoughConductor(alpha, ConductorFresnel::schlick(color));
        return make_diffuse_specular(color * (1.f - metallic), glm::mix(Vec3f(0.04f), color, metallic), alpha);
    }
    }
    return Lambertian(color);
}

}  // namespace voxray
