// Median and Gaussian filters of the manipulation stage (see the header for the definitions).
#include "voxray/volume/filters/volume_filters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <tbb/parallel_for.h>

#include "voxray/core/error.h"

namespace voxray {

namespace {

// An empty volume of the same geometry and type with the same descriptive fields.
Volume like(const Volume& v) {
    Volume out(v.geometry(), v.type());
    out.name = v.name;
    out.value_unit = v.value_unit;
    out.space = v.space;
    out.value_slope = v.value_slope;
    out.value_intercept = v.value_intercept;
    out.metadata = v.metadata;
    return out;
}

template <class T>
T to_native(double x) {
    if constexpr (std::is_floating_point_v<T>) {
        return T(x);
    } else {
        if (std::isnan(x)) return T(0);
        const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
        return T(std::clamp(std::round(x), lo, hi));
    }
}

int clamp_index(int i, int n) { return std::clamp(i, 0, n - 1); }

template <class T>
void median_typed(const Volume& in, Volume& out, int r) {
    const Vec3i d = in.dims();
    const T* src = in.data<T>();
    T* dst = out.data<T>();
    tbb::parallel_for(0, d.z, [&](int k) {
        std::vector<T> window;
        window.reserve(size_t(2 * r + 1) * (2 * r + 1) * (2 * r + 1));
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                window.clear();
                for (int dk = -r; dk <= r; ++dk)
                    for (int dj = -r; dj <= r; ++dj)
                        for (int di = -r; di <= r; ++di) {
                            const T v = src[in.index(clamp_index(i + di, d.x), clamp_index(j + dj, d.y),
                                                     clamp_index(k + dk, d.z))];
                            if constexpr (std::is_floating_point_v<T>)
                                if (std::isnan(v)) continue;
                            window.push_back(v);
                        }
                if (window.empty()) {  // only NaN around: nothing to take a median of
                    dst[in.index(i, j, k)] = std::numeric_limits<T>::quiet_NaN();
                    continue;
                }
                // The lower median when NaNs made the count even; the exact middle otherwise.
                auto mid = window.begin() + (window.size() - 1) / 2;
                std::nth_element(window.begin(), mid, window.end());
                dst[in.index(i, j, k)] = *mid;
            }
    });
}

// One separable pass along `axis` of a float field, clamp-to-edge. Each output voxel sums its
// taps in a fixed order in double.
void convolve_axis(const std::vector<float>& src, std::vector<float>& dst, const Vec3i& d, int axis,
                   const std::vector<double>& w) {
    const int R = int(w.size() / 2);
    const size_t sx = 1, sy = size_t(d.x), sz = size_t(d.x) * size_t(d.y);
    const size_t stride = axis == 0 ? sx : axis == 1 ? sy : sz;
    const int n = axis == 0 ? d.x : axis == 1 ? d.y : d.z;
    tbb::parallel_for(0, d.z, [&](int k) {
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const int c = axis == 0 ? i : axis == 1 ? j : k;
                const size_t base = size_t(k) * sz + size_t(j) * sy + size_t(i) - size_t(c) * stride;
                double sum = 0.0;
                for (int t = -R; t <= R; ++t) sum += w[size_t(t + R)] * double(src[base + size_t(clamp_index(c + t, n)) * stride]);
                dst[size_t(k) * sz + size_t(j) * sy + size_t(i)] = float(sum);
            }
    });
}

template <class T>
void gaussian_typed(const Volume& in, Volume& out, const std::vector<double>& w) {
    const size_t n = size_t(in.voxel_count());
    const T* src = in.data<T>();
    std::vector<float> a(n), b(n);
    // Every supported type's values fit a float's range; u32/i32 above 2^24 lose low bits in
    // the intermediate, well below what a blur changes.
    for (size_t i = 0; i < n; ++i) a[i] = float(src[i]);
    convolve_axis(a, b, in.dims(), 0, w);
    convolve_axis(b, a, in.dims(), 1, w);
    convolve_axis(a, b, in.dims(), 2, w);
    T* dst = out.data<T>();
    tbb::parallel_for(size_t(0), n, [&](size_t i) { dst[i] = to_native<T>(double(b[i])); });
}

}  // namespace

std::vector<double> gaussian_weights(double sigma) {
    if (!(sigma >= 0.1 && sigma <= 16.0))
        throw Error("gaussian filter: sigma must be in [0.1, 16] voxels, got " + std::to_string(sigma));
    const int R = std::max(1, int(std::floor(3.0 * sigma)));
    std::vector<double> w(size_t(2 * R + 1));
    double total = 0.0;
    for (int t = -R; t <= R; ++t) total += w[size_t(t + R)] = std::exp(-0.5 * double(t * t) / (sigma * sigma));
    for (double& x : w) x /= total;
    return w;
}

Volume median_filter(const Volume& volume, int radius) {
    if (radius != 1 && radius != 2)
        throw Error("median filter: radius must be 1 (3x3x3) or 2 (5x5x5), got " + std::to_string(radius));
    Volume out = like(volume);
    visit_voxel_type(volume.type(), [&](auto tag) { median_typed<decltype(tag)>(volume, out, radius); });
    out.update_range();
    return out;
}

Volume gaussian_filter(const Volume& volume, double sigma) {
    const std::vector<double> w = gaussian_weights(sigma);
    Volume out = like(volume);
    visit_voxel_type(volume.type(), [&](auto tag) { gaussian_typed<decltype(tag)>(volume, out, w); });
    out.update_range();
    return out;
}

Volume apply_filters(const Volume& volume, const std::vector<FilterDesc>& filters) {
    if (filters.empty()) return volume;
    Volume current;
    for (size_t i = 0; i < filters.size(); ++i) {
        const Volume& src = i == 0 ? volume : current;
        const FilterDesc& f = filters[i];
        current = f.kind == FilterDesc::Kind::median ? median_filter(src, f.radius) : gaussian_filter(src, f.sigma);
    }
    return current;
}

}  // namespace voxray
