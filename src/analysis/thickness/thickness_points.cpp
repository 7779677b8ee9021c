// The measurement points of a thickness analysis (thickness_points.h): vertices with their
// pseudo-normals, then area-uniform face points, each moved onto the CT's field when there is one.
#include "voxray/analysis/thickness/thickness_points.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "voxray/analysis/iso_field.h"
#include "voxray/core/rng.h"

namespace voxray {

namespace {

Vec3d triangle_normal(const TriangleMesh& m, const Triangle& t) {
    const Vec3d a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
    const Vec3d n = glm::cross(b - a, c - a);
    const double l = glm::length(n);
    return l > 0 ? n / l : Vec3d(0.0);
}

// Onto the field's iso-surface with its outward normal; false when the point cannot be
// measured there (outside the grid, no convergence, no gradient).
bool onto_field(const IsoField& field, ThicknessPoint& p) {
    if (!field.inside_grid(p.point)) return false;
    const double h = field.geometry().min_spacing();
    if (auto on = field.project(p.point, h)) p.point = *on;
    if (!field.inside_grid(p.point)) return false;
    const Vec3d g = field.gradient(p.point);
    const double gl = glm::length(g);
    if (!(gl > 0)) return false;
    p.normal = -g / gl;  // material is value > iso: outward is down the gradient
    return true;
}


// A mesh's vertex points. Where the triangles around a vertex meet smoothly (all within
// kSharpDeg of one another's mean) the vertex is measured once along its pseudo-normal. At a
// sharp vertex (a box's edge or corner, a wedge's apex) the pseudo-normal points between the
// walls, so its ray and ball say nothing about either: the vertex is measured once per group of
// its triangles, along the group's normal, a hair inside the group's largest triangle (1e-3 of
// the way to its centroid, clear of the edge's grazing hits); the vertex's value is then the
// smallest (summarise, in thickness.cpp).
constexpr double kSharpDeg = 30.0;

std::vector<ThicknessPoint> vertex_points(const TriangleMesh& mesh, const std::vector<Vec3d>& vn,
                                          const std::vector<uint32_t>& vertex_triangle) {
    const size_t nv = mesh.positions.size();
    std::vector<uint32_t> start(nv + 1, 0);
    for (const Triangle& t : mesh.triangles)
        for (uint32_t v : {t.x, t.y, t.z}) ++start[v + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<uint32_t> incident(start[nv]), fill(start.begin(), start.end() - 1);
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (uint32_t v : {mesh.triangles[t].x, mesh.triangles[t].y, mesh.triangles[t].z}) incident[fill[v]++] = t;
    const double cos_sharp = std::cos(kSharpDeg * M_PI / 180.0);
    std::vector<ThicknessPoint> out;
    out.reserve(nv);
    struct Group {
        Vec3d normal_sum{0.0};
        uint32_t largest = 0;
        double largest_area = -1;
    };
    std::vector<Group> groups;
    for (size_t v = 0; v < nv; ++v) {
        if (vertex_triangle[v] == UINT32_MAX || vn[v] == Vec3d(0.0)) continue;  // unused or degenerate only
        groups.clear();
        bool sharp = false;
        for (uint32_t k = start[v]; k < start[v + 1]; ++k) {
            const uint32_t t = incident[k];
            const Vec3d n = triangle_normal(mesh, mesh.triangles[t]);
            if (n == Vec3d(0.0)) continue;
            sharp = sharp || glm::dot(n, vn[v]) < cos_sharp;
            const Triangle& tri = mesh.triangles[t];
            const double area = 0.5 * glm::length(glm::cross(Vec3d(mesh.positions[tri.y] - mesh.positions[tri.x]),
                                                              Vec3d(mesh.positions[tri.z] - mesh.positions[tri.x])));
            Group* g = nullptr;
            for (Group& h : groups)
                if (glm::dot(glm::normalize(h.normal_sum), n) >= cos_sharp) g = &h;
            if (!g) g = &groups.emplace_back();
            g->normal_sum += area * n;
            if (area > g->largest_area) g->largest_area = area, g->largest = t;
        }
        const Vec3d p(mesh.positions[v]);
        if (!sharp || groups.size() < 2) {
            out.push_back(ThicknessPoint{p, vn[v], 0.0, vertex_triangle[v], int64_t(v)});
            continue;
        }
        for (const Group& g : groups) {
            const Triangle& tri = mesh.triangles[g.largest];
            const Vec3d centroid = (Vec3d(mesh.positions[tri.x]) + Vec3d(mesh.positions[tri.y]) + Vec3d(mesh.positions[tri.z])) / 3.0;
            out.push_back(ThicknessPoint{p + 1e-3 * (centroid - p), glm::normalize(g.normal_sum), 0.0, g.largest, int64_t(v)});
        }
    }
    return out;
}
}  // namespace

double surface_area(const TriangleMesh& mesh) {
    double a = 0;
    for (const Triangle& t : mesh.triangles) {
        const Vec3d p(mesh.positions[t.x]), q(mesh.positions[t.y]), r(mesh.positions[t.z]);
        a += 0.5 * glm::length(glm::cross(q - p, r - p));
    }
    return a;
}

std::vector<Vec3d> vertex_normals(const TriangleMesh& mesh) {
    std::vector<Vec3d> n(mesh.positions.size(), Vec3d(0.0));
    for (const Triangle& t : mesh.triangles) {
        const Vec3d fn = triangle_normal(mesh, t);
        if (fn == Vec3d(0.0)) continue;
        const uint32_t c[3] = {t.x, t.y, t.z};
        for (int k = 0; k < 3; ++k) {
            const Vec3d p(mesh.positions[c[k]]);
            const Vec3d e1 = Vec3d(mesh.positions[c[(k + 1) % 3]]) - p, e2 = Vec3d(mesh.positions[c[(k + 2) % 3]]) - p;
            const double l1 = glm::length(e1), l2 = glm::length(e2);
            if (!(l1 > 0 && l2 > 0)) continue;
            const double angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0));
            n[c[k]] += angle * fn;
        }
    }
    for (Vec3d& v : n) {
        const double l = glm::length(v);
        v = l > 0 ? v / l : Vec3d(0.0);
    }
    return n;
}

std::vector<ThicknessPoint> thickness_points(const TriangleMesh& mesh, double per_mm2, uint64_t seed, const IsoField* field) {
    const size_t nt = mesh.triangles.size();
    // Face point counts: floor(area * per_mm2 + u), an unbiased count for every triangle.
    std::vector<uint64_t> first(nt + 1, 0);
    std::vector<uint32_t> vertex_triangle(mesh.positions.size(), UINT32_MAX);
    for (uint32_t t = 0; t < nt; ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        uint64_t n = 0;
        if (area > 0) {
            for (uint32_t v : {tri.x, tri.y, tri.z}) vertex_triangle[v] = t;
            if (per_mm2 > 0) {
                Rng rng(seed, t, 1);
                n = uint64_t(std::floor(area * per_mm2 + double(rng.uniform())));
            }
        }
        first[t + 1] = first[t] + n;
    }
    const std::vector<Vec3d> vn = vertex_normals(mesh);
    std::vector<ThicknessPoint> vertices;
    if (field) {
        // A CT's iso-surface is smooth at the vertices: the field gives the normal (onto_field).
        for (size_t v = 0; v < mesh.positions.size(); ++v)
            if (vertex_triangle[v] != UINT32_MAX && vn[v] != Vec3d(0.0))
                vertices.push_back(ThicknessPoint{Vec3d(mesh.positions[v]), vn[v], 0.0, vertex_triangle[v], int64_t(v)});
    } else {
        vertices = vertex_points(mesh, vn, vertex_triangle);
    }
    std::vector<ThicknessPoint> faces(first[nt]);
    const double weight = per_mm2 > 0 ? 1.0 / per_mm2 : 0.0;
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, uint32_t(nt), 4096), [&](const tbb::blocked_range<uint32_t>& r) {
        for (uint32_t t = r.begin(); t != r.end(); ++t) {
            const uint64_t n = first[t + 1] - first[t];
            if (n == 0) continue;
            const Triangle& tri = mesh.triangles[t];
            const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
            const Vec3d fn = triangle_normal(mesh, tri);
            Rng rng(seed, t, 0);
            for (uint64_t s = 0; s < n; ++s) {
                double u = rng.uniform(), v = rng.uniform();
                if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
                faces[first[t] + s] = ThicknessPoint{a + u * (b - a) + v * (c - a), fn, weight, t, -1};
            }
        }
    });
    std::vector<ThicknessPoint> out;
    out.reserve(vertices.size() + faces.size());
    out.insert(out.end(), vertices.begin(), vertices.end());
    out.insert(out.end(), faces.begin(), faces.end());
    if (!field) return out;
    // Onto the field (parallel; the order is kept by compacting afterwards).
    std::vector<uint8_t> keep(out.size(), 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) keep[i] = onto_field(*field, out[i]) ? 1 : 0;
    });
    size_t w = 0;
    for (size_t i = 0; i < out.size(); ++i)
        if (keep[i]) out[w++] = out[i];
    out.resize(w);
    return out;
}

}  // namespace voxray
