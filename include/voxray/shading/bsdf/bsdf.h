// The path tracer's surface scattering: one of a closed set of BSDFs, dispatched by tag per
// interaction (STYLE habit 1). Each alternative is a small class in its own header.
//
// Contract (Mitsuba's: the cosine is inside eval), all in the local shading frame (z = the
// shading normal; wo towards the viewer, wi towards the light, both unit and away from the
// surface; see bsdf_types.h):
//   BsdfEval   eval(wo, wi, mode)   f_cos = f(wo, wi) |cos theta_i|, and pdf = the solid-angle
//                                   density with which sample() produces wi. Delta lobes are
//                                   invisible to eval (they add 0 to both).
//   BsdfSample sample(wo, u_lobe, u, mode)
//                                   wi, weight = f |cos theta_i| / pdf, pdf, the lobe drawn and
//                                   eta (eta_t / eta_i if it refracted, else 1). For a delta
//                                   lobe: weight = its reflectance or transmittance / the
//                                   probability of choosing it, pdf = that probability, lobe has
//                                   BsdfLobe::specular. Invalid: pdf = 0, weight 0.
//   float      pdf(wo, wi)          = eval(wo, wi).pdf
//   uint32_t   lobes()              BsdfLobe flags of every lobe it has
//   bool       is_delta()           only delta lobes: no light sampling (NEE) can reach it
//   Vec3f      albedo()             a rough reflectance hint for the denoiser's albedo AOV
// u_lobe picks between lobes, u (two numbers) draws the direction, so a sample always uses
// three dimensions. mode = radiance for camera paths, importance for light paths (only the
// dielectric's refraction differs: radiance carries 1/eta^2). A direction in the surface plane
// (z = 0, or |wo.z| < kMinCosTheta) gives zero or an invalid sample, never a NaN.
//
// Every BSDF is a template on the colour C a path carries (bsdf_types.h): Vec3f, under the
// plain names, for RGB and three-wavelength paths; Vec4f for four wavelengths. To add a BSDF:
// its header beside this one (a template on C, instantiated for both in its .cpp), a line in
// the variant, a case in the tests' list (tests/unit/bsdf/bsdf_cases.h) and docs/bsdf.md.
#pragma once

#include <variant>

#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/diffuse_specular.h"
#include "voxray/shading/bsdf/lambertian.h"
#include "voxray/shading/bsdf/rough_conductor.h"
#include "voxray/shading/bsdf/rough_dielectric.h"
#include "voxray/shading/bsdf/rough_plastic.h"

namespace voxray {

template <class C>
class BsdfT {
public:
    using Variant = std::variant<LambertianT<C>, RoughConductorT<C>, RoughDielectricT<C>, RoughPlasticT<C>, DiffuseSpecularT<C>>;

    BsdfT() = default;  // a grey Lambertian
    template <class B> BsdfT(B bsdf) : m_impl(std::move(bsdf)) {}

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode mode = TransportMode::radiance) const {
        return std::visit([&](const auto& b) { return b.eval(wo, wi, mode); }, m_impl);
    }
    BsdfSampleT<C> sample(const Vec3f& wo, float u_lobe, Vec2f u, TransportMode mode = TransportMode::radiance) const {
        return std::visit([&](const auto& b) { return b.sample(wo, u_lobe, u, mode); }, m_impl);
    }
    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        return std::visit([&](const auto& b) { return b.pdf(wo, wi); }, m_impl);
    }
    uint32_t lobes() const {
        return std::visit([](const auto& b) { return b.lobes(); }, m_impl);
    }
    bool is_delta() const {
        return std::visit([](const auto& b) { return b.is_delta(); }, m_impl);
    }
    C albedo() const {
        return std::visit([](const auto& b) { return b.albedo(); }, m_impl);
    }
    const Variant& variant() const { return m_impl; }

private:
    Variant m_impl;
};
using Bsdf = BsdfT<Vec3f>;

}  // namespace voxray
