// The rough plastic (shading/bsdf/rough_plastic.h).
#include "voxray/shading/bsdf/rough_plastic.h"

#include "glossy_over_diffuse.h"
#include "voxray/shading/bsdf/fresnel.h"

namespace voxray {

template <class C>
RoughPlasticT<C>::RoughPlasticT(const C& diffuse, float eta, float alpha)
    : m_diffuse(glm::clamp(diffuse, C(0.f), C(1.f))), m_eta(eta > 0.f ? eta : 1.f), m_distrib(alpha) {
    m_f_int = diffuse_fresnel_internal(m_eta);
    const C denom = C(1.f) - m_diffuse * m_f_int;  // > 0: rho <= 1 and F_int < 1
    m_diffuse_scale = m_diffuse / (kPiF * m_eta * m_eta * denom);
    m_diffuse_weight = average(m_diffuse * (1.f - m_f_int) / denom);
}

template <class C>
float RoughPlasticT<C>::specular_probability(float f_o) const {
    const float w_s = f_o, w_d = (1.f - f_o) * m_diffuse_weight;
    return w_s + w_d > 0.f ? w_s / (w_s + w_d) : 1.f;
}

template <class C>
BsdfEvalT<C> RoughPlasticT<C>::eval(const Vec3f& wo, const Vec3f& wi, TransportMode) const {
    if (grazing(wo) || !same_hemisphere(wo, wi)) return {};
    const Vec3f o = wo.z < 0.f ? flip_z(wo) : wo;
    const Vec3f i = wo.z < 0.f ? flip_z(wi) : wi;
    const float f_o = fresnel_dielectric(o.z, m_eta), f_i = fresnel_dielectric(i.z, m_eta);
    const float p_s = specular_probability(f_o);
    BsdfEvalT<C> e;
    e.f_cos = m_diffuse_scale * ((1.f - f_i) * (1.f - f_o) * i.z);
    e.pdf = (1.f - p_s) * i.z * kInvPiF;
    if (!m_distrib.effectively_smooth()) {
        const Vec3f m = glm::normalize(o + i);
        const float d = m_distrib.d(m);
        const float inv_4cos_o = 1.f / (4.f * o.z);
        e.f_cos += C(fresnel_dielectric(glm::dot(o, m), m_eta) * d * m_distrib.g2(o, i) * inv_4cos_o);
        e.pdf += p_s * m_distrib.g1(o) * d * inv_4cos_o;
    }
    return e;
}

template <class C>
BsdfSampleT<C> RoughPlasticT<C>::sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode) const {
    if (grazing(wo)) return {};
    const bool below = wo.z < 0.f;
    const Vec3f o = below ? flip_z(wo) : wo;
    const float f_o = fresnel_dielectric(o.z, m_eta);
    const float p_s = specular_probability(f_o);
    return sample_glossy_over_diffuse(o, below, u_lobe, u, p_s, C(f_o), m_distrib,
                                      [&](const Vec3f& oo, const Vec3f& i) { return eval(oo, i, mode); });
}

template class RoughPlasticT<Vec3f>;
template class RoughPlasticT<Vec4f>;

}  // namespace voxray
