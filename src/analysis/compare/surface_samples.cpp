#include "voxray/analysis/compare/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "voxray/core/rng.h"

namespace voxray {

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double per_mm2, uint64_t seed) {
    // Pass 1 (parallel): each triangle's area and point count.
    const size_t nt = mesh.triangles.size();
    const double density = std::max(0.0, per_mm2);
    std::vector<double> area(nt);
    std::vector<uint64_t> first(nt + 1, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nt, 8192), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t t = r.begin(); t != r.end(); ++t) {
            const Triangle& tri = mesh.triangles[t];
            const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
            area[t] = 0.5 * glm::length(glm::cross(b - a, c - a));
            // At least one point per triangle, so every triangle's area is stood for by points on it.
            first[t + 1] = area[t] > 0.0 ? std::max<uint64_t>(1, uint64_t(std::llround(area[t] * density))) : 0;
        }
    });
    for (size_t t = 0; t < nt; ++t) first[t + 1] += first[t];
    // The vertices of non-degenerate triangles, each with the last such triangle that uses it.
    constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> vertex_triangle(mesh.positions.size(), kUnused);
    for (uint32_t t = 0; t < nt; ++t)
        if (area[t] > 0.0)
            for (uint32_t v : {mesh.triangles[t].x, mesh.triangles[t].y, mesh.triangles[t].z}) vertex_triangle[v] = t;
    size_t vertices = 0;
    for (uint32_t t : vertex_triangle) vertices += t != kUnused;
    // One allocation of the exact size (a million-triangle mesh makes ~80 MB of samples: growing
    // it by push_back copied it twice over).
    std::vector<SurfaceSample> out(vertices + first[nt]);
    for (size_t v = 0, i = 0; v < vertex_triangle.size(); ++v)
        if (vertex_triangle[v] != kUnused) out[i++] = SurfaceSample{Vec3d(mesh.positions[v]), 0.0, vertex_triangle[v], int64_t(v)};
    // Pass 2 (parallel): the face points, uniform in the unit square folded into the triangle
    // (uniform by area), one random stream per triangle so the result is the same at any
    // thread count.
    SurfaceSample* faces = out.data() + vertices;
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
                faces[first[t] + s] = SurfaceSample{a + u * (b - a) + v * (c - a), share, t, -1};
            }
        }
    });
    return out;
}

}  // namespace voxray
