// Face-by-face tracing of a marching-cubes cell (see cube_polygons.h for why and how).
#include "cube_polygons.h"

#include <array>
#include <cstddef>

namespace voxray::iso_detail {
using std::size_t;

namespace {

int edge_id(int c0, int c1) {
    const int diff = c0 ^ c1;
    const int axis = diff == 1 ? 0 : diff == 2 ? 1 : 2;
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    return axis * 4 + ((c0 >> b) & 1) + 2 * ((c0 >> c) & 1);
}

// The 6 faces, each as 4 corners counter-clockwise about the outward normal. For the face
// normal to `axis` the other two axes b = axis+1, c = axis+2 satisfy e_b x e_c = e_axis, so
// (0,0), (1,0), (1,1), (0,1) in (b, c) runs counter-clockwise about +e_axis; the face on the
// low side (normal -e_axis) takes the reverse order.
struct Faces {
    std::array<std::array<int, 4>, 6> corners;
    std::array<std::array<bool, 12>, 12> share_face{};
    Faces() {
        static const int ccw[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                const int b = (axis + 1) % 3, c = (axis + 2) % 3;
                auto& f = corners[size_t(axis * 2 + side)];
                for (int k = 0; k < 4; ++k) {
                    const int* bc = ccw[side ? k : (4 - k) % 4];
                    f[size_t(k)] = (side << axis) | (bc[0] << b) | (bc[1] << c);
                }
                for (int k = 0; k < 4; ++k)
                    for (int l = 0; l < 4; ++l)
                        if (k != l)
                            share_face[size_t(edge_id(f[size_t(k)], f[size_t((k + 1) % 4)]))]
                                      [size_t(edge_id(f[size_t(l)], f[size_t((l + 1) % 4)]))] = true;
            }
    }
};

const Faces& faces() {
    static const Faces f;
    return f;
}

}  // namespace

void edge_corners(int edge, int& c0, int& c1) {
    const int axis = edge / 4, b = (axis + 1) % 3, c = (axis + 2) % 3;
    c0 = ((edge & 1) << b) | (((edge >> 1) & 1) << c);
    c1 = c0 | (1 << axis);
}

void cell_loops(const float w[8], CellLoops& out) {
    out.loops = 0;
    bool inside[8];
    for (int c = 0; c < 8; ++c) inside[c] = w[c] > 0.f;
    // Walking a face counter-clockwise, a segment starts on the edge that enters the inside
    // (outside corner -> inside corner) and ends on the edge that leaves it; with the face
    // normal n and u pointing to the inside, the segment runs along n x u, which makes the
    // traced loops counter-clockwise seen from outside.
    int8_t next[12];
    for (int8_t& n : next) n = -1;
    for (const auto& q : faces().corners) {
        int entering[2], leaving[2], n_enter = 0, n_leave = 0;
        for (int k = 0; k < 4; ++k) {
            const int a = q[size_t(k)], b = q[size_t((k + 1) % 4)];
            if (inside[a] == inside[b]) continue;
            (inside[b] ? entering[n_enter++] : leaving[n_leave++]) = k;
        }
        if (n_enter == 0) continue;
        auto edge_of = [&](int k) { return edge_id(q[size_t(k)], q[size_t((k + 1) % 4)]); };
        if (n_enter == 1) {
            next[edge_of(entering[0])] = int8_t(edge_of(leaving[0]));
            continue;
        }
        // Ambiguous face: corners alternate. Inside diagonal q0,q2 or q1,q3.
        const int i0 = inside[q[0]] ? 0 : 1;
        const double inside_product = double(w[q[size_t(i0)]]) * double(w[q[size_t(i0 + 2)]]);
        const double outside_product = double(w[q[size_t(1 - i0)]]) * double(w[q[size_t(3 - i0)]]);
        const bool connected = inside_product > outside_product;  // the saddle is inside
        for (int e = 0; e < 2; ++e) {
            const int k = entering[e];
            // Separated: cut off the inside corner after the entering edge (leave on edge k+1);
            // connected: cut off the outside corner before it (the leaving edge k-1).
            const int l = connected ? (k + 3) % 4 : (k + 1) % 4;
            next[edge_of(k)] = int8_t(edge_of(l));
        }
    }
    int count = 0;
    bool done[12] = {};
    for (int start = 0; start < 12; ++start) {
        if (next[start] < 0 || done[start]) continue;
        for (int e = start; !done[e]; e = next[e]) {
            done[e] = true;
            out.edges[count++] = uint8_t(e);
        }
        out.loop_end[out.loops++] = uint8_t(count);
    }
}

bool fan_triangulation(const uint8_t* loop, int n, uint8_t (*triangles)[3]) {
    const auto& share = faces().share_face;
    for (int s = 0; s < n; ++s) {
        bool ok = true;
        for (int k = 2; k <= n - 2 && ok; ++k) ok = !share[loop[s]][loop[(s + k) % n]];
        if (!ok) continue;
        for (int k = 1; k <= n - 2; ++k) {
            triangles[k - 1][0] = uint8_t(s);
            triangles[k - 1][1] = uint8_t((s + k) % n);
            triangles[k - 1][2] = uint8_t((s + k + 1) % n);
        }
        return true;
    }
    return false;
}

}  // namespace voxray::iso_detail
