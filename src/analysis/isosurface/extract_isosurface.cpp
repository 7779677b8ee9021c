// extract_isosurface: marching cubes over z slabs in parallel, one vertex per crossed grid edge,
// then Newton projection of the vertices onto the reconstructed field.
//
// Memory follows the surface: a task walks a chunk of slabs keeping two layers of values and
// edge -> vertex index arrays (O(nx * ny)), and emits vertices and triangles. Time follows it
// too, but for one pass that converts the values: each layer's signs are packed into bits, and
// the crossed edges and cells are found 64 at a time from them (a 512^3 scan: 0.77 -> 0.17 s). The layer between
// two chunks is scanned by both in the same fixed order, so the upper chunk's copy of its
// vertices is dropped and its indices redirected to the lower chunk's list: no hash of floats.
//
// Marching tetrahedra would need no face decider, but splits each cube into 6 tets and makes
// about twice as many, worse-shaped triangles; the per-face decider keeps marching cubes
// consistent at the cost of tracing loops per cell (cube_polygons.cpp).
#include "voxray/analysis/isosurface.h"

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cube_polygons.h"
#include "voxray/core/seconds_since.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/core/progress.h"
#include "voxray/volume/volume.h"

namespace voxray {
namespace {

using namespace iso_detail;

constexpr uint32_t kTopLayer = 1u << 31;  // index into the chunk's top-layer list
constexpr float kPad = -std::numeric_limits<float>::infinity();  // beyond the grid; also NaN voxels
// Edge fractions are kept this far from the corners, so a corner exactly at iso does not put
// the vertices of several edges on one point (zero-area triangles that welding would fold).
constexpr double kMinFraction = 0.01;

// The point lattice cells are taken on: the grid's samples, plus one layer of padding on every
// side when the surface is closed at the grid boundary.
struct Lattice {
    Vec3i lo, m;  // first point's index, points per axis
};

struct ChunkMesh {
    std::vector<Vec3d> vertices, top_vertices;  // index space
    std::vector<uint8_t> kind, top_kind;         // a VertexKind per vertex
    std::vector<Triangle> triangles;            // indices, kTopLayer-tagged for the top layer
};

// What projection does with a vertex. A crossing kept off a corner is not projected: Newton
// would pull it back onto the corner, next to its neighbours from the other edges there.
enum VertexKind : uint8_t { kOnEdge = 0, kKeptOffCorner = 1, kCap = 2 };

// Where a crossing lies along an edge from value w0 to w1 (fraction from the first point).
double crossing_fraction(float w0, float w1, uint8_t& kind) {
    kind = kOnEdge;
    if (w0 == kPad || w1 == kPad) {
        kind = kCap;
        return 0.5;  // the cap sits halfway into the padding
    }
    const double t = double(w0) / (double(w0) - double(w1));
    if (t >= kMinFraction && t <= 1.0 - kMinFraction) return t;
    kind = kKeptOffCorner;
    return std::clamp(t, kMinFraction, 1.0 - kMinFraction);
}

template <class T>
class SlabWalker {
public:
    SlabWalker(const Volume& v, const Lattice& lat, float iso, bool material_below)
        : m_data(v.data<T>()), m_dims(v.dims()), m_lat(lat), m_iso(iso), m_sign(material_below ? -1.f : 1.f) {}

    void run(int z0, int z1, ChunkMesh& out, Progress& progress) const {
        const int mx = m_lat.m.x, my = m_lat.m.y;
        std::vector<float> w_bottom(size_t(mx) * my), w_top(w_bottom.size());
        std::vector<uint32_t> x_bottom(size_t(mx - 1) * my), y_bottom(size_t(mx) * (my - 1));
        std::vector<uint32_t> x_top(x_bottom.size()), y_top(y_bottom.size()), z_edges(size_t(mx) * my);
        std::vector<uint64_t> s_bottom(size_t(words()) * my), s_top(s_bottom.size());
        fill_layer(z0, w_bottom, s_bottom);
        layer_vertices(z0, w_bottom, s_bottom, x_bottom, y_bottom, out.vertices, out.kind, 0);
        for (int z = z0; z < z1; ++z) {
            fill_layer(z + 1, w_top, s_top);
            z_vertices(z, w_bottom, w_top, s_bottom, s_top, z_edges, out);
            if (z + 1 == z1)
                layer_vertices(z + 1, w_top, s_top, x_top, y_top, out.top_vertices, out.top_kind, kTopLayer);
            else
                layer_vertices(z + 1, w_top, s_top, x_top, y_top, out.vertices, out.kind, 0);
            cells(w_bottom, w_top, s_bottom, s_top, x_bottom, y_bottom, x_top, y_top, z_edges, out);
            std::swap(w_bottom, w_top);
            std::swap(s_bottom, s_top);
            std::swap(x_bottom, x_top);
            std::swap(y_bottom, y_top);
            progress.advance();
        }
    }

private:
    size_t at(int a, int b) const { return size_t(b) * size_t(m_lat.m.x) + size_t(a); }

    // Sign bits: bit a of word a / 64 of a row's words is w > 0 at point a, so the passes below
    // visit only the edges and cells the surface crosses (a few percent of a large grid) in the
    // same order as a scan of every point.
    int words() const { return (m_lat.m.x + 63) / 64; }

    // Bit a of the result: bit a + 1 of the row.
    static uint64_t next_bits(const uint64_t* row, int word, int words) {
        return (row[word] >> 1) | (word + 1 < words ? row[word + 1] << 63 : 0);
    }

    // f(a) for every a < n whose bit is set in mask(word), in increasing a.
    template <class Mask, class F>
    void for_each_bit(int n, Mask&& mask, F&& f) const {
        for (int word = 0, nw = words(); word < nw; ++word) {
            uint64_t m = mask(word);
            const int left = n - 64 * word;
            if (left < 64) m &= left <= 0 ? 0 : (uint64_t(1) << left) - 1;
            for (; m; m &= m - 1) f(64 * word + std::countr_zero(m));
        }
    }

    void fill_layer(int z, std::vector<float>& w, std::vector<uint64_t>& sign) const {
        const int k = m_lat.lo.z + z, mx = m_lat.m.x, nw = words();
        for (int b = 0; b < m_lat.m.y; ++b) {
            float* row = w.data() + at(0, b);
            const int j = m_lat.lo.y + b;
            // The points of the row inside the grid, a0 <= a < a1; padding around them.
            int a0 = 0, a1 = 0;
            if (k >= 0 && k < m_dims.z && j >= 0 && j < m_dims.y) {
                a0 = std::min(mx, std::max(0, -m_lat.lo.x));
                a1 = std::max(a0, std::min(mx, m_dims.x - m_lat.lo.x));
            }
            std::fill(row, row + a0, kPad);
            if (a1 > a0) {
                const T* src = m_data + (size_t(k) * size_t(m_dims.y) + size_t(j)) * size_t(m_dims.x) + size_t(m_lat.lo.x + a0);
                for (int a = a0; a < a1; ++a) row[a] = m_sign * (float(src[a - a0]) - m_iso);
                if constexpr (std::is_floating_point_v<T>)
                    for (int a = a0; a < a1; ++a)
                        if (std::isnan(row[a])) row[a] = kPad;
            }
            std::fill(row + a1, row + mx, kPad);
            uint64_t* bits = sign.data() + size_t(b) * size_t(nw);
            for (int word = 0; word < nw; ++word) {
                const int n = std::min(64, mx - 64 * word);
                uint64_t m = 0;
                for (int i = 0; i < n; ++i) m |= uint64_t(row[64 * word + i] > 0.f) << i;
                bits[word] = m;
            }
        }
    }

    static void add_vertex(const Vec3d& p, uint8_t kind, std::vector<Vec3d>& list, std::vector<uint8_t>& kinds,
                           uint32_t tag, uint32_t& slot) {
        slot = tag | uint32_t(list.size());
        list.push_back(p);
        kinds.push_back(kind);
    }

    // The x- and y-edge vertices of layer z, always scanned in this order (x rows, then y), so
    // two chunks scanning the same layer make the same list.
    // Only crossed edges get a slot written: a cell reads the slots of its crossed edges only.
    void layer_vertices(int z, const std::vector<float>& w, const std::vector<uint64_t>& sign, std::vector<uint32_t>& xs,
                        std::vector<uint32_t>& ys, std::vector<Vec3d>& list, std::vector<uint8_t>& kinds, uint32_t tag) const {
        const int mx = m_lat.m.x, my = m_lat.m.y, nw = words();
        const double kz = double(m_lat.lo.z + z);
        for (int b = 0; b < my; ++b) {
            const uint64_t* r = sign.data() + size_t(b) * size_t(nw);
            for_each_bit(mx - 1, [&](int word) { return r[word] ^ next_bits(r, word, nw); }, [&](int a) {
                uint32_t& slot = xs[size_t(b) * size_t(mx - 1) + size_t(a)];
                const float w0 = w[at(a, b)], w1 = w[at(a + 1, b)];
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a + crossing_fraction(w0, w1, kind), m_lat.lo.y + b, kz);
                add_vertex(p, kind, list, kinds, tag, slot);
            });
        }
        for (int b = 0; b + 1 < my; ++b) {
            const uint64_t *r0 = sign.data() + size_t(b) * size_t(nw), *r1 = r0 + nw;
            for_each_bit(mx, [&](int word) { return r0[word] ^ r1[word]; }, [&](int a) {
                uint32_t& slot = ys[at(a, b)];
                const float w0 = w[at(a, b)], w1 = w[at(a, b + 1)];
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a, m_lat.lo.y + b + crossing_fraction(w0, w1, kind), kz);
                add_vertex(p, kind, list, kinds, tag, slot);
            });
        }
    }

    void z_vertices(int z, const std::vector<float>& w0s, const std::vector<float>& w1s, const std::vector<uint64_t>& s0s,
                    const std::vector<uint64_t>& s1s, std::vector<uint32_t>& zs, ChunkMesh& out) const {
        const int nw = words();
        for (int b = 0; b < m_lat.m.y; ++b) {
            const uint64_t *r0 = s0s.data() + size_t(b) * size_t(nw), *r1 = s1s.data() + size_t(b) * size_t(nw);
            for_each_bit(m_lat.m.x, [&](int word) { return r0[word] ^ r1[word]; }, [&](int a) {
                uint32_t& slot = zs[at(a, b)];
                const float w0 = w0s[at(a, b)], w1 = w1s[at(a, b)];
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a, m_lat.lo.y + b, m_lat.lo.z + z + crossing_fraction(w0, w1, kind));
                add_vertex(p, kind, out.vertices, out.kind, 0, slot);
            });
        }
    }

    void cells(const std::vector<float>& wb, const std::vector<float>& wt, const std::vector<uint64_t>& sb,
               const std::vector<uint64_t>& st, const std::vector<uint32_t>& xb, const std::vector<uint32_t>& yb,
               const std::vector<uint32_t>& xt, const std::vector<uint32_t>& yt, const std::vector<uint32_t>& zs,
               ChunkMesh& out) const {
        const int mx = m_lat.m.x, my = m_lat.m.y, nw = words();
        CellLoops loops;
        for (int b = 0; b + 1 < my; ++b) {
            // The cells of this row whose eight corners are not all on one side.
            const uint64_t* rows[4] = {sb.data() + size_t(b) * size_t(nw), sb.data() + size_t(b + 1) * size_t(nw),
                                       st.data() + size_t(b) * size_t(nw), st.data() + size_t(b + 1) * size_t(nw)};
            auto crossed = [&](int word) {
                uint64_t any = 0, all = ~uint64_t(0);
                for (const uint64_t* r : rows) {
                    const uint64_t here = r[word], next = next_bits(r, word, nw);
                    any |= here | next;
                    all &= here & next;
                }
                return any & ~all;
            };
            for_each_bit(mx - 1, crossed, [&](int a) { cell(a, b, wb, wt, xb, yb, xt, yt, zs, loops, out); });
        }
    }

    void cell(int a, int b, const std::vector<float>& wb, const std::vector<float>& wt, const std::vector<uint32_t>& xb,
              const std::vector<uint32_t>& yb, const std::vector<uint32_t>& xt, const std::vector<uint32_t>& yt,
              const std::vector<uint32_t>& zs, CellLoops& loops, ChunkMesh& out) const {
        const int mx = m_lat.m.x;
        uint8_t fan[10][3];
        float w[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
            const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
            w[c] = (dz ? wt : wb)[at(a + dx, b + dy)];
            inside += w[c] > 0.f;
        }
        if (inside == 0 || inside == 8) return;  // not crossed (the sign bits pick crossed cells only)
        cell_loops(w, loops);
        auto vertex_of = [&](int edge) {
            int c0, c1;
            edge_corners(edge, c0, c1);
            const int dx = c0 & 1, dy = (c0 >> 1) & 1, dz = c0 >> 2;
            switch (edge / 4) {
            case 0: return (dz ? xt : xb)[size_t(b + dy) * size_t(mx - 1) + size_t(a)];
            case 1: return (dz ? yt : yb)[at(a + dx, b)];
            default: return zs[at(a + dx, b + dy)];
            }
        };
        int begin = 0;
        for (int l = 0; l < loops.loops; ++l) {
            const int end = loops.loop_end[l], n = end - begin;
            const uint8_t* loop = loops.edges + begin;
            if (fan_triangulation(loop, n, fan)) {
                for (int t = 0; t < n - 2; ++t)
                    out.triangles.push_back(
                        Triangle(vertex_of(loop[fan[t][0]]), vertex_of(loop[fan[t][1]]), vertex_of(loop[fan[t][2]])));
            } else {
                add_centre(loop, n, vertex_of, out);
            }
            begin = end;
        }
    }

    // A loop no fan can triangulate safely gets a vertex at the mean of its corners.
    template <class VertexOf>
    void add_centre(const uint8_t* loop, int n, VertexOf&& vertex_of, ChunkMesh& out) const {
        Vec3d sum(0.0);
        uint8_t kind = kOnEdge;
        for (int k = 0; k < n; ++k) {
            const uint32_t v = vertex_of(loop[k]);
            const bool top = v & kTopLayer;
            const uint32_t i = v & ~kTopLayer;
            sum += top ? out.top_vertices[i] : out.vertices[i];
            kind = std::max(kind, top ? out.top_kind[i] : out.kind[i]);
        }
        uint32_t centre;
        add_vertex(sum / double(n), kind, out.vertices, out.kind, 0, centre);
        for (int k = 0; k < n; ++k)
            out.triangles.push_back(Triangle(centre, vertex_of(loop[k]), vertex_of(loop[(k + 1) % n])));
    }

    const T* m_data;
    Vec3i m_dims;
    Lattice m_lat;
    float m_iso;
    float m_sign;  // -1 with material below the iso value: the grid is read as -(value - iso)
};

}  // namespace

TriangleMesh extract_isosurface(const Volume& volume, const IsosurfaceOptions& options, IsosurfaceStats* stats) {
    IsosurfaceStats local;
    IsosurfaceStats& st = stats ? *stats : local;
    st = IsosurfaceStats{};
    TriangleMesh mesh;
    mesh.name = volume.name;
    const auto t0 = std::chrono::steady_clock::now();

    const Vec3i dims = volume.dims();
    Lattice lat;
    const int pad = options.close_at_grid_boundary ? 1 : 0;
    lat.lo = Vec3i(-pad);
    lat.m = dims + 2 * pad;
    if (dims.x < 1 || dims.y < 1 || dims.z < 1 || lat.m.x < 2 || lat.m.y < 2 || lat.m.z < 2) return mesh;

    // Chunks of slabs fixed by the grid, not the thread count, so the output is reproducible.
    const int slabs = lat.m.z - 1;
    const int per_chunk = std::max(4, (slabs + 63) / 64);
    const int chunks = (slabs + per_chunk - 1) / per_chunk;
    std::vector<ChunkMesh> parts(static_cast<size_t>(chunks));
    {
        Progress progress("isosurface", uint64_t(slabs), "slabs", options.quiet);
        visit_voxel_type(volume.type(), [&](auto tag) {
            const SlabWalker<decltype(tag)> walker(volume, lat, options.iso, options.material_below);
            tbb::parallel_for(0, chunks, [&](int c) {
                walker.run(c * per_chunk, std::min(slabs, (c + 1) * per_chunk), parts[size_t(c)], progress);
            });
        });
        progress.finish();
    }

    // Concatenate: each chunk's own vertices, and the last chunk's top layer; other top layers
    // are the next chunk's first vertices.
    std::vector<size_t> offset(size_t(chunks) + 1, 0);
    for (int c = 0; c < chunks; ++c) offset[size_t(c) + 1] = offset[size_t(c)] + parts[size_t(c)].vertices.size();
    const ChunkMesh& last = parts.back();
    const size_t vertex_count = offset.back() + last.top_vertices.size();
    size_t triangle_count = 0;
    std::vector<size_t> tri_offset(size_t(chunks), 0);
    for (int c = 0; c < chunks; ++c) {
        tri_offset[size_t(c)] = triangle_count;
        triangle_count += parts[size_t(c)].triangles.size();
    }
    std::vector<Vec3d> index_positions(vertex_count);
    std::vector<uint8_t> kind(vertex_count);
    mesh.triangles.resize(triangle_count);
    // Loops are counter-clockwise in index space; a mirroring grid (direction matrix or
    // spacing with negative determinant, e.g. a flipped axis) turns them round in the world.
    const bool mirrored = glm::determinant(volume.geometry().world_from_index_linear()) < 0.0;
    tbb::parallel_for(0, chunks, [&](int c) {
        const ChunkMesh& part = parts[size_t(c)];
        std::copy(part.vertices.begin(), part.vertices.end(), index_positions.begin() + ptrdiff_t(offset[size_t(c)]));
        std::copy(part.kind.begin(), part.kind.end(), kind.begin() + ptrdiff_t(offset[size_t(c)]));
        const bool is_last = c + 1 == chunks;
        if (is_last) {
            std::copy(part.top_vertices.begin(), part.top_vertices.end(), index_positions.begin() + ptrdiff_t(offset.back()));
            std::copy(part.top_kind.begin(), part.top_kind.end(), kind.begin() + ptrdiff_t(offset.back()));
        }
        const size_t top_base = is_last ? offset.back() : offset[size_t(c) + 1];
        for (size_t t = 0; t < part.triangles.size(); ++t) {
            Triangle tri = part.triangles[t];
            for (int k = 0; k < 3; ++k)
                tri[k] = uint32_t(tri[k] & kTopLayer ? top_base + (tri[k] & ~kTopLayer) : offset[size_t(c)] + tri[k]);
            if (mirrored) std::swap(tri[1], tri[2]);
            mesh.triangles[tri_offset[size_t(c)] + t] = tri;
        }
    });
    parts.clear();
    st.seconds_extract = seconds_since(t0);

    // World positions, projected onto the reconstructed field (at most about a voxel: the
    // edge crossing is already within a voxel of the surface).
    const auto t1 = std::chrono::steady_clock::now();
    const GridGeometry& g = volume.geometry();
    mesh.positions.resize(vertex_count);
    std::atomic<size_t> projected{0}, caps{0};
    std::atomic<double> max_residual{0.0};
    std::optional<IsoField> field;
    if (options.project && vertex_count) field.emplace(volume, options.sampling, options.iso, options.material_below);
    const double max_move = g.min_spacing();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, vertex_count, 4096), [&](const tbb::blocked_range<size_t>& r) {
        size_t n_projected = 0, n_caps = 0;
        double residual = 0.0;
        for (size_t v = r.begin(); v != r.end(); ++v) {
            Vec3d world = g.world_from_index(index_positions[v]);
            if (kind[v] == kCap) {
                ++n_caps;
            } else if (field && kind[v] == kOnEdge) {
                if (auto q = field->project(world, max_move, options.newton_steps)) {
                    world = *q;
                    ++n_projected;
                    residual = std::max(residual, std::fabs(double(field->value(world)) - double(field->iso())));
                }
            }
            mesh.positions[v] = Vec3f(world);
        }
        projected += n_projected;
        caps += n_caps;
        double seen = max_residual.load();
        while (residual > seen && !max_residual.compare_exchange_weak(seen, residual)) {}
    });
    st.seconds_project = seconds_since(t1);
    st.triangles = mesh.triangles.size();
    st.vertices = vertex_count;
    st.cap_vertices = caps;
    st.projected = projected;
    st.unprojected = vertex_count - caps - projected;
    st.max_residual = max_residual;
    return mesh;
}

}  // namespace voxray
