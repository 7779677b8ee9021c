// A 2-D transfer function (`tf2d`, Kniss et al. 2001) over (value, normalised gradient
// magnitude g in [0, 1]): a list of widgets, each with an alpha; a sample takes the largest
// alpha of the widgets it lies in (max, not 1 - prod(1 - alpha): overlapping widgets do not
// build up past the strongest, so one widget's alpha is what the user sees).
//
// box:      value in [value_lo, value_hi] and g in [g_lo, g_hi]. With soft = s in (0, 1] alpha
//           ramps linearly from 0 at an edge to full at a fraction s of the half-width inside,
//           in both axes (the smaller of the two ramps counts).
// triangle: Kniss's boundary widget. Apex at (value, g = 0); at gradient g the widget spans
//           value +- half_width * g, for g in [g_lo, g_hi]. With soft = s alpha ramps from 0 at
//           the slanted edges to full at a fraction s of the half-span inside. At g = 0 the
//           span is a single point and alpha is 0 (a set of measure zero; pinned in tests).
// The magnitude is clamped to [0, 1] first so that max_alpha(), which ignores the gradient,
// stays a bound.
#pragma once

#include <vector>

namespace voxray {

struct Tf2dWidget {
    enum class Shape { box, triangle } shape = Shape::box;
    float alpha = 1.f;
    float value_lo = 0.f, value_hi = 0.f;  // box: the value range
    float value = 0.f, half_width = 0.f;   // triangle: apex value, half-width at g = 1
    float g_lo = 0.f, g_hi = 1.f;          // gradient range, both shapes
    float soft = 0.f;                      // in [0, 1]

    // alpha of this widget at (f, g); g already clamped to [0, 1].
    float operator()(float f, float g) const;
    // The widget's value extent over g in [g_lo, g_hi].
    float extent_lo() const { return shape == Shape::box ? value_lo : value - half_width * g_hi; }
    float extent_hi() const { return shape == Shape::box ? value_hi : value + half_width * g_hi; }
};

class TransferFunction2D {
public:
    static constexpr bool needs_gradient = true;

    TransferFunction2D() = default;
    // Throws voxray::Error for no widgets, alpha or soft outside [0, 1], empty or inverted
    // ranges, or a negative half-width.
    explicit TransferFunction2D(std::vector<Tf2dWidget> widgets);

    float operator()(float value, float gradient_magnitude) const;
    // The largest alpha of the widgets whose value extent overlaps [lo, hi], whatever the gradient.
    float max_alpha(float lo, float hi) const;

    const std::vector<Tf2dWidget>& widgets() const { return m_widgets; }

private:
    std::vector<Tf2dWidget> m_widgets;
};

}  // namespace voxray
