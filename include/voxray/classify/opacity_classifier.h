// The opacity classification stage (seed 003 §4.3): one of a closed set of classifiers,
// dispatched by tag per sample (STYLE habit 1). Each alternative is a small class in its own
// header with
//     float operator()(float value, float gradient_magnitude) const;   // alpha per voxel length
//     float max_alpha(float lo, float hi) const;   // bound over [lo, hi] and any gradient
//     static constexpr bool needs_gradient;        // does alpha depend on |grad f|?
// gradient_magnitude is |grad f| normalised by the volume's largest voxel gradient (so in
// [0, 1], as the seed normalises it); classifiers that do not need it get 0. A classifier that
// needs the raw magnitude (levoy-isovalue: its thickness is in voxels) also has
//     void set_gradient_max(float g);   // the volume's largest |grad f|, value per voxel
// which OpacityClassifier::set_gradient_max forwards to it and ignores for the others.
//
// To add a classifier: its header in include/voxray/classify/, a line in the variant below, its
// scene keys in src/classify/parse_classifiers.cpp and docs/scene-format.md.
#pragma once

#include <variant>

#include "voxray/classify/levoy_boundary.h"
#include "voxray/classify/levoy_isovalue.h"
#include "voxray/classify/linear_opacity.h"
#include "voxray/classify/transfer_function_1d.h"
#include "voxray/classify/transfer_function_2d.h"

namespace voxray {

// LinearOpacity predates the two-argument interface; this adapts it.
struct LinearOpacityClassifier {
    LinearOpacity linear;
    static constexpr bool needs_gradient = false;
    float operator()(float value, float) const { return linear(value); }
    float max_alpha(float lo, float hi) const { return linear.max_alpha(lo, hi); }
};

class OpacityClassifier {
public:
    using Variant = std::variant<LinearOpacityClassifier, LevoyIsovalueClassifier, LevoyBoundaryClassifier,
                                 TransferFunction1D, TransferFunction2D>;

    OpacityClassifier() = default;
    template <class C> OpacityClassifier(C classifier) : m_impl(std::move(classifier)) {}
    OpacityClassifier(LinearOpacity linear) : m_impl(LinearOpacityClassifier{std::move(linear)}) {}

    bool needs_gradient() const {
        return std::visit([](const auto& c) { return std::decay_t<decltype(c)>::needs_gradient; }, m_impl);
    }
    float operator()(float value, float gradient_magnitude) const {
        return std::visit([&](const auto& c) { return c(value, gradient_magnitude); }, m_impl);
    }
    float max_alpha(float lo, float hi) const {
        return std::visit([&](const auto& c) { return c.max_alpha(lo, hi); }, m_impl);
    }
    // The scene builder calls this once the volume is known; a no-op for classifiers that work
    // on the normalised magnitude alone.
    void set_gradient_max(float g) {
        std::visit([&](auto& c) {
            if constexpr (requires { c.set_gradient_max(g); }) c.set_gradient_max(g);
        }, m_impl);
    }
    const Variant& variant() const { return m_impl; }

private:
    Variant m_impl;
};

}  // namespace voxray
