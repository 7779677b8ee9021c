// Linear opacity classification with a transition parameter p (VolCastIA, seed 003 §4.3.1).
//
// Control points (f_n, alpha_n, p_n), sorted by value. Between f_n and f_{n+1} the transition
// value is t_n = f_n + p_n (f_{n+1} - f_n); the opacity is
//     alpha_n                                                   f_n <= f < t_n
//     alpha_n + (alpha_{n+1} - alpha_n) (f - t_n) / (f_{n+1} - t_n)   t_n <= f < f_{n+1}
//     0                                                         f outside [f_1, f_N]
// The seed prints the second line with weights (f - t)/(f2 - f1) and (f2 - f)/(f2 - f1), which
// sum to one only when p = 0 and make alpha jump at t and at f_{n+1}; the plateau-then-ramp
// above is the evident intent (docs/seed-readings.md; both readings are pinned in
// tests/unit/classify/linear_opacity_test.cpp). The top point is inclusive (f = f_N gives
// alpha_N) so that a point at the type's maximum covers every voxel; NaN gives 0.
//
// alpha is the opacity of one voxel length of material: the integrator corrects it for its
// step size (integrator/opacity_correction.h).
#pragma once

#include <vector>

namespace voxray {

struct OpacityPoint {
    float value = 0.f;
    float alpha = 0.f;
    float p = 0.f;  // transition parameter in [0, 1] for the segment that starts here
};

class LinearOpacity {
public:
    LinearOpacity() = default;
    // Throws voxray::Error if the points are not strictly increasing in value, alpha or p are
    // outside [0, 1], or there are fewer than two points.
    explicit LinearOpacity(std::vector<OpacityPoint> points);

    float operator()(float f) const {
        const size_t n = m_points.size();
        if (!(f >= m_points[0].value && f <= m_points[n - 1].value)) return 0.f;  // NaN too
        size_t i = segment(f);
        if (i + 1 == n) return m_points[i].alpha;
        const OpacityPoint& a = m_points[i];
        const OpacityPoint& b = m_points[i + 1];
        const float t = a.value + a.p * (b.value - a.value);
        if (f < t || b.value <= t) return a.alpha;
        return a.alpha + (b.alpha - a.alpha) * (f - t) / (b.value - t);
    }

    // An upper bound of alpha over [lo, hi], for empty-space skipping: 0 means every value in
    // the range is fully transparent.
    float max_alpha(float lo, float hi) const;

    const std::vector<OpacityPoint>& points() const { return m_points; }

private:
    size_t segment(float f) const {
        // Few points: a linear scan beats a binary search.
        size_t i = 0;
        while (i + 1 < m_points.size() && f >= m_points[i + 1].value) ++i;
        return i;
    }
    std::vector<OpacityPoint> m_points;
};

}  // namespace voxray
