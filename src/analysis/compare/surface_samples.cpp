#include "voxray/analysis/compare/surface_samples.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "voxray/core/rng.h"

namespace voxray {

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double per_mm2, uint64_t seed) {
    // Pass 1 (serial, cheap): each triangle's area, point count and where its points go.
    const size_t nt = mesh.triangles.size();
    std::vector<double> area(nt);
    std::vector<uint64_t> first(nt + 1, 0);
    std::vector<bool> vertex_used(mesh.positions.size(), false);
    std::vector<uint32_t> vertex_triangle(mesh.positions.size(), 0);
    for (uint32_t t = 0; t < nt; ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        area[t] = 0.5 * glm::length(glm::cross(b - a, c - a));
        const bool used = area[t] > 0.0;
        // At least one point per triangle, so every triangle's area is stood for by points on it.
        const uint64_t n = used ? std::max<uint64_t>(1, uint64_t(std::llround(area[t] * std::max(0.0, per_mm2)))) : 0;
        first[t + 1] = first[t] + n;
        if (!used) continue;
        for (uint32_t v : {tri.x, tri.y, tri.z}) vertex_used[v] = true, vertex_triangle[v] = t;
    }
    std::vector<SurfaceSample> out;
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (vertex_used[v]) out.push_back(SurfaceSample{Vec3d(mesh.positions[v]), 0.0, vertex_triangle[v], int64_t(v)});
    const size_t base = out.size();
    out.resize(base + first[nt]);
    // Pass 2 (parallel): the face points, uniform in the unit square folded into the triangle
    // (uniform by area), one random stream per triangle so the result is the same at any
    // thread count.
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, uint32_t(nt), 4096), [&](const tbb::blocked_range<uint32_t>& r) {
        for (uint32_t t = r.begin(); t != r.end(); ++t) {
            const uint64_t n = first[t + 1] - first[t];
            if (n == 0) continue;
            const Triangle& tri = mesh.triangles[t];
            const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
            const double share = area[t] / double(n);
            Rng rng(seed, t, 0);
            for (uint64_t s = 0; s < n; ++s) {
                double u = rng.uniform(), v = rng.uniform();
                if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
                out[base + first[t] + s] = SurfaceSample{a + u * (b - a) + v * (c - a), share, t, -1};
            }
        }
    });
    return out;
}

}  // namespace voxray
