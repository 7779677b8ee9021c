// Piecewise-constant distributions for importance sampling: Distribution1D over n equal cells
// of [0, 1) with a density proportional to non-negative weights, and Distribution2D, a marginal
// over rows times one conditional per row (the environment map samples its texels by this, the
// light sampler picks lights by a Distribution1D of their powers). Sampling inverts the CDF, so
// it is exact, takes one number per dimension and maps [0, 1) onto [0, 1) monotonically.
//
// All-zero weights: the distribution samples uniformly instead (pdf 1, pmf 1/n) so that callers
// never divide by zero, and integral() stays 0 so that a caller can tell (Distribution2D relies on
// this: a black row gets marginal probability 0 and its uniform conditional is never reached).
// Weights must be finite and >= 0; anything else throws voxray::Error (a caller bug).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

class Distribution1D {
public:
    struct ContinuousSample {
        float x = 0.f;    // in [0, 1)
        float pdf = 0.f;  // density of x on [0, 1): n * pmf(index)
        int index = 0;    // the cell x falls in
    };
    struct DiscreteSample {
        int index = 0;
        float pmf = 0.f;
        float u_remapped = 0.f;  // u's position inside the chosen cell, rescaled to [0, 1): reusable
    };

    Distribution1D() = default;  // empty: size() == 0, not to be sampled
    explicit Distribution1D(std::span<const float> weights);

    ContinuousSample sample_continuous(float u) const;
    DiscreteSample sample_discrete(float u) const;
    float pdf(float x) const;   // density at x in [0, 1) (x outside is clamped to the end cells)
    float pmf(int index) const; // 0 outside [0, n)
    // The integral of the step function over [0, 1): the mean weight. 0 for all-zero weights.
    float integral() const { return m_integral; }
    bool is_zero() const { return m_integral == 0.f; }
    int size() const { return int(m_weights.size()); }
    size_t size_bytes() const { return (m_weights.size() + m_cdf.size()) * sizeof(float); }

private:
    // The first cell whose CDF interval [cdf[i], cdf[i+1]) holds u; never a zero-weight cell.
    int find_cell(float u) const;

    std::vector<float> m_weights;  // n
    std::vector<float> m_cdf;      // n + 1, cdf[0] = 0, cdf[n] = 1
    float m_integral = 0.f;
};

// A density on [0, 1)^2, constant over the cells of a width x height grid, proportional to
// weights[y * width + x] (row-major: x across a row, y down the rows). sample() draws the row
// by the marginal (u.y) and the column within it by that row's conditional (u.x).
class Distribution2D {
public:
    struct Sample {
        Vec2f p{0.f};     // (x, y) in [0, 1)^2
        float pdf = 0.f;  // density on [0, 1)^2
        int ix = 0, iy = 0;
    };

    Distribution2D() = default;
    Distribution2D(std::span<const float> weights, int width, int height);

    Sample sample(Vec2f u) const;
    float pdf(Vec2f p) const;
    float integral() const { return m_marginal.integral(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    size_t size_bytes() const;

private:
    int m_width = 0, m_height = 0;
    std::vector<Distribution1D> m_conditional;  // one per row
    Distribution1D m_marginal;                  // over rows, by each row's integral
};

}  // namespace voxray
