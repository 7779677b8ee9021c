// The edge-avoiding a-trous denoiser; the method and its weights are in post/denoise_atrous.h.
#include "voxray/post/denoise_atrous.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr float kB3[5] = {1.f / 16, 4.f / 16, 6.f / 16, 4.f / 16, 1.f / 16};
const Vec3f kLuminance(0.2126f, 0.7152f, 0.0722f);  // Rec. 709 Y
constexpr float kAlbedoFloor = 0.01f;  // below it a channel is not demodulated (it would divide noise by ~0)
constexpr float kEpsilon = 1e-10f;     // keeps the luminance weight finite where the variance is 0

float luminance(const Vec3f& c) { return glm::dot(kLuminance, c); }

// Var(sum_c w_c X_c) <= (sum_c w_c sigma_c)^2 (Cauchy-Schwarz), equal for fully correlated channels.
float luminance_variance(const Vec3f& v) {
    const float s = glm::dot(kLuminance, glm::sqrt(glm::max(v, Vec3f(0.f))));
    return s * s;
}

bool known(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The image being filtered and what guides it, row-major.
struct Planes {
    int w = 0, h = 0;
    const Vec3f* albedo = nullptr;
    const Vec3f* normal = nullptr;
    float inv_sn2 = 1.f, inv_sa2 = 1.f;  // 1 / sigma_normal^2, 1 / sigma_albedo^2

    // The feature part of the weight's exponent between pixels p and q.
    float feature_distance(size_t p, size_t q) const {
        const Vec3f dn = normal[p] - normal[q], da = albedo[p] - albedo[q];
        return glm::dot(dn, dn) * inv_sn2 + glm::dot(da, da) * inv_sa2;
    }
};

template <class Body> void for_rows(int h, Body&& body) {
    tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y != r.end(); ++y) body(y);
    });
}

// The variance of the pixel luminance where the input has no estimate: over the 5x5
// neighbourhood, weighted by the features alone (so that an edge does not count as noise).
void estimate_missing(const Planes& pl, const std::vector<Vec3f>& x, std::vector<float>& var, const std::vector<uint8_t>& missing) {
    for_rows(pl.h, [&](int y) {
        for (int xx = 0; xx < pl.w; ++xx) {
            const size_t p = size_t(y) * size_t(pl.w) + size_t(xx);
            if (!missing[p]) continue;
            double sw = 0, s1 = 0, s2 = 0;
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i) {
                    const int qx = xx + i, qy = y + j;
                    if (qx < 0 || qy < 0 || qx >= pl.w || qy >= pl.h) continue;
                    const size_t q = size_t(qy) * size_t(pl.w) + size_t(qx);
                    const double wq = std::exp(-pl.feature_distance(p, q));
                    const double l = luminance(x[q]);
                    sw += wq, s1 += wq * l, s2 += wq * l * l;
                }
            const double mean = s1 / sw;
            var[p] = float(std::max(0.0, s2 / sw - mean * mean));
        }
    });
}

// 3x3 Gaussian (1 2 1)^2 / 16 of the variance: SVGF's prefilter before each pass's weights.
std::vector<float> blur_variance(const Planes& pl, const std::vector<float>& var) {
    std::vector<float> out(var.size());
    static constexpr float k[3] = {0.25f, 0.5f, 0.25f};
    for_rows(pl.h, [&](int y) {
        for (int x = 0; x < pl.w; ++x) {
            float s = 0.f, sw = 0.f;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i) {
                    const int qx = x + i, qy = y + j;
                    if (qx < 0 || qy < 0 || qx >= pl.w || qy >= pl.h) continue;
                    const float wq = k[i + 1] * k[j + 1];
                    s += wq * var[size_t(qy) * size_t(pl.w) + size_t(qx)];
                    sw += wq;
                }
            out[size_t(y) * size_t(pl.w) + size_t(x)] = s / sw;
        }
    });
    return out;
}

// One a-trous pass at `step`: x, var -> x_out, var_out.
void atrous_pass(const Planes& pl, int step, float sigma_l, const std::vector<Vec3f>& x, const std::vector<float>& var,
                 std::vector<Vec3f>& x_out, std::vector<float>& var_out) {
    const std::vector<float> g = blur_variance(pl, var);
    for_rows(pl.h, [&](int y) {
        for (int px = 0; px < pl.w; ++px) {
            const size_t p = size_t(y) * size_t(pl.w) + size_t(px);
            const float lp = luminance(x[p]);
            const float inv_sigma = 1.f / (sigma_l * std::sqrt(std::max(g[p], 0.f)) + kEpsilon);
            Vec3f sum(0.f);
            float sw = 0.f, sv = 0.f;
            for (int j = -2; j <= 2; ++j) {
                const int qy = y + j * step;
                if (qy < 0 || qy >= pl.h) continue;
                for (int i = -2; i <= 2; ++i) {
                    const int qx = px + i * step;
                    if (qx < 0 || qx >= pl.w) continue;
                    const size_t q = size_t(qy) * size_t(pl.w) + size_t(qx);
                    const float e = std::abs(lp - luminance(x[q])) * inv_sigma + pl.feature_distance(p, q);
                    const float wq = kB3[i + 2] * kB3[j + 2] * std::exp(-e);
                    sum += wq * x[q];
                    sv += wq * wq * var[q];
                    sw += wq;
                }
            }
            // sw >= the centre tap's h(0)^2 > 0: the centre's weight is h(0)^2 exp(0).
            x_out[p] = sum / sw;
            var_out[p] = sv / (sw * sw);
        }
    });
}

}  // namespace

std::vector<Vec3f> denoise_atrous(const DenoiseInput& in, const DenoiseParams& params) {
    const size_t n = size_t(in.width) * size_t(in.height);
    if (in.colour.size() != n || in.albedo.size() != n || in.normal.size() != n || (!in.variance.empty() && in.variance.size() != n))
        throw Error("denoise: the colour, albedo, normal and variance planes must all be " + std::to_string(in.width) + "x" +
                    std::to_string(in.height));
    Planes pl;
    pl.w = in.width, pl.h = in.height;
    pl.albedo = in.albedo.data();
    pl.normal = in.normal.data();
    pl.inv_sn2 = float(1.0 / (params.sigma_normal * params.sigma_normal));
    pl.inv_sa2 = float(1.0 / (params.sigma_albedo * params.sigma_albedo));

    // Demodulate: the filter sees the lighting, colour / albedo, and its variance / albedo^2.
    std::vector<Vec3f> divisor(n, Vec3f(1.f));
    if (params.demodulate)
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                if (in.albedo[i][c] > kAlbedoFloor) divisor[i][c] = in.albedo[i][c];
    std::vector<Vec3f> x(n), x_next(n);
    std::vector<float> var(n), var_next(n);
    std::vector<uint8_t> missing(n, 0);
    bool any_missing = false;
    for (size_t i = 0; i < n; ++i) {
        x[i] = in.colour[i] / divisor[i];
        const Vec3f v = in.variance.empty() ? Vec3f(NAN) : in.variance[i];
        if (known(v)) var[i] = luminance_variance(v / (divisor[i] * divisor[i]));
        else missing[i] = 1, any_missing = true;
    }
    if (any_missing) estimate_missing(pl, x, var, missing);

    for (int it = 0; it < params.iterations; ++it) {
        atrous_pass(pl, 1 << it, float(params.sigma_luminance), x, var, x_next, var_next);
        std::swap(x, x_next);
        std::swap(var, var_next);
    }
    for (size_t i = 0; i < n; ++i) x[i] *= divisor[i];
    return x;
}

}  // namespace voxray
