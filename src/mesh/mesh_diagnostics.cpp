// Mesh diagnostics. Welding: points are hashed into cells of the tolerance's size and compared
// with the 27 cells around them, then joined with union-find (so chains of close points become
// one vertex). Edges are sorted (min, max) keys with a direction bit, which gives boundary,
// non-manifold and misoriented edges in one pass without a hash map per edge.
#include "voxray/mesh/mesh_diagnostics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "voxray/core/error.h"
#include "voxray/core/union_find.h"

namespace voxray {
namespace {

bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct CellKey {
    int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};
struct CellHash {
    size_t operator()(const CellKey& k) const {
        uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= uint64_t(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return size_t(h);
    }
};

int64_t cell_of(double v, double cell) {
    double c = std::floor(v / cell);
    return int64_t(std::clamp(c, -4.0e18, 4.0e18));
}

// Welded vertex id (compact, 0..n-1) per input position.
std::vector<uint32_t> weld(const TriangleMesh& mesh, double tol) {
    const size_t n = mesh.positions.size();
    UnionFind uf(n);
    if (tol > 0) {
        std::vector<CellKey> key(n);
        std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> cells;
        cells.reserve(n);
        for (size_t i = 0; i < n; ++i) {
            const Vec3f& p = mesh.positions[i];
            if (!finite(p)) continue;
            key[i] = {cell_of(p.x, tol), cell_of(p.y, tol), cell_of(p.z, tol)};
            cells[key[i]].push_back(uint32_t(i));
        }
        const double tol2 = tol * tol;
        for (size_t i = 0; i < n; ++i) {
            const Vec3f& p = mesh.positions[i];
            if (!finite(p)) continue;
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        auto it = cells.find({key[i].x + dx, key[i].y + dy, key[i].z + dz});
                        if (it == cells.end()) continue;
                        for (uint32_t j : it->second) {
                            if (j <= i) continue;
                            const Vec3d d = Vec3d(mesh.positions[j]) - Vec3d(p);
                            if (glm::dot(d, d) <= tol2) uf.unite(uint32_t(i), j);
                        }
                    }
        }
    }
    std::vector<uint32_t> id(n);
    std::vector<uint32_t> compact(n, UINT32_MAX);
    uint32_t next = 0;
    for (size_t i = 0; i < n; ++i) {
        uint32_t r = uf.find(uint32_t(i));
        if (compact[r] == UINT32_MAX) compact[r] = next++;
        id[i] = compact[r];
    }
    return id;
}

std::string count_str(size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string mm(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

}  // namespace

float default_weld_tolerance(const TriangleMesh& mesh) {
    Bounds3f b;
    for (const Vec3f& p : mesh.positions)
        if (finite(p)) b.expand(p);
    if (b.empty()) return 0.0f;
    const double diag = glm::length(Vec3d(b.hi) - Vec3d(b.lo));
    return std::isfinite(diag) ? float(1e-5 * diag) : 0.0f;
}

MeshDiagnostics diagnose_mesh(const TriangleMesh& mesh, float weld_tolerance_mm) {
    MeshDiagnostics d;
    d.triangles = mesh.triangles.size();
    d.input_vertices = mesh.positions.size();
    d.weld_tolerance_default = !(weld_tolerance_mm > 0);
    d.weld_tolerance_mm = d.weld_tolerance_default ? default_weld_tolerance(mesh) : weld_tolerance_mm;
    for (const Vec3f& p : mesh.positions) {
        if (finite(p))
            d.bounds.expand(p);
        else
            ++d.non_finite_vertices;
    }
    const double tol = d.weld_tolerance_mm;
    const std::vector<uint32_t> id = weld(mesh, tol);
    const size_t nv = mesh.positions.size();
    for (const Triangle& t : mesh.triangles)
        for (int c = 0; c < 3; ++c)
            if (t[c] >= nv) throw Error(mesh.name + ": triangle refers to vertex " + std::to_string(t[c]) + " of " + std::to_string(nv));

    // Used vertices, before and after welding.
    std::vector<uint8_t> used(nv, 0);
    for (const Triangle& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
    std::vector<uint8_t> welded_used(nv, 0);
    size_t used_inputs = 0;
    for (size_t i = 0; i < nv; ++i) {
        if (!used[i]) {
            ++d.unused_vertices;
            continue;
        }
        ++used_inputs;
        if (!welded_used[id[i]]) {
            welded_used[id[i]] = 1;
            ++d.welded_vertices;
        }
    }

    // Triangles: degenerate, area, volume, duplicates; and the directed edges of the good ones.
    const Vec3d centre = d.bounds.empty() ? Vec3d(0) : 0.5 * (Vec3d(d.bounds.lo) + Vec3d(d.bounds.hi));
    // (min << 32 | max, 0 when the triangle runs min -> max, else 1)
    std::vector<std::pair<uint64_t, uint8_t>> edge_keys;
    edge_keys.reserve(mesh.triangles.size() * 3);
    std::vector<std::array<uint32_t, 3>> sorted_corners;
    sorted_corners.reserve(mesh.triangles.size());
    UnionFind parts(nv);
    double volume6 = 0;
    for (const Triangle& t : mesh.triangles) {
        const uint32_t w[3] = {id[t[0]], id[t[1]], id[t[2]]};
        parts.unite(w[0], w[1]);
        parts.unite(w[1], w[2]);
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
            ++d.index_degenerate_triangles;
            continue;
        }
        const Vec3d a = Vec3d(mesh.positions[t[0]]) - centre, b = Vec3d(mesh.positions[t[1]]) - centre,
                    c = Vec3d(mesh.positions[t[2]]) - centre;
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        if (std::isfinite(area)) {
            d.area_mm2 += area;
            volume6 += glm::dot(a, glm::cross(b, c));
            if (area <= 0.5 * longest * tol) ++d.zero_area_triangles;
        }
        std::array<uint32_t, 3> s = {w[0], w[1], w[2]};
        std::sort(s.begin(), s.end());
        sorted_corners.push_back(s);
        for (int e = 0; e < 3; ++e) {
            const uint32_t u = w[e], v = w[(e + 1) % 3];
            const uint64_t lo = std::min(u, v), hi = std::max(u, v);
            edge_keys.push_back({(lo << 32) | hi, uint8_t(u < v ? 0 : 1)});
        }
    }
    d.signed_volume_mm3 = volume6 / 6.0;

    std::sort(sorted_corners.begin(), sorted_corners.end());
    for (size_t i = 1; i < sorted_corners.size(); ++i)
        if (sorted_corners[i] == sorted_corners[i - 1]) ++d.duplicate_triangles;

    std::sort(edge_keys.begin(), edge_keys.end());
    UnionFind loops(nv);
    std::vector<uint8_t> on_boundary(nv, 0);
    for (size_t i = 0; i < edge_keys.size();) {
        size_t j = i;
        size_t forward = 0;
        while (j < edge_keys.size() && edge_keys[j].first == edge_keys[i].first) {
            forward += edge_keys[j].second == 0;
            ++j;
        }
        const size_t uses = j - i, backward = uses - forward;
        ++d.edges;
        if (uses == 1) {
            ++d.boundary_edges;
            const uint32_t lo = uint32_t(edge_keys[i].first >> 32), hi = uint32_t(edge_keys[i].first & 0xFFFFFFFFu);
            loops.unite(lo, hi);
            on_boundary[lo] = on_boundary[hi] = 1;
        } else if (uses > 2) {
            ++d.non_manifold_edges;
        }
        // A directed edge two triangles share: their normals disagree across it.
        d.misoriented_edges += size_t(forward >= 2) + size_t(backward >= 2);
        i = j;
    }
    std::vector<uint8_t> root_seen(nv, 0);
    for (size_t v = 0; v < nv; ++v)
        if (on_boundary[v] && !root_seen[loops.find(uint32_t(v))]) {
            root_seen[loops.find(uint32_t(v))] = 1;
            ++d.holes;
        }
    std::fill(root_seen.begin(), root_seen.end(), 0);
    for (size_t v = 0; v < nv; ++v)
        if (welded_used[v] && !root_seen[parts.find(uint32_t(v))]) {
            root_seen[parts.find(uint32_t(v))] = 1;
            ++d.components;
        }
    d.closed = d.triangles > 0 && d.boundary_edges == 0 && d.non_manifold_edges == 0 &&
               d.index_degenerate_triangles < d.triangles;

    // Problems, most serious first.
    auto& p = d.problems;
    const std::string at_tol = " (weld tolerance " + mm(tol) + " mm)";
    if (d.triangles == 0) p.push_back("the mesh has no triangles");
    if (d.non_finite_vertices)
        p.push_back(count_str(d.non_finite_vertices, "vertex has", "vertices have") + " NaN or infinite coordinates");
    if (d.boundary_edges)
        p.push_back(count_str(d.boundary_edges, "boundary edge", "boundary edges") + " in " +
                    count_str(d.holes, "hole", "holes") + ": the mesh is open");
    if (d.non_manifold_edges)
        p.push_back(count_str(d.non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                    " (shared by more than two triangles)");
    if (d.misoriented_edges)
        p.push_back(count_str(d.misoriented_edges, "misoriented edge", "misoriented edges") +
                    " (two triangles run along it in the same direction: their normals disagree)");
    if (d.duplicate_triangles)
        p.push_back(count_str(d.duplicate_triangles, "duplicate triangle", "duplicate triangles") +
                    " (same corners as another, either orientation)");
    if (d.index_degenerate_triangles)
        p.push_back(count_str(d.index_degenerate_triangles, "triangle has", "triangles have") +
                    " two corners welded into one" + at_tol);
    if (d.zero_area_triangles)
        p.push_back(count_str(d.zero_area_triangles, "zero-area triangle", "zero-area triangles") +
                    " (height over the longest edge <= " + mm(tol) + " mm)");
    if (d.closed && d.misoriented_edges == 0 && d.signed_volume_mm3 < 0)
        p.push_back("the mesh is inside out: its signed volume is negative (normals point inwards)");
    if (used_inputs > d.welded_vertices)
        p.push_back(count_str(used_inputs - d.welded_vertices, "vertex was", "vertices were") +
                    " welded to a neighbour closer than " + mm(tol) + " mm: the file's triangles do not share them exactly");
    if (d.unused_vertices) p.push_back(count_str(d.unused_vertices, "vertex is", "vertices are") + " used by no triangle");
    if (d.components > 1) p.push_back(std::to_string(d.components) + " separate connected components");
    return d;
}

}  // namespace voxray
