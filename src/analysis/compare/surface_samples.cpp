#include "voxray/analysis/compare/surface_samples.h"

#include <cmath>

#include "voxray/core/rng.h"

namespace voxray {

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double per_mm2, uint64_t seed) {
    std::vector<double> vertex_weight(mesh.positions.size(), 0.0);
    std::vector<uint32_t> vertex_triangle(mesh.positions.size(), 0);
    std::vector<SurfaceSample> faces;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        if (!(area > 0.0)) continue;
        const int n = per_mm2 > 0 ? int(std::lround(area * per_mm2)) : 0;
        const double share = area / double(n + 1);
        for (uint32_t v : {tri.x, tri.y, tri.z}) vertex_weight[v] += share / 3.0, vertex_triangle[v] = t;
        // Uniform in the unit square, folded into the triangle: uniform by area.
        Rng rng(seed, t, 0);
        for (int s = 0; s < n; ++s) {
            double u = rng.uniform(), v = rng.uniform();
            if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
            faces.push_back(SurfaceSample{a + u * (b - a) + v * (c - a), share, t, -1});
        }
    }
    std::vector<SurfaceSample> out;
    out.reserve(mesh.positions.size() + faces.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (vertex_weight[v] > 0.0)
            out.push_back(SurfaceSample{Vec3d(mesh.positions[v]), vertex_weight[v], vertex_triangle[v], int64_t(v)});
    out.insert(out.end(), faces.begin(), faces.end());
    return out;
}

}  // namespace voxray
