#include "voxray/analysis/compare/regions.h"

#include <algorithm>
#include <cmath>

#include "voxray/core/error.h"
#include "voxray/core/union_find.h"

namespace voxray {

std::vector<DeviationRegion> deviation_regions(const TriangleMesh& mesh, const std::vector<float>& dev,
                                               double tolerance_mm, size_t max_regions) {
    if (dev.size() != mesh.positions.size()) throw Error("deviation_regions: one deviation per vertex is needed");
    // side[t]: +1 excess, -1 missing, 0 within tolerance or no data.
    std::vector<int8_t> side(mesh.triangles.size(), 0);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const float a = dev[tri.x], b = dev[tri.y], c = dev[tri.z];
        if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) continue;
        const double mean = (double(a) + b + c) / 3.0;
        side[t] = mean > tolerance_mm ? 1 : (mean < -tolerance_mm ? -1 : 0);
    }
    // Vertices are united through out-of-tolerance triangles, separately per side: a vertex
    // index offset by the vertex count stands for the missing side.
    const size_t nv = mesh.positions.size();
    UnionFind uf(2 * nv);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!side[t]) continue;
        const uint32_t off = side[t] > 0 ? 0u : uint32_t(nv);
        const Triangle& tri = mesh.triangles[t];
        uf.unite(tri.x + off, tri.y + off);
        uf.unite(tri.x + off, tri.z + off);
    }
    std::vector<int64_t> region_of(2 * nv, -1);
    std::vector<DeviationRegion> regions;
    std::vector<Vec3d> weighted;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!side[t]) continue;
        const Triangle& tri = mesh.triangles[t];
        const uint32_t off = side[t] > 0 ? 0u : uint32_t(nv);
        const uint32_t root = uf.find(tri.x + off);
        if (region_of[root] < 0) {
            region_of[root] = int64_t(regions.size());
            regions.push_back(DeviationRegion{side[t] > 0});
            weighted.emplace_back(0.0);
        }
        DeviationRegion& r = regions[size_t(region_of[root])];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        r.area_mm2 += area;
        weighted[size_t(region_of[root])] += area * (a + b + c) / 3.0;
        ++r.triangles;
        for (uint32_t v : {tri.x, tri.y, tri.z})
            if (std::abs(dev[v]) > std::abs(r.extreme_mm)) r.extreme_mm = dev[v], r.extreme_at = Vec3d(mesh.positions[v]);
    }
    for (size_t i = 0; i < regions.size(); ++i)
        regions[i].centre = regions[i].area_mm2 > 0 ? weighted[i] / regions[i].area_mm2 : regions[i].extreme_at;
    std::sort(regions.begin(), regions.end(), [](const DeviationRegion& x, const DeviationRegion& y) { return x.area_mm2 > y.area_mm2; });
    if (regions.size() > max_regions) regions.resize(max_regions);
    return regions;
}

}  // namespace voxray
