// Extinction of the path tracer's medium from a value (classify/medium.h): the physical curve,
// or the opacity classifier's alpha turned into an extinction over the opacity unit distance l,
//     sigma_t = -ln(1 - min(alpha, cap)) * density_scale / l,
// the limit of the ray caster's prod(1 - alpha_i) with opacity correction as its step shrinks
// (DESIGN "One transfer function, two integrators"). max_sigma_t bounds it over a value range
// and any gradient, from the classifier's own bound, so majorants built from it hold.
#pragma once

#include <cmath>

#include "voxray/classify/medium.h"
#include "voxray/classify/opacity_classifier.h"

namespace voxray {

class MediumClassifier {
public:
    MediumClassifier() = default;
    MediumClassifier(const MediumDesc& desc, const OpacityClassifier& opacity, float opacity_unit_mm)
        : m_opacity(opacity), m_sigma(desc.sigma_t), m_scale(desc.density_scale),
          m_scale_over_unit(desc.density_scale / opacity_unit_mm) {}

    // Does sigma_t depend on |grad f| (a gradient-dependent opacity classifier)?
    bool needs_gradient() const { return !m_sigma && m_opacity.needs_gradient(); }
    bool physical() const { return m_sigma.has_value(); }

    // sigma_t (per mm) at value f; gradient_n is |grad f| normalised as the classifiers see it.
    float sigma_t(float f, float gradient_n = 0.f) const {
        if (m_sigma) return m_scale * (*m_sigma)(f);
        return sigma_of_alpha(m_opacity(f, gradient_n));
    }

    // An upper bound of sigma_t over values in [lo, hi] (and any gradient).
    float max_sigma_t(float lo, float hi) const {
        if (!(lo <= hi)) return 0.f;
        if (m_sigma) return m_scale * m_sigma->max_over(lo, hi);
        return sigma_of_alpha(m_opacity.max_alpha(lo, hi));
    }

    float sigma_of_alpha(float alpha) const {
        if (!(alpha > 0.f)) return 0.f;
        return -std::log1p(-std::min(alpha, kMediumAlphaCap)) * m_scale_over_unit;
    }

private:
    OpacityClassifier m_opacity;
    std::optional<PiecewiseLinear<float>> m_sigma;
    float m_scale = 1.f;
    float m_scale_over_unit = 1.f;
};

}  // namespace voxray
