// The ray caster's surface models for the path tracer: a diffuse lobe plus a GGX specular lobe
// with Schlick's Fresnel from a colour F0 (Blinn-Phong's ks, the pbr model's 0.04 or tinted
// metal F0). Not layered like RoughPlastic: the two lobes share one interface.
//
//   specular  f_s = F_schlick(F0, wo.m) D G2 / (4 |cos o| |cos i|)
//   diffuse   f_d = (21 / (20 pi)) rho_d (1 - (1 - |cos i|)^5) (1 - (1 - |cos o|)^5)
//
// The plain sum rho_d / pi + f_s gains energy towards grazing, where Schlick's F rises to 1:
// at 85 degrees, rho_d = 0.8 and F0 = 0.04 reflect 1.45 with a near-mirror lobe and still 1.05
// at alpha = 0.16 (the pbr default roughness 0.4), although rho_d + F0 < 1. So the diffuse term
// is coupled to the specular one, as Ashikhmin & Shirley (2000) do: it is weighted on both
// sides by the Schlick transmittance over 1 - F0, 1 - (1 - cos)^5. That keeps it symmetric
// (reciprocal), and with the 21/20 that renormalises the cosine integral the diffuse albedo is
// rho_d at normal incidence and rho_d (1 - (1 - cos o)^5) at wo. With rho_d + F0 <= 1 per
// channel (surface_bsdf.h scales them down together) the total is at most
// E_s(wo) + 1 - F_schlick(cos o), below 1 while the specular albedo E_s stays below
// F_schlick(cos o), which its shadowing ensures in practice (bsdf_energy_test measures it).
//
// Sampling: the specular lobe with probability p = mean F_schlick(cos o) / (that + mean
// diffuse albedo at wo), else the cosine; pdf = the mixture. Two-sided. alpha < kSmoothAlpha
// makes the specular lobe a delta mirror.
#pragma once

#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/microfacet.h"

namespace voxray {

template <class C>
class DiffuseSpecularT {
public:
    DiffuseSpecularT(const C& diffuse, const C& f0, float alpha)
        : m_diffuse(glm::max(diffuse, C(0.f))), m_f0(glm::clamp(f0, C(0.f), C(1.f))), m_distrib(alpha) {}

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode = TransportMode::radiance) const;
    BsdfSampleT<C> sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode = TransportMode::radiance) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return eval(wo, wi).pdf; }

    uint32_t lobes() const {
        return BsdfLobe::reflection | BsdfLobe::diffuse |
               (m_distrib.effectively_smooth() ? BsdfLobe::specular : BsdfLobe::glossy);
    }
    bool is_delta() const { return false; }
    C albedo() const { return glm::min(m_diffuse + m_f0, C(1.f)); }

    const C& diffuse() const { return m_diffuse; }
    const C& f0() const { return m_f0; }
    float alpha() const { return m_distrib.alpha(); }

    // 1 - (1 - cos)^5: the Schlick transmittance over 1 - F0, the diffuse lobe's weight per side.
    static float diffuse_coupling(float cos_theta) {
        const float m = std::clamp(1.f - cos_theta, 0.f, 1.f), m2 = m * m;
        return 1.f - m2 * m2 * m;
    }

private:
    float specular_probability(float cos_o) const;

    C m_diffuse, m_f0;
    GgxDistribution m_distrib;
};
using DiffuseSpecular = DiffuseSpecularT<Vec3f>;

}  // namespace voxray
