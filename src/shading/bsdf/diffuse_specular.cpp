// The coupled diffuse + GGX specular BSDF (shading/bsdf/diffuse_specular.h).
#include "voxray/shading/bsdf/diffuse_specular.h"

#include "glossy_over_diffuse.h"
#include "voxray/shading/bsdf/fresnel.h"

namespace voxray {

namespace {
constexpr float kDiffuseNorm = 21.f / (20.f * kPiF);  // 1 / integral of (1 - (1 - mu)^5) 2 mu dmu, over pi
}

template <class C>
float DiffuseSpecularT<C>::specular_probability(float cos_o) const {
    const float w_s = average(fresnel_schlick(m_f0, cos_o));
    const float w_d = average(m_diffuse) * diffuse_coupling(cos_o);
    return w_s + w_d > 0.f ? w_s / (w_s + w_d) : 1.f;
}

template <class C>
BsdfEvalT<C> DiffuseSpecularT<C>::eval(const Vec3f& wo, const Vec3f& wi, TransportMode) const {
    if (grazing(wo) || !same_hemisphere(wo, wi)) return {};
    const Vec3f o = wo.z < 0.f ? flip_z(wo) : wo;
    const Vec3f i = wo.z < 0.f ? flip_z(wi) : wi;
    const float p_s = specular_probability(o.z);
    BsdfEvalT<C> e;
    e.f_cos = m_diffuse * (kDiffuseNorm * diffuse_coupling(i.z) * diffuse_coupling(o.z) * i.z);
    e.pdf = (1.f - p_s) * i.z * kInvPiF;
    if (!m_distrib.effectively_smooth()) {
        const Vec3f m = glm::normalize(o + i);
        const float d = m_distrib.d(m);
        const float inv_4cos_o = 1.f / (4.f * o.z);
        e.f_cos += fresnel_schlick(m_f0, glm::dot(o, m)) * (d * m_distrib.g2(o, i) * inv_4cos_o);
        e.pdf += p_s * m_distrib.g1(o) * d * inv_4cos_o;
    }
    return e;
}

template <class C>
BsdfSampleT<C> DiffuseSpecularT<C>::sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode) const {
    if (grazing(wo)) return {};
    const bool below = wo.z < 0.f;
    const Vec3f o = below ? flip_z(wo) : wo;
    const float p_s = specular_probability(o.z);
    return sample_glossy_over_diffuse(o, below, u_lobe, u, p_s, fresnel_schlick(m_f0, o.z), m_distrib,
                                      [&](const Vec3f& oo, const Vec3f& i) { return eval(oo, i, mode); });
}

template class DiffuseSpecularT<Vec3f>;
template class DiffuseSpecularT<Vec4f>;

}  // namespace voxray
