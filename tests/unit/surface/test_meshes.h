// Closed-form test meshes built in the tests: an axis-aligned box and an icosphere, both closed
// and wound counter-clockwise seen from outside (normals outward), plus the icosphere's chord
// error so tests can state tolerances against the true sphere.
#pragma once

#include <map>
#include <memory>
#include <utility>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray::test {

// Convex meshes only: flip every triangle whose normal points towards `inside`.
inline void orient_outward(TriangleMesh& m, const Vec3f& inside) {
    for (Triangle& t : m.triangles) {
        const Vec3f a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
        if (glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.f - inside) < 0.f) std::swap(t.y, t.z);
    }
}

inline std::shared_ptr<TriangleMesh> box_mesh(const Vec3f& lo, const Vec3f& hi) {
    auto m = std::make_shared<TriangleMesh>();
    m->name = "box";
    for (int i = 0; i < 8; ++i)
        m->positions.push_back(Vec3f(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z));
    // Faces as quads of corner indices (bit 0 = x, bit 1 = y, bit 2 = z), split along a diagonal.
    const int quads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& q : quads) {
        m->triangles.push_back(Triangle(q[0], q[1], q[2]));
        m->triangles.push_back(Triangle(q[0], q[2], q[3]));
    }
    orient_outward(*m, 0.5f * (lo + hi));
    return m;
}

// An icosahedron subdivided `levels` times (20 * 4^levels triangles), vertices on the sphere.
inline std::shared_ptr<TriangleMesh> icosphere_mesh(const Vec3f& center, float radius, int levels) {
    auto m = std::make_shared<TriangleMesh>();
    m->name = "icosphere";
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3d& p : v) p = glm::normalize(p);
    std::vector<glm::u32vec3> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            return mid[key] = static_cast<uint32_t>(v.size() - 1);
        };
        std::vector<glm::u32vec3> g;
        for (const auto& tri : f) {
            const uint32_t a = midpoint(tri.x, tri.y), b = midpoint(tri.y, tri.z), c = midpoint(tri.z, tri.x);
            g.push_back({tri.x, a, c});
            g.push_back({tri.y, b, a});
            g.push_back({tri.z, c, b});
            g.push_back({a, b, c});
        }
        f = std::move(g);
    }
    for (const Vec3d& p : v) m->positions.push_back(center + Vec3f(p * double(radius)));
    m->triangles.assign(f.begin(), f.end());
    orient_outward(*m, center);
    return m;
}

// How far inside the sphere the mesh's flat triangles reach: radius - min distance from the
// centre to any triangle (an upper bound on |mesh - sphere| along any direction).
inline float chord_error(const TriangleMesh& m, const Vec3f& center, float radius) {
    float inner = radius;
    for (const Triangle& t : m.triangles) {
        const Vec3f a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
        const Vec3f n = glm::normalize(glm::cross(b - a, c - a));
        inner = std::min(inner, std::abs(glm::dot(n, a - center)));
    }
    return radius - inner;
}

}  // namespace voxray::test
