// Glass, resin, water: a dielectric interface that reflects and refracts, rough (GGX, Walter
// et al. 2007, "Microfacet models for refraction through rough surfaces") or smooth (a delta
// mirror plus a delta refractor when alpha < kSmoothAlpha).
//
// eta = index inside / index outside, with the normal (local +z) pointing outside. The side
// is decided by the sign of wo.z: wo.z < 0 means the viewer is inside, and the interface is
// seen with 1/eta. Below, eta is that relative index, eta_wi_side / eta_wo_side.
//
//   reflection   f = F(wo.m) D G2 / (4 |cos o| |cos i|),            m = normalize(wo + wi)
//   refraction   f = (1 - F(wo.m)) D G2 |wi.m| |wo.m|
//                    / (|cos o| |cos i| (wo.m + eta wi.m)^2) x tint,  m = +-normalize(wo + eta wi)
// (the generalized half vector, turned to the outside; only microfacets facing wo with wi
// behind them count). That f is the radiance-mode BTDF (Walter's, which includes the 1/eta^2
// of radiance compression); importance mode multiplies it by eta^2. Hence the adjoint
// relations the tests check, with f_R = radiance mode and f_I = importance mode:
//   f_R(wi, wo) = eta^2 f_R(wo, wi),  i.e.  f_R(wo, wi) / eta_o^2 = f_R(wi, wo) / eta_i^2,
//   f_I(wo, wi) = f_R(wi, wo).
//
// Sampling: a visible normal of wo, then reflection with probability F (refraction 1 - F;
// total internal reflection has F = 1). The weights are G2 / G1(wo) for reflection and
// tint G2 / G1(wo) / eta^2 (radiance) for refraction; the refraction pdf carries the Jacobian
// d(wm)/d(wi) = eta^2 |wi.m| / (wo.m + eta wi.m)^2.
//
// eta within kIndexMatched of 1 is an invisible interface whatever the roughness: wi = -wo,
// weight = tint (a delta transmission), the path tracer's index-matched boundary.
#pragma once

#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/microfacet.h"

namespace voxray {

template <class C>
class RoughDielectricT {
public:
    RoughDielectricT(float eta, float alpha, const C& tint = C(1.f))
        : m_eta(eta > 0.f ? eta : 1.f), m_distrib(alpha), m_tint(tint) {}

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode = TransportMode::radiance) const;
    BsdfSampleT<C> sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode = TransportMode::radiance) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return eval(wo, wi).pdf; }

    uint32_t lobes() const {
        if (index_matched()) return BsdfLobe::transmission | BsdfLobe::specular;
        return BsdfLobe::reflection | BsdfLobe::transmission |
               (is_delta() ? BsdfLobe::specular : BsdfLobe::glossy);
    }
    bool is_delta() const { return index_matched() || m_distrib.effectively_smooth(); }
    C albedo() const { return m_tint; }

    float eta() const { return m_eta; }
    float alpha() const { return m_distrib.alpha(); }
    const C& tint() const { return m_tint; }
    bool index_matched() const { return std::abs(m_eta - 1.f) < kIndexMatched; }

private:
    BsdfSampleT<C> sample_smooth(const Vec3f& o, float eta, float u_lobe, TransportMode mode) const;

    float m_eta;
    GgxDistribution m_distrib;
    C m_tint;
};
using RoughDielectric = RoughDielectricT<Vec3f>;

}  // namespace voxray
