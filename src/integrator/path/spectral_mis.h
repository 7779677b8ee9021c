// Hero-wavelength MIS for a dispersive glass (Wilkie et al. 2014, "Hero Wavelength Spectral
// Sampling"; docs/spectral-paths.md). A spectral path carries four wavelengths in its colour
// lanes (C = Vec4f; the templates also take three): the hero in lane 0, whose BSDF samples
// choose the directions, and three companions rotated by a quarter of the visible range. Each
// of the four could have been the hero with the same probability, so each wavelength j's
// estimate of a path x is
//     f_j(x) / ((1/4) sum_m p_m(x))         (the balance heuristic over the four heroes),
// p_m the path's density had wavelength m chosen its directions. Everything but a dispersive
// glass samples the same directions for every wavelength (the medium's extinction is grey, the
// phase function and the other BSDFs do not depend on the wavelength), so the ratios
// r_m = p_m / p_hero stay 1 and the weight is 1. At a dispersive glass:
//   * smooth: a companion's refraction goes elsewhere (its density of the hero's direction is
//     0): r = (1, 0, 0, 0), the companions end and the hero carries 4x (pbrt's TerminateSecondary);
//   * rough: every wavelength's lobe can make the hero's direction; the companions' throughput
//     takes f_m / p_hero and their ratio p_m / p_hero.
// The weight 4 / sum(r) is the same for every lane, so it lives in the throughput: a change
// of r multiplies beta by sum(r_before) / sum(r_after). Only the glass event's own light
// connection and the emitter its sampled direction finds combine the two strategies over the
// four heroes with the balance heuristic (light_weight and emission_weight below); elsewhere
// the power heuristic of the hero's pdfs holds, which is the same for every hero.
#pragma once

#include <array>
#include <optional>
#include <type_traits>
#include <utility>

#include "voxray/shading/bsdf/rough_dielectric.h"
#include "voxray/shading/surface_material.h"

namespace voxray {

// Each channel's dielectric lobe of a glass that disperses in this pass (C: three channels,
// or four).
template <class C>
class DispersiveGlassT {
public:
    static constexpr int kLanes = C::length();

    // The glass of material m whose channels have the indices n and the tint `tint`; none if it
    // does not disperse in this pass (no index given, or the same in every channel).
    static std::optional<DispersiveGlassT> of(const SurfaceMaterial& m, const C& n, const C& tint) {
        if (m.model != SurfaceModel::dielectric || !(n[0] > 0.f)) return std::nullopt;
        bool same = true;
        for (int k = 1; k < kLanes; ++k) same = same && n[k] == n[0];
        if (same) return std::nullopt;
        const float r = std::clamp(m.roughness, 0.f, 1.f);
        return DispersiveGlassT(n, r * r, tint);
    }
    static std::optional<DispersiveGlassT> of(const SurfaceMaterial& m)
        requires std::is_same_v<C, Vec3f>
    {
        return of(m, m.channel_ior, m.color);
    }

    const RoughDielectricT<C>& hero() const { return m_lobe[0]; }
    bool is_delta() const { return m_lobe[0].is_delta(); }

    // Channel k's f cos from lobe k, and each lobe's density of wi.
    struct Eval {
        C f_cos{0.f}, pdf{0.f};
    };
    Eval eval(const Vec3f& wo, const Vec3f& wi) const {
        Eval e;
        for (int k = 0; k < kLanes; ++k) {
            const BsdfEvalT<C> ek = m_lobe[size_t(k)].eval(wo, wi);
            e.f_cos[k] = ek.f_cos[k];
            e.pdf[k] = ek.pdf;
        }
        return e;
    }

private:
    DispersiveGlassT(const C& n, float alpha, const C& tint)
        : m_lobe(lobes(n, alpha, tint, std::make_index_sequence<size_t(kLanes)>())) {}
    template <size_t... K>
    static std::array<RoughDielectricT<C>, kLanes> lobes(const C& n, float alpha, const C& tint, std::index_sequence<K...>) {
        return {RoughDielectricT<C>(n[int(K)], alpha, tint)...};
    }
    std::array<RoughDielectricT<C>, kLanes> m_lobe;
};
using DispersiveGlass = DispersiveGlassT<Vec3f>;

template <class C>
inline float ratio_sum(const C& r) {
    float sum = 0.f;
    for (int k = 0; k < C::length(); ++k) sum += r[k];
    return sum;
}

// The light connection's weight at a rough dispersive glass, relative to the C / sum(r) the
// throughput holds: the balance heuristic over {light, BSDF} x the heroes.
template <class C>
inline float glass_light_weight(const C& r, const C& bsdf_pdf, float light_pdf) {
    const float denom = ratio_sum(r) + glm::dot(r, bsdf_pdf) / light_pdf;
    return denom > 0.f ? ratio_sum(r) / denom : 0.f;
}

// The same for an emitter the glass's sampled direction found: sum_after = sum(r) after the
// event, sum_before before it, hero_pdf the hero lobe's density of the direction.
inline float glass_emission_weight(float sum_after, float sum_before, float hero_pdf, float light_pdf) {
    const float denom = sum_after + sum_before * light_pdf / hero_pdf;
    return denom > 0.f ? sum_after / denom : 0.f;
}

// The throughput and ratios after the hero lobe's sample bs at a dispersive glass (local wo):
// a smooth glass ends the companions (the hero carries them all), a rough one weighs each
// companion's f and density at the hero's direction.
template <class C>
inline void disperse(const DispersiveGlassT<C>& glass, const Vec3f& wo, const BsdfSampleT<C>& bs, C& beta, C& r) {
    const float before = ratio_sum(r);
    if (bs.is_delta()) {
        const float hero_beta = beta[0] * bs.weight[0], hero_r = r[0];
        beta = C(0.f);
        r = C(0.f);
        beta[0] = hero_beta;
        r[0] = hero_r;
    } else {
        const typename DispersiveGlassT<C>::Eval e = glass.eval(wo, bs.wi);
        beta[0] *= bs.weight[0];
        for (int k = 1; k < C::length(); ++k) {
            beta[k] *= e.f_cos[k] / bs.pdf;
            r[k] *= e.pdf[k] / bs.pdf;
        }
    }
    beta *= before / ratio_sum(r);
}

}  // namespace voxray
