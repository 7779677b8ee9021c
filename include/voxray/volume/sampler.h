// Reconstruction and gradient estimation on a volume of native type T, at continuous index
// coordinates p (sample centres at integers; valid range [0, dims-1] per axis).
//
// value(p) reconstructs with the SamplingDesc's filter (nearest, trilinear, tricubic B-spline
// -- on raw voxels or on prefiltered coefficients -- or Catmull-Rom), dispatched by tag per
// sample; trilinear keeps its own branch-free path. gradient(p) either blends voxel gradients
// (central, intermediate, Sobel; estimated on the fly at the cell's 8 voxels, or read from the
// precomputed gradient volume) trilinearly to p, or is the analytic derivative of the
// reconstruction filter ("filter"). "Gradient" here is the direction of increasing value
// (grad f), in value per voxel; the outward normal of material is its negation (see
// shading/blinn_phong.h). The seed prints its difference operators as f(x) - f(x+1), i.e.
// -grad f (docs/seed-readings.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "voxray/core/math.h"
#include "voxray/volume/reconstruction_filters.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

// Precomputed once per volume by prepare_sampling, only for the choices that need it.
struct SamplingData {
    std::vector<float> coefficients;  // prefiltered cubic B-spline coefficients, one per voxel
    std::vector<Vec3f> gradients;     // the voxel estimator's gradient, one per voxel (gradient_cache)
};

template <class T>
class Sampler {
public:
    explicit Sampler(const Volume& v, const SamplingDesc& desc = {}, const SamplingData* data = nullptr)
        : m_data(v.data<T>()), m_nx(v.dims().x), m_ny(v.dims().y), m_nz(v.dims().z),
          m_sy(size_t(v.dims().x)), m_sz(size_t(v.dims().x) * size_t(v.dims().y)),
          m_reconstruction(desc.reconstruction), m_estimator(desc.gradient) {
        // prepare_sampling made what the desc asks for; without it (tests, statistics) the
        // sampler falls back to what needs no data: approximating B-spline, on-the-fly gradients.
        if (data && desc.reconstruction == Reconstruction::tricubic_bspline && desc.prefilter && !data->coefficients.empty())
            m_coefficients = data->coefficients.data();
        if (data && desc.gradient_cache && desc.gradient != GradientEstimator::filter_derivative && !data->gradients.empty())
            m_gradients = data->gradients.data();
    }

    float voxel(int i, int j, int k) const { return float(m_data[size_t(k) * m_sz + size_t(j) * m_sy + size_t(i)]); }

    // The reconstructed value at p. p is clamped to the grid, so callers may pass points on its faces.
    float value(const Vec3f& p) const {
        if (m_reconstruction == Reconstruction::trilinear) [[likely]]
            return trilinear_value(p);
        switch (m_reconstruction) {
        case Reconstruction::nearest: return nearest_value(p);
        case Reconstruction::tricubic_bspline:
            return m_coefficients ? cubic_value(m_coefficients, p, bspline_weights) : cubic_value(m_data, p, bspline_weights);
        case Reconstruction::catmull_rom: return cubic_value(m_data, p, catmull_rom_weights);
        default: return trilinear_value(p);
        }
    }

    // The voxel estimator's gradient at voxel (i,j,k) in index units (value per voxel). At the
    // grid faces each falls back to a one-sided difference, so constant data gives exactly 0.
    // The "filter" estimator has no voxel stencil; it evaluates its derivative at the voxel.
    Vec3f voxel_gradient(int i, int j, int k) const {
        switch (m_estimator) {
        case GradientEstimator::intermediate: return intermediate_gradient(i, j, k);
        case GradientEstimator::sobel: return sobel_gradient(i, j, k);
        case GradientEstimator::filter_derivative: return filter_gradient(Vec3f(float(i), float(j), float(k)));
        default: return central_gradient(i, j, k);
        }
    }

    Vec3f gradient(const Vec3f& p) const {
        if (m_gradients) return blend(corner(p), [&](int i, int j, int k) { return m_gradients[index(i, j, k)]; });
        switch (m_estimator) {
        case GradientEstimator::central: return central_blended(p);
        case GradientEstimator::intermediate:
            return blend(corner(p), [&](int i, int j, int k) { return intermediate_gradient(i, j, k); });
        case GradientEstimator::sobel:
            return blend(corner(p), [&](int i, int j, int k) { return sobel_gradient(i, j, k); });
        case GradientEstimator::filter_derivative: return filter_gradient(p);
        }
        return central_blended(p);
    }

    // The analytic gradient of the reconstruction filter at p: 0 for nearest (piecewise
    // constant), the derivative of the trilinear or cubic weights otherwise.
    Vec3f filter_gradient(const Vec3f& p) const {
        switch (m_reconstruction) {
        case Reconstruction::nearest: return Vec3f(0.f);
        case Reconstruction::trilinear: return trilinear_derivative(p);
        case Reconstruction::tricubic_bspline:
            return m_coefficients ? cubic_derivative(m_coefficients, p, bspline_weights, bspline_derivative_weights)
                                  : cubic_derivative(m_data, p, bspline_weights, bspline_derivative_weights);
        case Reconstruction::catmull_rom:
            return cubic_derivative(m_data, p, catmull_rom_weights, catmull_rom_derivative_weights);
        }
        return Vec3f(0.f);
    }

    Vec3f central_gradient(int i, int j, int k) const {
        return Vec3f(diff(i, m_nx, [&](int a) { return voxel(a, j, k); }),
                     diff(j, m_ny, [&](int a) { return voxel(i, a, k); }),
                     diff(k, m_nz, [&](int a) { return voxel(i, j, a); }));
    }

    // f(x+1) - f(x) (seed 003 §4.1.2, sign turned to +grad f); f(x) - f(x-1) at the last voxel.
    Vec3f intermediate_gradient(int i, int j, int k) const {
        return Vec3f(forward(i, m_nx, [&](int a) { return voxel(a, j, k); }),
                     forward(j, m_ny, [&](int a) { return voxel(i, a, k); }),
                     forward(k, m_nz, [&](int a) { return voxel(i, j, a); }));
    }

    // 3-D Sobel (seed 003 §4.1.3 with its misprinted row made symmetric): a central difference
    // along the axis, smoothed across it by the weights 6 (centre), 3 (edge), 2 (corner), which
    // sum to 26; dividing by 26 makes a ramp of slope 1 give exactly 1. Neighbours across the
    // axis clamp to the faces; along it the difference becomes one-sided there.
    Vec3f sobel_gradient(int i, int j, int k) const {
        if (m_nx * m_ny * m_nz <= 1) return Vec3f(0.f);
        const int ii[3] = {clamp_index(i - 1, m_nx), i, clamp_index(i + 1, m_nx)};
        const int jj[3] = {clamp_index(j - 1, m_ny), j, clamp_index(j + 1, m_ny)};
        const int kk[3] = {clamp_index(k - 1, m_nz), k, clamp_index(k + 1, m_nz)};
        static constexpr float w[3][3] = {{2.f, 3.f, 2.f}, {3.f, 6.f, 3.f}, {2.f, 3.f, 2.f}};
        Vec3f g(0.f);
        const float span_x = float(ii[2] - ii[0]), span_y = float(jj[2] - jj[0]), span_z = float(kk[2] - kk[0]);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                if (span_x > 0.f) g.x += w[a][b] * (voxel(ii[2], jj[a], kk[b]) - voxel(ii[0], jj[a], kk[b]));
                if (span_y > 0.f) g.y += w[a][b] * (voxel(ii[a], jj[2], kk[b]) - voxel(ii[a], jj[0], kk[b]));
                if (span_z > 0.f) g.z += w[a][b] * (voxel(ii[a], jj[b], kk[2]) - voxel(ii[a], jj[b], kk[0]));
            }
        return Vec3f(span_x > 0.f ? g.x / (26.f * span_x) : 0.f, span_y > 0.f ? g.y / (26.f * span_y) : 0.f,
                     span_z > 0.f ? g.z / (26.f * span_z) : 0.f);
    }

    // The cell a point lies in: what trilinear reconstruction and the blended voxel gradients
    // read. Located once per sample, it serves the value and then, for a visible sample, the
    // gradient (the ray caster computed it twice before).
    struct Corner {
        int i, j, k;
        size_t base, dx, dy, dz;  // offsets to the +1 neighbours (0 on a one-voxel axis)
        Vec3f f;                  // fractional position in the cell
    };
    struct Located {
        Vec3f p;
        Corner c;
    };
    [[gnu::always_inline]] Located locate(const Vec3f& p) const { return {p, corner(p)}; }
    [[gnu::always_inline]] float value(const Located& l) const {
        if (m_reconstruction == Reconstruction::trilinear) [[likely]]
            return trilinear_value(l.c);
        return value(l.p);
    }
    [[gnu::always_inline]] Vec3f gradient(const Located& l) const {
        if (m_gradients) return blend(l.c, [&](int i, int j, int k) { return m_gradients[index(i, j, k)]; });
        if (m_estimator == GradientEstimator::central) [[likely]]
            return central_blended(l.c);
        return gradient(l.p);
    }

private:

    size_t index(int i, int j, int k) const { return size_t(k) * m_sz + size_t(j) * m_sy + size_t(i); }

    float trilinear_value(const Vec3f& p) const { return trilinear_value(corner(p)); }
    [[gnu::always_inline]] float trilinear_value(const Corner& c) const {
        const T* d = m_data + c.base;
        auto at = [&](size_t o) { return float(d[o]); };
        float c00 = lerp(at(0), at(c.dx), c.f.x);
        float c10 = lerp(at(c.dy), at(c.dy + c.dx), c.f.x);
        float c01 = lerp(at(c.dz), at(c.dz + c.dx), c.f.x);
        float c11 = lerp(at(c.dz + c.dy), at(c.dz + c.dy + c.dx), c.f.x);
        return lerp(lerp(c00, c10, c.f.y), lerp(c01, c11, c.f.y), c.f.z);
    }

    // Derivative of the trilinear interpolant: the cell's differences along one axis blended
    // bilinearly over the other two. A one-voxel axis has derivative 0.
    Vec3f trilinear_derivative(const Vec3f& p) const {
        Corner c = corner(p);
        const T* d = m_data + c.base;
        float v[2][2][2];
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) v[z][y][x] = float(d[z * c.dz + y * c.dy + x * c.dx]);
        auto bil = [](float a00, float a10, float a01, float a11, float s, float t) {
            return lerp(lerp(a00, a10, s), lerp(a01, a11, s), t);
        };
        const float gx = bil(v[0][0][1] - v[0][0][0], v[0][1][1] - v[0][1][0], v[1][0][1] - v[1][0][0],
                             v[1][1][1] - v[1][1][0], c.f.y, c.f.z);
        const float gy = bil(v[0][1][0] - v[0][0][0], v[0][1][1] - v[0][0][1], v[1][1][0] - v[1][0][0],
                             v[1][1][1] - v[1][0][1], c.f.x, c.f.z);
        const float gz = bil(v[1][0][0] - v[0][0][0], v[1][0][1] - v[0][0][1], v[1][1][0] - v[0][1][0],
                             v[1][1][1] - v[0][1][1], c.f.x, c.f.y);
        return Vec3f(gx, gy, gz);
    }

    float nearest_value(const Vec3f& p) const {
        auto round_axis = [](float x, int n) { return std::min(int(std::clamp(x, 0.f, float(n - 1)) + 0.5f), n - 1); };
        return voxel(round_axis(p.x, m_nx), round_axis(p.y, m_ny), round_axis(p.z, m_nz));
    }

    // The 4 taps per axis of a cubic filter: mirrored offsets and the fraction in the cell.
    struct Taps {
        size_t ox[4], oy[4], oz[4];
        Vec3f f;
    };
    Taps taps(const Vec3f& p) const {
        Taps t;
        Corner c = corner(p);
        t.f = c.f;
        for (int m = 0; m < 4; ++m) {
            t.ox[m] = size_t(mirror_index(c.i - 1 + m, m_nx));
            t.oy[m] = size_t(mirror_index(c.j - 1 + m, m_ny)) * m_sy;
            t.oz[m] = size_t(mirror_index(c.k - 1 + m, m_nz)) * m_sz;
        }
        return t;
    }

    template <class U, class W>
    float cubic_value(const U* d, const Vec3f& p, W weights) const {
        const Taps t = taps(p);
        const CubicWeights wx = weights(t.f.x), wy = weights(t.f.y), wz = weights(t.f.z);
        float sum = 0.f;
        for (int c = 0; c < 4; ++c) {
            float plane = 0.f;
            for (int b = 0; b < 4; ++b) {
                const U* row = d + t.oz[c] + t.oy[b];
                const float line = wx.w[0] * float(row[t.ox[0]]) + wx.w[1] * float(row[t.ox[1]]) +
                                   wx.w[2] * float(row[t.ox[2]]) + wx.w[3] * float(row[t.ox[3]]);
                plane += wy.w[b] * line;
            }
            sum += wz.w[c] * plane;
        }
        return sum;
    }

    // The three partial derivatives of the separable cubic in one pass over the 64 taps.
    template <class U, class W, class DW>
    Vec3f cubic_derivative(const U* d, const Vec3f& p, W weights, DW derivative) const {
        const Taps t = taps(p);
        const CubicWeights wx = weights(t.f.x), wy = weights(t.f.y), wz = weights(t.f.z);
        const CubicWeights dx = derivative(t.f.x), dy = derivative(t.f.y), dz = derivative(t.f.z);
        // A one-voxel axis is constant along itself: its derivative is 0, not the kernel's.
        const float ax = m_nx > 1 ? 1.f : 0.f, ay = m_ny > 1 ? 1.f : 0.f, az = m_nz > 1 ? 1.f : 0.f;
        Vec3f g(0.f);
        for (int c = 0; c < 4; ++c) {
            float s_y = 0.f, d_y = 0.f, dx_y = 0.f;  // sum over y of: value line, value line * dy, derivative line
            for (int b = 0; b < 4; ++b) {
                const U* row = d + t.oz[c] + t.oy[b];
                float line = 0.f, dline = 0.f;
                for (int a = 0; a < 4; ++a) {
                    const float v = float(row[t.ox[a]]);
                    line += wx.w[a] * v;
                    dline += dx.w[a] * v;
                }
                s_y += wy.w[b] * line;
                d_y += dy.w[b] * line;
                dx_y += wy.w[b] * dline;
            }
            g.x += wz.w[c] * dx_y;
            g.y += wz.w[c] * d_y;
            g.z += dz.w[c] * s_y;
        }
        return Vec3f(ax * g.x, ay * g.y, az * g.z);
    }

    // Voxel gradients at the cell's 8 corners, blended trilinearly to the cell fraction.
    template <class G>
    Vec3f blend(const Corner& c, G&& at) const {
        const int i0 = c.i, j0 = c.j, k0 = c.k;
        const int i1 = i0 + (c.dx ? 1 : 0), j1 = j0 + (c.dy ? 1 : 0), k1 = k0 + (c.dz ? 1 : 0);
        Vec3f g000 = at(i0, j0, k0), g100 = at(i1, j0, k0);
        Vec3f g010 = at(i0, j1, k0), g110 = at(i1, j1, k0);
        Vec3f g001 = at(i0, j0, k1), g101 = at(i1, j0, k1);
        Vec3f g011 = at(i0, j1, k1), g111 = at(i1, j1, k1);
        Vec3f a = glm::mix(glm::mix(g000, g100, c.f.x), glm::mix(g010, g110, c.f.x), c.f.y);
        Vec3f b = glm::mix(glm::mix(g001, g101, c.f.x), glm::mix(g011, g111, c.f.x), c.f.y);
        return glm::mix(a, b, c.f.z);
    }

    Vec3f central_blended(const Vec3f& p) const { return central_blended(corner(p)); }
    [[gnu::always_inline]] Vec3f central_blended(const Corner& c) const {
        // Away from the faces every central difference has both neighbours: no branches.
        if (c.i >= 1 && c.i + 2 < m_nx && c.j >= 1 && c.j + 2 < m_ny && c.k >= 1 && c.k + 2 < m_nz)
            return interior_gradient(c);
        return blend(c, [&](int i, int j, int k) { return central_gradient(i, j, k); });
    }

    // Central differences of the 2x2x2 cell's voxels along one axis (stride `along`), blended
    // along that axis by `f_along` and bilinearly over the other two (offsets o1, o2, weights
    // f1, f2). 4 loads per row, 4 rows.
    [[gnu::always_inline]] float axis_gradient(const T* d, ptrdiff_t along, float f_along, ptrdiff_t o1, float f1, ptrdiff_t o2, float f2) const {
        float g[2][2];
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a) {
                const T* r = d + a * o1 + b * o2;
                const float g0 = 0.5f * (float(r[along]) - float(r[-along]));
                const float g1 = 0.5f * (float(r[2 * along]) - float(r[0]));
                g[b][a] = g0 + f_along * (g1 - g0);
            }
        return lerp(lerp(g[0][0], g[0][1], f1), lerp(g[1][0], g[1][1], f1), f2);
    }

    [[gnu::always_inline]] Vec3f interior_gradient(const Corner& c) const {
        const T* d = m_data + c.base;
        const ptrdiff_t sx = 1, sy = ptrdiff_t(m_sy), sz = ptrdiff_t(m_sz);
        return Vec3f(axis_gradient(d, sx, c.f.x, sy, c.f.y, sz, c.f.z),
                     axis_gradient(d, sy, c.f.y, sx, c.f.x, sz, c.f.z),
                     axis_gradient(d, sz, c.f.z, sx, c.f.x, sy, c.f.y));
    }

    static float lerp(float a, float b, float t) { return a + t * (b - a); }
    static int clamp_index(int a, int n) { return std::clamp(a, 0, n - 1); }

    template <class F>
    static float diff(int a, int n, F&& f) {
        if (n < 2) return 0.f;
        if (a == 0) return f(1) - f(0);
        if (a == n - 1) return f(n - 1) - f(n - 2);
        return 0.5f * (f(a + 1) - f(a - 1));
    }

    template <class F>
    static float forward(int a, int n, F&& f) {
        if (n < 2) return 0.f;
        if (a == n - 1) return f(n - 1) - f(n - 2);
        return f(a + 1) - f(a);
    }

    [[gnu::always_inline]] Corner corner(const Vec3f& p) const {
        Corner c;
        axis(p.x, m_nx, c.i, c.f.x);
        axis(p.y, m_ny, c.j, c.f.y);
        axis(p.z, m_nz, c.k, c.f.z);
        c.base = size_t(c.k) * m_sz + size_t(c.j) * m_sy + size_t(c.i);
        c.dx = m_nx > 1 ? 1 : 0;
        c.dy = m_ny > 1 ? m_sy : 0;
        c.dz = m_nz > 1 ? m_sz : 0;
        return c;
    }

    // Cell index in [0, n-2] and fraction in [0, 1]; a one-voxel axis has cell 0, fraction 0.
    [[gnu::always_inline]] static void axis(float x, int n, int& cell, float& frac) {
        if (n < 2) { cell = 0; frac = 0.f; return; }
        x = std::clamp(x, 0.f, float(n - 1));
        cell = std::min(int(x), n - 2);
        frac = x - float(cell);
    }

    const T* m_data;
    int m_nx, m_ny, m_nz;
    size_t m_sy, m_sz;
    Reconstruction m_reconstruction;
    GradientEstimator m_estimator;
    const float* m_coefficients = nullptr;  // prefiltered B-spline coefficients, when asked for
    const Vec3f* m_gradients = nullptr;     // precomputed voxel gradients, when asked for
};

}  // namespace voxray
