// The rough and smooth dielectric (shading/bsdf/rough_dielectric.h). Every branch first
// mirrors an inside viewer (wo.z < 0) to z > 0 and inverts eta, so the code below only sees a
// viewer above an interface of relative index eta; the sampled direction is mirrored back.
#include "voxray/shading/bsdf/rough_dielectric.h"

#include "voxray/shading/bsdf/fresnel.h"

namespace voxray {

template <class C>
BsdfEvalT<C> RoughDielectricT<C>::eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode) const {
    if (is_delta() || grazing(wo) || wi.z == 0.f) return {};
    const bool inside = wo.z < 0.f;
    const float eta = inside ? 1.f / m_eta : m_eta;
    const Vec3f o = inside ? flip_z(wo) : wo;
    const Vec3f i = inside ? flip_z(wi) : wi;
    const float g1_o = m_distrib.g1(o);
    BsdfEvalT<C> e;
    if (i.z > 0.f) {
        const Vec3f m = glm::normalize(o + i);
        const float f = fresnel_dielectric(glm::dot(o, m), eta);
        const float d = m_distrib.d(m);
        const float inv_4cos_o = 1.f / (4.f * o.z);
        e.f_cos = C(f * d * m_distrib.g2(o, i) * inv_4cos_o);
        e.pdf = f * g1_o * d * inv_4cos_o;
        return e;
    }
    const Vec3f h = o + eta * i;
    const float len2 = glm::dot(h, h);
    if (!(len2 > 0.f)) return {};
    Vec3f m = h / std::sqrt(len2);
    if (m.z < 0.f) m = -m;
    const float cos_om = glm::dot(o, m), cos_im = glm::dot(i, m);
    if (!(cos_om > 0.f) || !(cos_im < 0.f)) return {};  // a back-facing microfacet
    const float t = 1.f - fresnel_dielectric(cos_om, eta);
    const float denom = cos_om + eta * cos_im;
    const float denom2 = denom * denom;
    const float d = m_distrib.d(m);
    const float f = t * d * m_distrib.g2(o, i) * (-cos_im) * cos_om / (o.z * denom2);
    e.f_cos = m_tint * (mode == TransportMode::importance ? f * eta * eta : f);
    e.pdf = t * g1_o * d * cos_om / o.z * (eta * eta * (-cos_im) / denom2);
    return e;
}

template <class C>
BsdfSampleT<C> RoughDielectricT<C>::sample_smooth(const Vec3f& o, float eta, float u_lobe, TransportMode mode) const {
    const float radiance_scale = mode == TransportMode::radiance ? 1.f / (eta * eta) : 1.f;
    BsdfSampleT<C> s;
    if (index_matched()) {
        s.wi = -o;
        s.weight = m_tint * radiance_scale;
        s.pdf = 1.f;
        s.lobe = BsdfLobe::transmission | BsdfLobe::specular;
        s.eta = eta;
        return s;
    }
    float cos_t;
    const float f = fresnel_dielectric(o.z, eta, &cos_t);
    if (u_lobe < f) {
        s.wi = reflect_z(o);
        s.weight = C(1.f);  // F / F
        s.pdf = f;
        s.lobe = BsdfLobe::reflection | BsdfLobe::specular;
    } else {
        s.wi = Vec3f(-o.x / eta, -o.y / eta, -cos_t);
        s.weight = m_tint * radiance_scale;  // tint (1 - F) / (1 - F)
        s.pdf = 1.f - f;
        s.lobe = BsdfLobe::transmission | BsdfLobe::specular;
        s.eta = eta;
    }
    return s;
}

template <class C>
BsdfSampleT<C> RoughDielectricT<C>::sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode) const {
    if (grazing(wo)) return {};
    const bool inside = wo.z < 0.f;
    const float eta = inside ? 1.f / m_eta : m_eta;
    const Vec3f o = inside ? flip_z(wo) : wo;
    BsdfSampleT<C> s;
    if (is_delta()) {
        s = sample_smooth(o, eta, u_lobe, mode);
    } else {
        const Vec3f m = m_distrib.sample_visible(o, u);
        const float cos_om = glm::dot(o, m);
        if (!(cos_om > 0.f)) return {};
        float cos_t;
        const float f = fresnel_dielectric(cos_om, eta, &cos_t);
        const float g1_o = m_distrib.g1(o);
        const float d = m_distrib.d(m);
        if (u_lobe < f) {
            const Vec3f i = reflect(o, m);
            if (!(i.z > 0.f)) return {};
            s.wi = i;
            s.pdf = f * g1_o * d / (4.f * o.z);
            s.weight = C(m_distrib.g2(o, i) / g1_o);
            s.lobe = BsdfLobe::reflection | BsdfLobe::glossy;
        } else {
            const Vec3f i = -o / eta + (cos_om / eta - cos_t) * m;  // Snell through m
            if (!(i.z < 0.f)) return {};
            const float cos_im = glm::dot(i, m);
            const float denom = cos_om + eta * cos_im;
            s.wi = i;
            s.pdf = (1.f - f) * g1_o * d * cos_om / o.z * (eta * eta * (-cos_im) / (denom * denom));
            const float w = m_distrib.g2(o, i) / g1_o;
            s.weight = m_tint * (mode == TransportMode::radiance ? w / (eta * eta) : w);
            s.lobe = BsdfLobe::transmission | BsdfLobe::glossy;
            s.eta = eta;
        }
        if (!(s.pdf > 0.f) || std::isinf(s.pdf)) return {};
    }
    if (inside) s.wi = flip_z(s.wi);
    return s;
}

template class RoughDielectricT<Vec3f>;
template class RoughDielectricT<Vec4f>;

}  // namespace voxray
