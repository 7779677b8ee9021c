// Levoy's region boundary surfaces (seed 003 §4.3.3; Levoy 1988): opacity proportional to the
// gradient magnitude, so homogeneous tissue turns transparent and boundaries between tissues
// show. With isovalues f_n and opacities alpha_n,
//     alpha = min(1, (|grad f| / h) * lerp(alpha_n, alpha_{n+1}) over [f_n, f_{n+1}])
// inside [f_1, f_N] (both ends inclusive) and 0 outside; h > 0.
//
// |grad f| here is the normalised magnitude the integrator passes (|grad f| / G_max, in [0, 1]),
// so h is relative to the volume's largest gradient: h = 0.1 makes every boundary at least a
// tenth as steep as the steepest one fully opaque. At |grad f| = 0 alpha is 0. The magnitude is
// clamped to [0, 1] (NaN to 0) so that max_alpha() bounds every sample.
#pragma once

#include <algorithm>
#include <vector>

#include "voxray/classify/linear_opacity.h"

namespace voxray {

struct BoundaryPoint {
    float value = 0.f;
    float alpha = 0.f;
};

class LevoyBoundaryClassifier {
public:
    static constexpr bool needs_gradient = true;

    LevoyBoundaryClassifier() = default;
    // Throws voxray::Error for fewer than two points, values not strictly increasing, alpha
    // outside [0, 1], or h not positive and finite.
    LevoyBoundaryClassifier(std::vector<BoundaryPoint> points, float h);

    float operator()(float value, float gradient_magnitude) const {
        const float g = (gradient_magnitude > 0.f ? std::min(gradient_magnitude, 1.f) : 0.f);
        return std::min(1.f, g * m_inv_h * m_ramp(value));
    }

    float max_alpha(float lo, float hi) const {
        const float ramp = m_ramp.max_alpha(lo, hi);
        return ramp > 0.f ? std::min(1.f, m_inv_h * ramp * (1.f + 1e-6f)) : 0.f;
    }

    float h() const { return 1.f / m_inv_h; }
    // The piecewise-linear part: LinearOpacity with p = 0 is exactly the seed's interpolation.
    const LinearOpacity& ramp() const { return m_ramp; }

private:
    LinearOpacity m_ramp;
    float m_inv_h = 1.f;
};

}  // namespace voxray
