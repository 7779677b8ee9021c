// The rough conductor (shading/bsdf/rough_conductor.h). A viewer below the surface is mirrored
// into the upper hemisphere (z -> -z for both directions) and the result mirrored back.
#include "voxray/shading/bsdf/rough_conductor.h"

#include "voxray/shading/bsdf/fresnel.h"

namespace voxray {

template <class C>
C ConductorFresnelT<C>::operator()(float cos_i) const {
    return m_complex ? fresnel_conductor(cos_i, m_eta, m_k) : fresnel_schlick(m_f0, cos_i);
}

template <class C>
BsdfEvalT<C> RoughConductorT<C>::eval(const Vec3f& wo, const Vec3f& wi, TransportMode) const {
    if (is_delta() || grazing(wo) || !same_hemisphere(wo, wi)) return {};
    const Vec3f o = wo.z < 0.f ? flip_z(wo) : wo;
    const Vec3f i = wo.z < 0.f ? flip_z(wi) : wi;
    const Vec3f m = glm::normalize(o + i);  // both above the surface: never zero
    const float d = m_distrib.d(m);
    const float inv_4cos_o = 1.f / (4.f * o.z);
    BsdfEvalT<C> e;
    e.f_cos = m_fresnel(glm::dot(o, m)) * (d * m_distrib.g2(o, i) * inv_4cos_o);
    e.pdf = m_distrib.g1(o) * d * inv_4cos_o;  // D_o(m) / (4 o.m): the o.m cancel
    return e;
}

template <class C>
float RoughConductorT<C>::pdf(const Vec3f& wo, const Vec3f& wi) const {
    if (is_delta() || grazing(wo) || !same_hemisphere(wo, wi)) return 0.f;
    const Vec3f o = wo.z < 0.f ? flip_z(wo) : wo;
    const Vec3f i = wo.z < 0.f ? flip_z(wi) : wi;
    const Vec3f m = glm::normalize(o + i);
    return m_distrib.g1(o) * m_distrib.d(m) / (4.f * o.z);
}

template <class C>
BsdfSampleT<C> RoughConductorT<C>::sample(const Vec3f& wo, float, Vec2f u, TransportMode) const {
    if (grazing(wo)) return {};
    const bool below = wo.z < 0.f;
    const Vec3f o = below ? flip_z(wo) : wo;
    BsdfSampleT<C> s;
    if (is_delta()) {
        s.wi = reflect_z(o);
        s.weight = m_fresnel(o.z);
        s.pdf = 1.f;
        s.lobe = BsdfLobe::reflection | BsdfLobe::specular;
    } else {
        const Vec3f m = m_distrib.sample_visible(o, u);
        const float cos_om = glm::dot(o, m);
        if (!(cos_om > 0.f)) return {};
        const Vec3f i = reflect(o, m);
        if (!(i.z > 0.f)) return {};  // reflected below the surface: lost
        const float g1_o = m_distrib.g1(o);
        s.pdf = g1_o * m_distrib.d(m) / (4.f * o.z);
        if (!(s.pdf > 0.f) || std::isinf(s.pdf)) return {};
        s.wi = i;
        s.weight = m_fresnel(cos_om) * (m_distrib.g2(o, i) / g1_o);
        s.lobe = BsdfLobe::reflection | BsdfLobe::glossy;
    }
    if (below) s.wi = flip_z(s.wi);
    return s;
}

template class ConductorFresnelT<Vec3f>;
template class ConductorFresnelT<Vec4f>;
template class RoughConductorT<Vec3f>;
template class RoughConductorT<Vec4f>;

}  // namespace voxray
