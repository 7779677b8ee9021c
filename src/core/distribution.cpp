// Distribution1D/2D: CDF inversion over piecewise-constant weights (distribution.h).
#include "voxray/core/distribution.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;  // the largest float below 1

// The cell of [0, 1) split into n that x lies in, clamped so that x = 1 (or a little outside,
// from a caller's rounding) still names an end cell.
int cell_of(float x, int n) {
    if (!(x > 0.f)) return 0;  // also NaN: never cast it to int
    return x >= 1.f ? n - 1 : std::min(int(x * float(n)), n - 1);
}

}  // namespace

Distribution1D::Distribution1D(std::span<const float> weights) : m_weights(weights.begin(), weights.end()) {
    const size_t n = m_weights.size();
    if (n == 0) throw Error("Distribution1D: no weights (needs at least one cell)");
    // Accumulate in double: an 8k-texel row or a million lights would otherwise lose the small
    // cells to rounding. Every CDF entry after the last non-zero weight is then exactly 1.
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const float w = m_weights[i];
        if (!std::isfinite(w) || w < 0.f)
            throw Error("Distribution1D: weight " + std::to_string(i) + " is " + std::to_string(w) +
                        "; weights must be finite and >= 0");
        total += double(w);
    }
    m_cdf.resize(n + 1);
    m_cdf[0] = 0.f;
    if (total > 0.0) {
        double sum = 0.0;
        for (size_t i = 0; i < n; ++i) {
            sum += double(m_weights[i]);
            m_cdf[i + 1] = float(sum / total);
        }
        m_integral = float(total / double(n));
    } else {
        // All zero: uniform, so that sampling stays defined; integral() == 0 says so.
        for (size_t i = 1; i <= n; ++i) m_cdf[i] = float(double(i) / double(n));
        m_integral = 0.f;
    }
    m_cdf[n] = 1.f;
}

int Distribution1D::find_cell(float u) const {
    // The last i with cdf[i] <= u. A zero-weight cell has cdf[i] == cdf[i+1], so the search
    // passes over it to the next cell whose interval really holds u; u < 1 = cdf[n] keeps the
    // black cells after the last bright one out of reach.
    const auto it = std::upper_bound(m_cdf.begin(), m_cdf.end(), u);
    return std::clamp(int(it - m_cdf.begin()) - 1, 0, size() - 1);
}

Distribution1D::ContinuousSample Distribution1D::sample_continuous(float u) const {
    const int n = size();
    const int i = find_cell(u);
    const float width = m_cdf[i + 1] - m_cdf[i];
    const float du = width > 0.f ? std::clamp((u - m_cdf[i]) / width, 0.f, kOneMinusEpsilon) : 0.f;
    float x = std::min((float(i) + du) / float(n), kOneMinusEpsilon);
    // Rounding in (i + du) / n may step over a cell edge; nudge x back so that pdf(x) reads
    // the same cell as this sample (the light tests compare them exactly).
    while (cell_of(x, n) > i) x = std::nextafter(x, 0.f);
    while (cell_of(x, n) < i) x = std::nextafter(x, 1.f);
    return {x, pdf(x), i};
}

Distribution1D::DiscreteSample Distribution1D::sample_discrete(float u) const {
    const int i = find_cell(u);
    const float width = m_cdf[i + 1] - m_cdf[i];
    const float du = width > 0.f ? std::clamp((u - m_cdf[i]) / width, 0.f, kOneMinusEpsilon) : 0.f;
    return {i, pmf(i), du};
}

float Distribution1D::pdf(float x) const {
    if (m_weights.empty()) return 0.f;
    if (is_zero()) return 1.f;
    return m_weights[cell_of(x, size())] / m_integral;
}

float Distribution1D::pmf(int index) const {
    if (index < 0 || index >= size()) return 0.f;
    if (is_zero()) return 1.f / float(size());
    return m_weights[index] / (m_integral * float(size()));
}

Distribution2D::Distribution2D(std::span<const float> weights, int width, int height)
    : m_width(width), m_height(height) {
    if (width <= 0 || height <= 0 || weights.size() != size_t(width) * size_t(height))
        throw Error("Distribution2D: " + std::to_string(weights.size()) + " weights for a " + std::to_string(width) +
                    "x" + std::to_string(height) + " grid");
    m_conditional.reserve(size_t(height));
    std::vector<float> row_integrals(static_cast<size_t>(height));
    for (int y = 0; y < height; ++y) {
        m_conditional.emplace_back(weights.subspan(size_t(y) * size_t(width), size_t(width)));
        row_integrals[size_t(y)] = m_conditional.back().integral();
    }
    m_marginal = Distribution1D(row_integrals);
}

Distribution2D::Sample Distribution2D::sample(Vec2f u) const {
    const Distribution1D::ContinuousSample row = m_marginal.sample_continuous(u.y);
    const Distribution1D::ContinuousSample col = m_conditional[size_t(row.index)].sample_continuous(u.x);
    return {Vec2f(col.x, row.x), row.pdf * col.pdf, col.index, row.index};
}

float Distribution2D::pdf(Vec2f p) const {
    if (m_conditional.empty()) return 0.f;
    const int iy = cell_of(p.y, m_height);
    return m_marginal.pdf(p.y) * m_conditional[size_t(iy)].pdf(p.x);
}

size_t Distribution2D::size_bytes() const {
    size_t bytes = m_marginal.size_bytes() + m_conditional.size() * sizeof(Distribution1D);
    for (const Distribution1D& d : m_conditional) bytes += d.size_bytes();
    return bytes;
}

}  // namespace voxray
