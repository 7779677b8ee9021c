// Hand-built meshes with known answers (unit cube, icosphere) and writers for the formats the
// readers take, so every test file is generated in the test.
#pragma once

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>

#include "../io/io_test_util.h"
#include "voxray/mesh/read_mesh.h"

namespace voxray::test {

// The unit cube [0,1]^3, 8 corners, 12 triangles counter-clockwise seen from outside.
inline TriangleMesh unit_cube() {
    TriangleMesh m;
    m.name = "cube";
    for (int i = 0; i < 8; ++i) m.positions.emplace_back(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1));
    // Each face as a quad a b c d (outward CCW), split a b c / a c d.
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

// An icosahedron subdivided `levels` times and projected on the sphere of `radius`.
inline TriangleMesh icosphere(int levels, float radius) {
    TriangleMesh m;
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    const float v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (const auto& p : v) m.positions.push_back(glm::normalize(Vec3f(p[0], p[1], p[2])));
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            return mid[key] = uint32_t(m.positions.size() - 1);
        };
        std::vector<Triangle> next;
        for (const Triangle& tri : m.triangles) {
            uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
            next.push_back({tri[0], a, c});
            next.push_back({tri[1], b, a});
            next.push_back({tri[2], c, b});
            next.push_back({a, b, c});
        }
        m.triangles = std::move(next);
    }
    for (Vec3f& p : m.positions) p *= radius;
    return m;
}

// Binary STL of `m` with the given 80-byte header text (padded with spaces).
inline std::string binary_stl(const TriangleMesh& m, const std::string& header = "binary STL from voxray tests") {
    std::string out = header.substr(0, 80);
    out.resize(80, ' ');
    uint32_t n = uint32_t(m.triangles.size());
    out += to_bytes(&n, 4);
    for (const Triangle& t : m.triangles) {
        float rec[12] = {0, 0, 0};
        for (int c = 0; c < 3; ++c)
            for (int a = 0; a < 3; ++a) rec[3 + 3 * c + a] = m.positions[t[c]][a];
        out += to_bytes(rec, 48);
        out += std::string(2, '\0');
    }
    return out;
}

inline std::string ascii_stl(const TriangleMesh& m, const std::string& solid = "cube") {
    std::ostringstream s;
    s.precision(9);
    s << "solid " << solid << "\n";
    for (const Triangle& t : m.triangles) {
        s << "  facet normal 0 0 0\n    outer loop\n";
        for (int c = 0; c < 3; ++c)
            s << "      vertex " << m.positions[t[c]].x << " " << m.positions[t[c]].y << " " << m.positions[t[c]].z << "\n";
        s << "    endloop\n  endfacet\n";
    }
    s << "endsolid " << solid << "\n";
    return s.str();
}

// Runs f and returns the voxray::Error message; fails the test when something else escapes.
template <class F> std::string mesh_error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not a voxray::Error: " << e.what();
        return e.what();
    }
    return "";
}

}  // namespace voxray::test
