// Plastic, paint, varnished wood: a smooth-index dielectric coating (GGX rough or smooth) over
// a Lambertian base, after Mitsuba's roughplastic. Two lobes, both reflection only:
//
//   specular  f_s = F(wo.m) D G2 / (4 |cos o| |cos i|)       (the coating's own reflection)
//   diffuse   f_d = (1 - F(cos i)) (1 - F(cos o)) rho / (pi eta^2 (1 - rho F_int))
//
// Light enters the coating (transmittance 1 - F of the smooth interface), bounces in the base
// and between base and coating (the geometric series 1 / (1 - rho F_int), F_int the coating's
// internal diffuse reflectance, fresnel.h diffuse_fresnel_internal), leaves through 1 - F, and
// the 1/eta^2 is the radiance leaving the dense coating into a wider solid angle. f_d is
// symmetric, so the BSDF is reciprocal; its albedo is
//   (1 - F(cos o)) rho (1 - F_int) / (1 - rho F_int)  <=  1 - F(cos o),
// using eta^2 (1 - F_int) = 1 - F_avg(eta), so specular + diffuse stays below 1 up to the
// specular lobe's own shadowing loss. The Fresnel in the diffuse term is the smooth one even
// for a rough coating (Mitsuba 0.5's choice; Mitsuba 3 tabulates the rough transmittance).
//
// Sampling: the specular lobe (visible normals, or the mirror when smooth) with probability
// p = F(cos o) / (F(cos o) + mean diffuse albedo at wo), else the cosine. pdf = the mixture
// p pdf_s + (1 - p) pdf_d (only the diffuse part when the coating is smooth: the mirror is a
// delta). Two-sided like the others.
#pragma once

#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/microfacet.h"

namespace voxray {

template <class C>
class RoughPlasticT {
public:
    RoughPlasticT(const C& diffuse, float eta, float alpha);

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode = TransportMode::radiance) const;
    BsdfSampleT<C> sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode = TransportMode::radiance) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return eval(wo, wi).pdf; }

    uint32_t lobes() const {
        return BsdfLobe::reflection | BsdfLobe::diffuse |
               (m_distrib.effectively_smooth() ? BsdfLobe::specular : BsdfLobe::glossy);
    }
    bool is_delta() const { return false; }  // the base is always diffuse
    C albedo() const { return m_diffuse; }

    const C& diffuse() const { return m_diffuse; }
    float eta() const { return m_eta; }
    float alpha() const { return m_distrib.alpha(); }
    float internal_reflectance() const { return m_f_int; }

private:
    // Probability of sampling the specular lobe for a viewer with |cos o| = cos_o whose
    // coating reflectance is f_o.
    float specular_probability(float f_o) const;

    C m_diffuse;
    float m_eta;
    GgxDistribution m_distrib;
    float m_f_int;            // F_int(eta)
    C m_diffuse_scale;        // rho / (pi eta^2 (1 - rho F_int))
    float m_diffuse_weight;   // mean of rho (1 - F_int) / (1 - rho F_int): the albedo over 1 - F(cos o)
};
using RoughPlastic = RoughPlasticT<Vec3f>;

}  // namespace voxray
