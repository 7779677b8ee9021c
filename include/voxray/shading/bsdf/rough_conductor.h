// A metal: GGX microfacet reflection (microfacet.h) with a conductor's Fresnel, either exact
// from a complex index per RGB channel (metals.h names the common ones) or Schlick's form from
// a normal-incidence colour F0 (the glTF metal). Two-sided; alpha below kSmoothAlpha is a
// perfect mirror (a delta lobe).
//
//   f(wo, wi) = F(wo.m) D(m) G2(wo, wi) / (4 |cos o| |cos i|),  m = normalize(wo + wi)
//
// Sampled through the visible normals of wo, so a sample's weight is F G2 / G1(wo) <= 1 and
// its pdf D_wo(m) / (4 wo.m). Microfacets that would reflect below the surface give invalid
// samples: the single-scattering energy they stand for is lost (a few percent at alpha ~ 0.6).
#pragma once

#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/microfacet.h"

namespace voxray {

// The conductor's Fresnel term: one of the two forms, chosen at creation.
template <class C>
class ConductorFresnelT {
public:
    static ConductorFresnelT schlick(const C& f0) {
        ConductorFresnelT f;
        f.m_f0 = f0;
        return f;
    }
    // eta + i k relative to the outside medium (air: the named metals' values as they are).
    static ConductorFresnelT complex_ior(const C& eta, const C& k) {
        ConductorFresnelT f;
        f.m_complex = true;
        f.m_eta = eta;
        f.m_k = k;
        return f;
    }

    C operator()(float cos_i) const;
    bool is_complex() const { return m_complex; }
    const C& f0() const { return m_f0; }   // Schlick
    const C& eta() const { return m_eta; } // complex
    const C& k() const { return m_k; }

private:
    bool m_complex = false;
    C m_f0{1.f}, m_eta{1.f}, m_k{0.f};
};
using ConductorFresnel = ConductorFresnelT<Vec3f>;

template <class C>
class RoughConductorT {
public:
    RoughConductorT(float alpha, const ConductorFresnelT<C>& fresnel) : m_distrib(alpha), m_fresnel(fresnel) {}

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode = TransportMode::radiance) const;
    BsdfSampleT<C> sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode = TransportMode::radiance) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const;

    uint32_t lobes() const {
        return BsdfLobe::reflection | (is_delta() ? BsdfLobe::specular : BsdfLobe::glossy);
    }
    bool is_delta() const { return m_distrib.effectively_smooth(); }
    C albedo() const { return m_fresnel(1.f); }  // the normal-incidence reflectance

    float alpha() const { return m_distrib.alpha(); }
    const ConductorFresnelT<C>& fresnel() const { return m_fresnel; }

private:
    GgxDistribution m_distrib;
    ConductorFresnelT<C> m_fresnel;
};
using RoughConductor = RoughConductorT<Vec3f>;

}  // namespace voxray
