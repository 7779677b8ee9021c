// Thin regions (thickness_regions.h): triangles with a thin point, joined through shared vertices.
#include "voxray/analysis/thickness/thickness_regions.h"

#include <algorithm>
#include <cmath>

#include "voxray/core/error.h"
#include "voxray/core/union_find.h"

namespace voxray {

std::vector<ThinRegion> thin_regions(const TriangleMesh& mesh, const std::vector<ThicknessPoint>& points,
                                     const std::vector<double>& thickness, double min_wall_mm, size_t max_regions,
                                     size_t* total) {
    if (points.size() != thickness.size()) throw Error("thin_regions: one thickness per point is needed");
    const size_t nt = mesh.triangles.size(), nv = mesh.positions.size();
    auto thin = [&](size_t i) { return std::isfinite(thickness[i]) && thickness[i] < min_wall_mm; };
    // A thin vertex makes every triangle around it thin, a thin face point its own triangle.
    std::vector<uint8_t> thin_vertex(nv, 0), thin_triangle(nt, 0);
    for (size_t i = 0; i < points.size(); ++i) {
        if (!thin(i)) continue;
        if (points[i].vertex >= 0) thin_vertex[size_t(points[i].vertex)] = 1;
        else if (points[i].triangle < nt) thin_triangle[points[i].triangle] = 1;
    }
    UnionFind uf(nv);
    for (size_t t = 0; t < nt; ++t) {
        const Triangle& tri = mesh.triangles[t];
        if (thin_vertex[tri.x] || thin_vertex[tri.y] || thin_vertex[tri.z]) thin_triangle[t] = 1;
        if (!thin_triangle[t]) continue;
        uf.unite(tri.x, tri.y);
        uf.unite(tri.x, tri.z);
    }
    std::vector<int64_t> region_of(nv, -1);
    std::vector<ThinRegion> regions;
    std::vector<Vec3d> weighted;
    auto region = [&](uint32_t vertex) -> size_t {
        const uint32_t root = uf.find(vertex);
        if (region_of[root] < 0) {
            region_of[root] = int64_t(regions.size());
            ThinRegion g;
            g.min_mm = INFINITY;
            regions.push_back(g);
            weighted.emplace_back(0.0);
        }
        return size_t(region_of[root]);
    };
    for (size_t t = 0; t < nt; ++t)
        if (thin_triangle[t]) ++regions[region(mesh.triangles[t].x)].triangles;
    for (size_t i = 0; i < points.size(); ++i) {
        if (!thin(i)) continue;
        const ThicknessPoint& p = points[i];
        const uint32_t v = p.vertex >= 0 ? uint32_t(p.vertex) : mesh.triangles[p.triangle].x;
        const size_t k = region(v);
        ThinRegion& g = regions[k];
        ++g.points;
        g.area_mm2 += p.weight_mm2;
        weighted[k] += p.weight_mm2 * p.point;
        if (thickness[i] < g.min_mm) g.min_mm = thickness[i], g.min_at = p.point;
    }
    for (size_t i = 0; i < regions.size(); ++i)
        regions[i].centre = regions[i].area_mm2 > 0 ? weighted[i] / regions[i].area_mm2 : regions[i].min_at;
    std::sort(regions.begin(), regions.end(), [](const ThinRegion& a, const ThinRegion& b) {
        return a.area_mm2 != b.area_mm2 ? a.area_mm2 > b.area_mm2 : a.min_mm < b.min_mm;
    });
    if (total) *total = regions.size();
    if (regions.size() > max_regions) regions.resize(max_regions);
    return regions;
}

}  // namespace voxray
