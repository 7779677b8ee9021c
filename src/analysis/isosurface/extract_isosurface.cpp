// extract_isosurface: marching cubes over z slabs in parallel, one vertex per crossed grid edge,
// then Newton projection of the vertices onto the reconstructed field.
//
// Memory follows the surface: a task walks a chunk of slabs keeping two layers of values and
// edge -> vertex index arrays (O(nx * ny)), and emits vertices and triangles. The layer between
// two chunks is scanned by both in the same fixed order, so the upper chunk's copy of its
// vertices is dropped and its indices redirected to the lower chunk's list: no hash of floats.
//
// Marching tetrahedra would need no face decider, but splits each cube into 6 tets and makes
// about twice as many, worse-shaped triangles; the per-face decider keeps marching cubes
// consistent at the cost of tracing loops per cell (cube_polygons.cpp).
#include "voxray/analysis/isosurface.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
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

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();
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
        fill_layer(z0, w_bottom);
        layer_vertices(z0, w_bottom, x_bottom, y_bottom, out.vertices, out.kind, 0);
        for (int z = z0; z < z1; ++z) {
            fill_layer(z + 1, w_top);
            z_vertices(z, w_bottom, w_top, z_edges, out);
            if (z + 1 == z1)
                layer_vertices(z + 1, w_top, x_top, y_top, out.top_vertices, out.top_kind, kTopLayer);
            else
                layer_vertices(z + 1, w_top, x_top, y_top, out.vertices, out.kind, 0);
            cells(w_bottom, w_top, x_bottom, y_bottom, x_top, y_top, z_edges, out);
            std::swap(w_bottom, w_top);
            std::swap(x_bottom, x_top);
            std::swap(y_bottom, y_top);
            progress.advance();
        }
    }

private:
    size_t at(int a, int b) const { return size_t(b) * size_t(m_lat.m.x) + size_t(a); }

    void fill_layer(int z, std::vector<float>& w) const {
        const int k = m_lat.lo.z + z;
        for (int b = 0; b < m_lat.m.y; ++b)
            for (int a = 0; a < m_lat.m.x; ++a) {
                const int i = m_lat.lo.x + a, j = m_lat.lo.y + b;
                float value = kPad;
                if (i >= 0 && j >= 0 && k >= 0 && i < m_dims.x && j < m_dims.y && k < m_dims.z) {
                    value = m_sign * (float(m_data[(size_t(k) * size_t(m_dims.y) + size_t(j)) * size_t(m_dims.x) + size_t(i)]) - m_iso);
                    if (std::isnan(value)) value = kPad;
                }
                w[at(a, b)] = value;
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
    void layer_vertices(int z, const std::vector<float>& w, std::vector<uint32_t>& xs, std::vector<uint32_t>& ys,
                        std::vector<Vec3d>& list, std::vector<uint8_t>& kinds, uint32_t tag) const {
        const int mx = m_lat.m.x, my = m_lat.m.y;
        const double kz = double(m_lat.lo.z + z);
        for (int b = 0; b < my; ++b)
            for (int a = 0; a + 1 < mx; ++a) {
                uint32_t& slot = xs[size_t(b) * size_t(mx - 1) + size_t(a)];
                slot = kNoVertex;
                const float w0 = w[at(a, b)], w1 = w[at(a + 1, b)];
                if ((w0 > 0.f) == (w1 > 0.f)) continue;
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a + crossing_fraction(w0, w1, kind), m_lat.lo.y + b, kz);
                add_vertex(p, kind, list, kinds, tag, slot);
            }
        for (int b = 0; b + 1 < my; ++b)
            for (int a = 0; a < mx; ++a) {
                uint32_t& slot = ys[at(a, b)];
                slot = kNoVertex;
                const float w0 = w[at(a, b)], w1 = w[at(a, b + 1)];
                if ((w0 > 0.f) == (w1 > 0.f)) continue;
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a, m_lat.lo.y + b + crossing_fraction(w0, w1, kind), kz);
                add_vertex(p, kind, list, kinds, tag, slot);
            }
    }

    void z_vertices(int z, const std::vector<float>& w0s, const std::vector<float>& w1s, std::vector<uint32_t>& zs,
                    ChunkMesh& out) const {
        for (int b = 0; b < m_lat.m.y; ++b)
            for (int a = 0; a < m_lat.m.x; ++a) {
                uint32_t& slot = zs[at(a, b)];
                slot = kNoVertex;
                const float w0 = w0s[at(a, b)], w1 = w1s[at(a, b)];
                if ((w0 > 0.f) == (w1 > 0.f)) continue;
                uint8_t kind;
                const Vec3d p(m_lat.lo.x + a, m_lat.lo.y + b, m_lat.lo.z + z + crossing_fraction(w0, w1, kind));
                add_vertex(p, kind, out.vertices, out.kind, 0, slot);
            }
    }

    void cells(const std::vector<float>& wb, const std::vector<float>& wt, const std::vector<uint32_t>& xb,
               const std::vector<uint32_t>& yb, const std::vector<uint32_t>& xt, const std::vector<uint32_t>& yt,
               const std::vector<uint32_t>& zs, ChunkMesh& out) const {
        const int mx = m_lat.m.x, my = m_lat.m.y;
        CellLoops loops;
        uint8_t fan[10][3];
        for (int b = 0; b + 1 < my; ++b)
            for (int a = 0; a + 1 < mx; ++a) {
                float w[8];
                int inside = 0;
                for (int c = 0; c < 8; ++c) {
                    const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
                    w[c] = (dz ? wt : wb)[at(a + dx, b + dy)];
                    inside += w[c] > 0.f;
                }
                if (inside == 0 || inside == 8) continue;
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
