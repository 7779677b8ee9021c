// Helpers for the CSG tests: tree builders and a brute-force mesh tracer that stands in for
// Embree (Möller–Trumbore over every triangle), so mesh operands are tested without a device.
#pragma once

#include <algorithm>
#include <vector>

#include "voxray/csg/csg_solid.h"
#include "voxray/mesh/triangle_mesh.h"

namespace voxray::csg_test {

inline CsgNode leaf(CsgPrimitive p, int line = 0) {
    CsgNode n;
    n.primitive = std::move(p);
    n.loc = SourceLoc{"test.toml", line, 1};
    return n;
}

inline CsgNode node(CsgOp op, std::vector<CsgNode> children, int line = 0) {
    CsgNode n;
    n.is_leaf = false;
    n.op = op;
    n.children = std::move(children);
    n.loc = SourceLoc{"test.toml", line, 1};
    return n;
}

inline CsgNode with_transform(CsgNode n, const Mat4d& world_from_object) {
    n.has_transform = true;
    n.world_from_object = world_from_object;
    return n;
}

inline CsgBox box(Vec3f lo, Vec3f hi) { return CsgBox{lo, hi}; }

inline Ray ray(Vec3f o, Vec3f d) { return Ray{o, glm::normalize(d)}; }

inline TriangleMesh cube_mesh(Vec3f lo, Vec3f hi) {
    TriangleMesh m;
    m.name = "cube";
    for (int i = 0; i < 8; ++i) m.positions.push_back(Vec3f(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z));
    // Counter-clockwise seen from outside.
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back(Triangle(q[0], q[1], q[2]));
        m.triangles.push_back(Triangle(q[0], q[2], q[3]));
    }
    return m;
}

// Every triangle hit along the whole line, in double; hits are paired into spans by the sign of
// dot(dir, normal) (negative: entering). Hits closer than 1e-9 with the same sign (an edge
// shared by two triangles) count once.
class BruteMeshTracer : public MeshSpanTracer {
public:
    std::vector<TriangleMesh> meshes;
    mutable int calls = 0;

    void spans(uint32_t mesh, const Ray& ray, float tmin, float tmax, SpanList& out) const override {
        ++calls;
        struct Hit { double t; Vec3d n; bool entering; };
        std::vector<Hit> hits;
        const TriangleMesh& m = meshes.at(mesh);
        const Vec3d o(ray.origin), d(ray.dir);
        for (const Triangle& tri : m.triangles) {
            const Vec3d a(m.positions[tri.x]), b(m.positions[tri.y]), c(m.positions[tri.z]);
            const Vec3d e1 = b - a, e2 = c - a;
            const Vec3d p = glm::cross(d, e2);
            const double det = glm::dot(e1, p);
            if (det == 0.0) continue;
            const Vec3d s = o - a;
            const double u = glm::dot(s, p) / det;
            if (u < 0.0 || u > 1.0) continue;
            const Vec3d q = glm::cross(s, e1);
            const double v = glm::dot(d, q) / det;
            if (v < 0.0 || u + v > 1.0) continue;
            const Vec3d n = glm::normalize(glm::cross(e1, e2));
            hits.push_back(Hit{glm::dot(e2, q) / det, n, glm::dot(d, n) < 0.0});
        }
        std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.t < y.t; });
        std::vector<Hit> unique;
        for (const Hit& h : hits)
            if (unique.empty() || h.entering != unique.back().entering || h.t - unique.back().t > 1e-9) unique.push_back(h);
        for (size_t i = 0; i + 1 < unique.size(); ++i) {
            if (!unique[i].entering || unique[i + 1].entering) continue;
            Span sp{BoundaryHit{float(unique[i].t), Vec3f(unique[i].n), 0},
                    BoundaryHit{float(unique[i + 1].t), Vec3f(unique[i + 1].n), 0}};
            if (sp.exit.t >= tmin && sp.enter.t <= tmax) out.push_back(sp);
            ++i;
        }
    }
    Bounds3f bounds(uint32_t mesh) const override { return meshes.at(mesh).bounds(); }
};

}  // namespace voxray::csg_test
