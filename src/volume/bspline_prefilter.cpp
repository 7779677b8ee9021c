#include "voxray/volume/bspline_prefilter.h"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace voxray {

namespace {

constexpr double k_pole = -0.26794919243112270;  // sqrt(3) - 2
constexpr double k_gain = 6.0;                   // (1 - z)(1 - 1/z)

// c+[0] for the mirror extension: the sum truncated where |z|^n drops below float precision.
double initial_causal(const std::vector<double>& c) {
    const int n = int(c.size());
    const int horizon = int(std::ceil(std::log(1e-9) / std::log(std::abs(k_pole))));
    if (horizon < n) {
        double zn = k_pole, sum = c[0];
        for (int i = 1; i < horizon; ++i) { sum += zn * c[size_t(i)]; zn *= k_pole; }
        return sum;
    }
    // Short lines: the exact sum over the mirrored period.
    double zn = k_pole, iz = 1.0 / k_pole, z2n = std::pow(k_pole, double(n - 1));
    double sum = c[0] + z2n * c[size_t(n - 1)];
    z2n *= z2n * iz;
    for (int i = 1; i < n - 1; ++i) {
        sum += (zn + z2n) * c[size_t(i)];
        zn *= k_pole;
        z2n *= iz;
    }
    return sum / (1.0 - zn * zn);
}

}  // namespace

void bspline_prefilter_line(float* line, int n, ptrdiff_t stride) {
    if (n < 2) return;  // a single sample is its own coefficient
    std::vector<double> c(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) c[size_t(i)] = k_gain * double(line[i * stride]);
    c[0] = initial_causal(c);
    for (int i = 1; i < n; ++i) c[size_t(i)] += k_pole * c[size_t(i - 1)];
    c[size_t(n - 1)] = (k_pole / (k_pole * k_pole - 1.0)) * (k_pole * c[size_t(n - 2)] + c[size_t(n - 1)]);
    for (int i = n - 2; i >= 0; --i) c[size_t(i)] = k_pole * (c[size_t(i + 1)] - c[size_t(i)]);
    for (int i = 0; i < n; ++i) line[i * stride] = float(c[size_t(i)]);
}

std::vector<float> bspline_coefficients(const Volume& volume) {
    const Vec3i d = volume.dims();
    std::vector<float> c(size_t(volume.voxel_count()));
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* src = volume.data<T>();
        for (size_t i = 0; i < c.size(); ++i) c[i] = float(src[i]);
    });
    const ptrdiff_t sy = d.x, sz = ptrdiff_t(d.x) * d.y;
    // Separable: x lines, then y, then z; lines of one pass are independent.
    tbb::parallel_for(0, d.z, [&](int k) {
        for (int j = 0; j < d.y; ++j) bspline_prefilter_line(&c[size_t(k * sz + j * sy)], d.x, 1);
        for (int i = 0; i < d.x; ++i) bspline_prefilter_line(&c[size_t(k * sz + i)], d.y, sy);
    });
    tbb::parallel_for(0, d.y, [&](int j) {
        for (int i = 0; i < d.x; ++i) bspline_prefilter_line(&c[size_t(j * sy + i)], d.z, sz);
    });
    return c;
}

}  // namespace voxray
