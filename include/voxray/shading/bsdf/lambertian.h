// The Lambertian BSDF: f = albedo / pi, two-sided (a viewer below the surface sees the same
// diffuse reflector mirrored), sampled by the cosine, so every sample's weight is the albedo.
// The smallest BSDF and the template for the others: eval, sample, pdf, lobes, is_delta, albedo.
#pragma once

#include "voxray/core/sampling.h"
#include "voxray/shading/bsdf/bsdf_types.h"

namespace voxray {

template <class C>
class LambertianT {
public:
    explicit LambertianT(const C& albedo = C(0.5f)) : m_albedo(albedo) {}

    BsdfEvalT<C> eval(const Vec3f& wo, const Vec3f& wi, TransportMode = TransportMode::radiance) const {
        if (!same_hemisphere(wo, wi)) return {};
        const float c = std::abs(wi.z);
        return {m_albedo * (c * kInvPiF), c * kInvPiF};
    }

    BsdfSampleT<C> sample(const Vec3f& wo, float, Vec2f u, TransportMode = TransportMode::radiance) const {
        if (wo.z == 0.f) return {};
        Vec3f wi = sample_cosine_hemisphere(u);
        if (!(wi.z > 0.f)) return {};  // the disk's rim maps to z = 0
        const float pdf = wi.z * kInvPiF;
        if (wo.z < 0.f) wi = flip_z(wi);
        return {wi, m_albedo, pdf, BsdfLobe::reflection | BsdfLobe::diffuse, 1.f};
    }

    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        return same_hemisphere(wo, wi) ? std::abs(wi.z) * kInvPiF : 0.f;
    }

    uint32_t lobes() const { return BsdfLobe::reflection | BsdfLobe::diffuse; }
    bool is_delta() const { return false; }
    C albedo() const { return m_albedo; }

private:
    C m_albedo;
};
using Lambertian = LambertianT<Vec3f>;

}  // namespace voxray
