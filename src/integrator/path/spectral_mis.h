// Hero-wavelength MIS for a dispersive glass (Wilkie et al. 2014, "Hero Wavelength Spectral
// Sampling"; docs/spectral-paths.md). A spectral path pass carries three wavelengths in the
// colour channels: the hero in channel 0, whose BSDF samples choose the directions, and two
// companions rotated by a third of the visible range. Each of the three could have been the
// hero with the same probability, so each wavelength j's estimate of a path x is
//     f_j(x) / ((1/3) sum_m p_m(x))         (the balance heuristic over the three heroes),
// p_m the path's density had wavelength m chosen its directions. Everything but a dispersive
// glass samples the same directions for every wavelength (the medium's extinction is grey, the
// phase function and the other BSDFs do not depend on the wavelength), so the ratios
// r_m = p_m / p_hero stay 1 and the weight is 1. At a dispersive glass:
//   * smooth: a companion's refraction goes elsewhere (its density of the hero's direction is
//     0): r = (1, 0, 0), the companions end and the hero carries 3x (pbrt's TerminateSecondary);
//   * rough: every wavelength's lobe can make the hero's direction; the companions' throughput
//     takes f_m / p_hero and their ratio p_m / p_hero.
// The weight 3 / sum(r) is the same for every channel, so it lives in the throughput: a change
// of r multiplies beta by sum(r_before) / sum(r_after). Only the glass event's own light
// connection and the emitter its sampled direction finds combine the two strategies over the
// three heroes with the balance heuristic (light_weight and emission_weight below); elsewhere
// the power heuristic of the hero's pdfs holds, which is the same for every hero.
#pragma once

#include <array>
#include <optional>

#include "voxray/shading/bsdf/rough_dielectric.h"
#include "voxray/shading/surface_material.h"

namespace voxray {

// The three channels' dielectric lobes of a glass that disperses in this pass.
class DispersiveGlass {
public:
    static std::optional<DispersiveGlass> of(const SurfaceMaterial& m) {
        const Vec3f& n = m.channel_ior;
        if (m.model != SurfaceModel::dielectric || !(n.x > 0.f) || (n.x == n.y && n.x == n.z)) return std::nullopt;
        const float r = std::clamp(m.roughness, 0.f, 1.f);
        return DispersiveGlass(n, r * r, m.color);
    }

    const RoughDielectric& hero() const { return m_lobe[0]; }
    bool is_delta() const { return m_lobe[0].is_delta(); }

    // Channel k's f cos from lobe k, and each lobe's density of wi.
    struct Eval {
        Vec3f f_cos{0.f}, pdf{0.f};
    };
    Eval eval(const Vec3f& wo, const Vec3f& wi) const {
        Eval e;
        for (int k = 0; k < 3; ++k) {
            const BsdfEval ek = m_lobe[size_t(k)].eval(wo, wi);
            e.f_cos[k] = ek.f_cos[k];
            e.pdf[k] = ek.pdf;
        }
        return e;
    }

private:
    DispersiveGlass(const Vec3f& n, float alpha, const Vec3f& tint)
        : m_lobe{RoughDielectric(n.x, alpha, tint), RoughDielectric(n.y, alpha, tint), RoughDielectric(n.z, alpha, tint)} {}
    std::array<RoughDielectric, 3> m_lobe;
};

inline float ratio_sum(const Vec3f& r) { return r.x + r.y + r.z; }

// The light connection's weight at a rough dispersive glass, relative to the 3 / sum(r) the
// throughput holds: the balance heuristic over {light, BSDF} x the three heroes.
inline float glass_light_weight(const Vec3f& r, const Vec3f& bsdf_pdf, float light_pdf) {
    const float denom = ratio_sum(r) + glm::dot(r, bsdf_pdf) / light_pdf;
    return denom > 0.f ? ratio_sum(r) / denom : 0.f;
}

// The same for an emitter the glass's sampled direction found: sum_after = sum(r) after the
// event, sum_before before it, hero_pdf the hero lobe's density of the direction.
inline float glass_emission_weight(float sum_after, float sum_before, float hero_pdf, float light_pdf) {
    const float denom = sum_after + sum_before * light_pdf / hero_pdf;
    return denom > 0.f ? sum_after / denom : 0.f;
}

// The throughput and ratios after the hero lobe's sample bs at a dispersive glass (local wo).
inline void disperse(const DispersiveGlass& glass, const Vec3f& wo, const BsdfSample& bs, Vec3f& beta, Vec3f& r) {
    const float before = ratio_sum(r);
    if (bs.is_delta()) {
        beta = Vec3f(beta.x * bs.weight.x, 0.f, 0.f);
        r = Vec3f(r.x, 0.f, 0.f);
    } else {
        const DispersiveGlass::Eval e = glass.eval(wo, bs.wi);
        beta = Vec3f(beta.x * bs.weight.x, beta.y * e.f_cos.y / bs.pdf, beta.z * e.f_cos.z / bs.pdf);
        r = Vec3f(r.x, r.y * e.pdf.y / bs.pdf, r.z * e.pdf.z / bs.pdf);
    }
    beta *= before / ratio_sum(r);
}

}  // namespace voxray
