// Felzenszwalb-Huttenlocher exact EDT: see the header.
#include "voxray/volume/distance_transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace voxray {

void distance_transform_1d(const double* f, int n, double w, double* d, int* v, double* z, int* arg) {
    const double inf = std::numeric_limits<double>::infinity();
    const double w2 = w * w;
    int k = -1;
    for (int q = 0; q < n; ++q) {
        if (!(f[q] < inf)) continue;  // no parabola from a voxel at infinite distance
        const double fq = f[q] + w2 * double(q) * double(q);
        double s = -inf;
        while (k >= 0) {
            const int p = v[k];
            s = (fq - (f[p] + w2 * double(p) * double(p))) / (2.0 * w2 * double(q - p));
            if (s > z[k]) break;
            --k;
        }
        ++k;
        v[k] = q;
        z[k] = k == 0 ? -inf : s;
        z[k + 1] = inf;
    }
    if (k < 0) {
        for (int q = 0; q < n; ++q) d[q] = inf;
        if (arg)
            for (int q = 0; q < n; ++q) arg[q] = -1;
        return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
        while (z[j + 1] < double(q)) ++j;
        const double dq = w * double(q - v[j]);
        d[q] = dq * dq + f[v[j]];
        if (arg) arg[q] = v[j];
    }
}

std::vector<uint32_t> euclidean_feature_transform(std::vector<uint32_t> payload, const Vec3i& dims, const Vec3d& spacing) {
    const size_t nx = size_t(dims.x), ny = size_t(dims.y), nz = size_t(dims.z);
    const double inf = std::numeric_limits<double>::infinity();
    // Squared distances so far in float: a grid's distances span at most a few thousand
    // voxels, where float keeps far more than the voxel's precision; the envelope itself is
    // computed in double per line.
    std::vector<float> g(payload.size());
    for (size_t i = 0; i < g.size(); ++i) g[i] = payload[i] != kNoFeature ? 0.f : float(inf);
    const size_t n_max = size_t(std::max({dims.x, dims.y, dims.z}));
    auto pass = [&](int n, size_t count_a, size_t count_b, auto&& index, double w) {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, count_b), [&](const tbb::blocked_range<size_t>& r) {
            std::vector<double> f(n_max), d(n_max), z(n_max + 1);
            std::vector<int> v(n_max), arg(n_max);
            std::vector<uint32_t> line(n_max);
            for (size_t b = r.begin(); b != r.end(); ++b)
                for (size_t a = 0; a < count_a; ++a) {
                    for (int q = 0; q < n; ++q) {
                        const size_t at = index(a, b, size_t(q));
                        f[size_t(q)] = double(g[at]);
                        line[size_t(q)] = payload[at];
                    }
                    distance_transform_1d(f.data(), n, w, d.data(), v.data(), z.data(), arg.data());
                    for (int q = 0; q < n; ++q) {
                        const size_t at = index(a, b, size_t(q));
                        g[at] = float(d[size_t(q)]);
                        payload[at] = arg[size_t(q)] < 0 ? kNoFeature : line[size_t(arg[size_t(q)])];
                    }
                }
        });
    };
    pass(dims.x, ny, nz, [&](size_t y, size_t zz, size_t x) { return (zz * ny + y) * nx + x; }, spacing.x);
    pass(dims.y, nx, nz, [&](size_t x, size_t zz, size_t y) { return (zz * ny + y) * nx + x; }, spacing.y);
    pass(dims.z, nx, ny, [&](size_t x, size_t y, size_t zz) { return (zz * ny + y) * nx + x; }, spacing.z);
    return payload;
}

std::vector<float> euclidean_distance_transform(const std::vector<uint8_t>& feature, const Vec3i& dims, const Vec3d& spacing) {
    const size_t nx = size_t(dims.x), ny = size_t(dims.y), nz = size_t(dims.z);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> g(feature.size());
    for (size_t i = 0; i < g.size(); ++i) g[i] = feature[i] ? 0.0 : inf;
    const size_t n_max = size_t(std::max({dims.x, dims.y, dims.z}));
    std::vector<double> f(n_max), d(n_max), z(n_max + 1);
    std::vector<int> v(n_max);
    auto pass = [&](int n, size_t count_a, size_t count_b, auto&& index, double w) {
        for (size_t b = 0; b < count_b; ++b)
            for (size_t a = 0; a < count_a; ++a) {
                for (int q = 0; q < n; ++q) f[size_t(q)] = g[index(a, b, size_t(q))];
                distance_transform_1d(f.data(), n, w, d.data(), v.data(), z.data());
                for (int q = 0; q < n; ++q) g[index(a, b, size_t(q))] = d[size_t(q)];
            }
    };
    pass(dims.x, ny, nz, [&](size_t y, size_t zz, size_t x) { return (zz * ny + y) * nx + x; }, spacing.x);
    pass(dims.y, nx, nz, [&](size_t x, size_t zz, size_t y) { return (zz * ny + y) * nx + x; }, spacing.y);
    pass(dims.z, nx, ny, [&](size_t x, size_t y, size_t zz) { return (zz * ny + y) * nx + x; }, spacing.z);
    std::vector<float> out(g.size());
    for (size_t i = 0; i < g.size(); ++i) out[i] = float(std::sqrt(g[i]));
    return out;
}

}  // namespace voxray
