// A piecewise-linear 1-D transfer function (`tf1d`): control points (value, alpha), linear in
// between. Unlike the linear classifier it has no transition parameter, and two points may
// share a value to make a step (the later point wins at that value, as a right-continuous
// step). Outside [f_1, f_N] alpha is 0 by default -- like the linear classifier, so a value
// range nobody mentioned stays invisible and skippable -- or, with `outside = "clamp"`, the
// alpha of the nearest end point. NaN gives 0.
#pragma once

#include <vector>

namespace voxray {

struct TfPoint {
    float value = 0.f;
    float alpha = 0.f;
};

class TransferFunction1D {
public:
    static constexpr bool needs_gradient = false;
    enum class Outside { zero, clamp };

    TransferFunction1D() = default;
    // Throws voxray::Error for fewer than two points, non-finite or decreasing values, more
    // than two points at one value, or alpha outside [0, 1].
    explicit TransferFunction1D(std::vector<TfPoint> points, Outside outside = Outside::zero);

    float operator()(float value, float = 0.f) const {
        const size_t n = m_points.size();
        if (!(value >= m_points[0].value)) return value < m_points[0].value && m_clamp ? m_points[0].alpha : 0.f;
        if (value >= m_points[n - 1].value) {
            if (value == m_points[n - 1].value || m_clamp) return m_points[n - 1].alpha;
            return 0.f;
        }
        // Few points: a linear scan beats a binary search. The last point at or below value.
        size_t i = 0;
        while (i + 1 < n && value >= m_points[i + 1].value) ++i;
        const TfPoint& a = m_points[i];
        const TfPoint& b = m_points[i + 1];  // b.value > value >= a.value, so no division by 0
        return a.alpha + (b.alpha - a.alpha) * (value - a.value) / (b.value - a.value);
    }

    // alpha is linear between points, so the end points of every overlapped segment bound it.
    float max_alpha(float lo, float hi) const;

    const std::vector<TfPoint>& points() const { return m_points; }
    Outside outside() const { return m_clamp ? Outside::clamp : Outside::zero; }

private:
    std::vector<TfPoint> m_points;
    bool m_clamp = false;
};

}  // namespace voxray
