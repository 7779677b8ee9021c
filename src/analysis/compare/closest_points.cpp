// ClosestPointIndex: a uniform grid of triangle lists, MeshBvh (Embree) as the fallback.
#include "voxray/analysis/compare/closest_points.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

namespace voxray {

namespace {

// Cell edge over the triangles' mean bounding-box edge: bigger cells answer more queries from
// one cell, smaller ones list fewer triangles each and cost more to build. Measured (bench/compare):
// 0.7 and 1.4 were both slower than 1 on the InVesalius pair and on the 512^3 sphere.
constexpr float kCellOverTriangle = 1.f;
constexpr size_t kMaxBlocks = size_t(1) << 21;  // 8 MB of block numbers at most
// Cells listed per triangle at most (the meshes of bench/compare list about 4).
constexpr double kMaxListedPerTriangle = 16;
// Rings of cells a query searches before it asks the BVH: enough for the default search range
// (ten voxels) when cells are a voxel or two; after kLongSearchBudget queries that went beyond
// kShortRings, only kShortRings.
constexpr int kMaxRings = 8, kShortRings = 2;
constexpr uint64_t kLongSearchBudget = 20000;

bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The closest point so far, while a query runs.
struct Best {
    float distance2 = kInfinity;
    Vec3f point{0.f};
    uint32_t triangle = 0;
    bool found = false;
};

// Tests the listed triangles kClusterLanes at a time.
void test_triangles(const TriangleMesh& mesh, const uint32_t* listed, size_t n, const Vec3f& p, Best& best) {
    TriangleCluster cluster;
    for (size_t i = 0; i < n; i += kClusterLanes) {
        for (int l = 0; l < kClusterLanes; ++l) {
            const uint32_t t = listed[std::min(i + l, n - 1)];
            const Triangle& tri = mesh.triangles[t];
            set_cluster_lane(cluster, l, mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z], t);
        }
        const ClusterClosest c = closest_in_cluster(cluster, p);
        if (c.distance2 < best.distance2) {
            best.distance2 = c.distance2;
            best.point = c.point;
            best.triangle = cluster.triangle[c.lane];
            best.found = true;
        }
    }
}

}  // namespace

void set_cluster_lane(TriangleCluster& c, int l, const Vec3f& a, const Vec3f& b, const Vec3f& cc, uint32_t triangle) {
    const Vec3f ab = b - a, ac = cc - a;
    c.ax[l] = a.x, c.ay[l] = a.y, c.az[l] = a.z;
    c.abx[l] = ab.x, c.aby[l] = ab.y, c.abz[l] = ab.z;
    c.acx[l] = ac.x, c.acy[l] = ac.y, c.acz[l] = ac.z;
    c.ab_ab[l] = glm::dot(ab, ab), c.ab_ac[l] = glm::dot(ab, ac), c.ac_ac[l] = glm::dot(ac, ac);
    c.triangle[l] = triangle;
}

ClusterClosest closest_in_cluster(const TriangleCluster& c, const Vec3f& p) {
    // Ericson, Real-Time Collision Detection §5.1.5, in barycentric form: the closest point is
    // a + v (b - a) + w (c - a), (v, w) chosen by the first Voronoi region that holds p in the
    // order vertex a, b, edge ab, vertex c, edge ac, edge bc, face. The six dot products of the
    // book come from two: with ap = p - a, bp = ap - ab and cp = ap - ac.
    float dist2[kClusterLanes], qx[kClusterLanes], qy[kClusterLanes], qz[kClusterLanes];
    for (int l = 0; l < kClusterLanes; ++l) {
        const float apx = p.x - c.ax[l], apy = p.y - c.ay[l], apz = p.z - c.az[l];
        const float d1 = c.abx[l] * apx + c.aby[l] * apy + c.abz[l] * apz;
        const float d2 = c.acx[l] * apx + c.acy[l] * apy + c.acz[l] * apz;
        const float d3 = d1 - c.ab_ab[l], d4 = d2 - c.ab_ac[l];
        const float d5 = d1 - c.ab_ac[l], d6 = d2 - c.ac_ac[l];
        const float va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
        // From the last region to the first, so the first that holds overrides the rest.
        const float sum = va + vb + vc;
        float v = vb / sum, w = vc / sum;
        if (!std::isfinite(v) || !std::isfinite(w)) v = 0.f, w = 0.f;  // zero area whose regions all failed: a
        const float e1 = d4 - d3, e2 = d5 - d6;
        if (va <= 0.f && e1 >= 0.f && e2 >= 0.f) w = e1 / (e1 + e2), v = 1.f - w;  // edge bc
        if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) v = 0.f, w = d2 / (d2 - d6);       // edge ac
        if (d6 >= 0.f && d5 <= d6) v = 0.f, w = 1.f;                                // vertex c
        if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) v = d1 / (d1 - d3), w = 0.f;       // edge ab
        if (d3 >= 0.f && d4 <= d3) v = 1.f, w = 0.f;                                // vertex b
        if (d1 <= 0.f && d2 <= 0.f) v = 0.f, w = 0.f;                               // vertex a
        qx[l] = c.ax[l] + v * c.abx[l] + w * c.acx[l];
        qy[l] = c.ay[l] + v * c.aby[l] + w * c.acy[l];
        qz[l] = c.az[l] + v * c.abz[l] + w * c.acz[l];
        const float dx = p.x - qx[l], dy = p.y - qy[l], dz = p.z - qz[l];
        dist2[l] = dx * dx + dy * dy + dz * dz;
    }
    ClusterClosest out;
    out.distance2 = dist2[0];
    for (int l = 1; l < kClusterLanes; ++l)
        if (dist2[l] < out.distance2) out.distance2 = dist2[l], out.lane = l;
    out.point = Vec3f(qx[out.lane], qy[out.lane], qz[out.lane]);
    return out;
}

ClosestPointIndex::ClosestPointIndex(std::shared_ptr<const TriangleMesh> mesh_in) : m_mesh(std::move(mesh_in)) {
    const TriangleMesh& mesh = *m_mesh;
    const size_t nt = mesh.triangles.size();
    Bounds3f bounds;
    for (const Vec3f& v : mesh.positions)
        if (finite(v)) bounds.expand(v);
    if (nt == 0 || bounds.empty()) return;
    // The cell: from the triangles' size (every k-th triangle is enough), then grown while the
    // grid would hold more than kMaxBlocks blocks or list more than kMaxListedPerTriangle cells
    // per triangle. A few large triangles among many small ones (a CAD part's flat faces beside
    // its fillets) would otherwise be listed in millions of cells each.
    const size_t stride = std::max<size_t>(1, nt / 65536);
    double extent_sum = 0;
    size_t counted = 0;
    for (size_t t = 0; t < nt; t += stride) {
        const Triangle& tri = mesh.triangles[t];
        Bounds3f b;
        for (uint32_t v : {tri.x, tri.y, tri.z}) b.expand(mesh.positions[v]);
        const Vec3f e = b.extent();
        const float m = std::max({e.x, e.y, e.z});
        if (std::isfinite(m)) extent_sum += m, ++counted;
    }
    const Vec3f ext = bounds.extent();
    const float largest = std::max({ext.x, ext.y, ext.z, 1e-6f});
    m_cell = std::max(counted && extent_sum > 0 ? kCellOverTriangle * float(extent_sum / double(counted)) : largest, largest / 4096.f);
    // Every triangle goes in every cell its bounding box meets (widened a little, so rounding at
    // a cell wall never leaves a triangle out of a cell it touches).
    auto cell_range = [&](size_t t, glm::ivec3& lo, glm::ivec3& hi) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3f &a = mesh.positions[tri.x], &b = mesh.positions[tri.y], &c = mesh.positions[tri.z];
        if (!finite(a) || !finite(b) || !finite(c)) return false;  // in no cell; MeshBvh ignores it too
        const float pad = 1e-4f * m_cell;
        const Vec3f bl = glm::min(a, glm::min(b, c)) - pad, bh = glm::max(a, glm::max(b, c)) + pad;
        lo = glm::clamp(glm::ivec3(glm::floor((bl - m_origin) / m_cell)), glm::ivec3(0), m_dims - 1);
        hi = glm::clamp(glm::ivec3(glm::floor((bh - m_origin) / m_cell)), glm::ivec3(0), m_dims - 1);
        return true;
    };
    for (;;) {
        m_dims = glm::ivec3(glm::floor(ext / m_cell)) + 3;  // a cell of margin around the mesh
        m_block_dims = (m_dims + (kBlock - 1)) / kBlock;
        if (size_t(m_block_dims.x) * size_t(m_block_dims.y) * size_t(m_block_dims.z) > kMaxBlocks) {
            m_cell *= 1.1f;
            continue;
        }
        m_origin = bounds.lo - Vec3f(m_cell);
        const double listed = tbb::parallel_reduce(
            tbb::blocked_range<size_t>(0, nt, 16384), 0.0,
            [&](const tbb::blocked_range<size_t>& r, double n) {
                glm::ivec3 lo, hi;
                for (size_t t = r.begin(); t != r.end(); ++t)
                    if (cell_range(t, lo, hi)) n += double(hi.x - lo.x + 1) * double(hi.y - lo.y + 1) * double(hi.z - lo.z + 1);
                return n;
            },
            std::plus<double>());
        const double allowed = kMaxListedPerTriangle * double(nt);
        if (listed <= allowed) break;
        // A large triangle's cells go as the inverse square of the cell size.
        m_cell *= std::max(1.1f, float(std::sqrt(listed / allowed)));
    }
    const size_t blocks = size_t(m_block_dims.x) * size_t(m_block_dims.y) * size_t(m_block_dims.z);
    auto for_each_slot = [&](size_t t, auto&& f) {
        glm::ivec3 lo, hi;
        if (!cell_range(t, lo, hi)) return;
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) f(slot(glm::ivec3(x, y, z)));
    };
    // The blocks any triangle meets, numbered in block order.
    m_block.assign(blocks, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nt, 16384), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t t = r.begin(); t != r.end(); ++t) {
            glm::ivec3 lo, hi;
            if (!cell_range(t, lo, hi)) continue;
            lo /= kBlock, hi /= kBlock;
            for (int z = lo.z; z <= hi.z; ++z)
                for (int y = lo.y; y <= hi.y; ++y)
                    for (int x = lo.x; x <= hi.x; ++x)
                        std::atomic_ref<uint32_t>(m_block[(size_t(z) * m_block_dims.y + y) * m_block_dims.x + x]).store(1, std::memory_order_relaxed);
        }
    });
    uint32_t used = 0;
    for (uint32_t& b : m_block) b = b ? used++ : kNoBlock;
    // Per cell of those blocks: counted in parallel (counts do not depend on the order), then
    // listed in mesh order, so a tie between triangles is broken the same way on every run.
    const size_t slots = size_t(used) * kBlockCells;
    m_first.assign(slots + 1, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nt, 16384), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t t = r.begin(); t != r.end(); ++t)
            for_each_slot(t, [&](size_t i) { std::atomic_ref<uint32_t>(m_first[i + 1]).fetch_add(1, std::memory_order_relaxed); });
    });
    for (size_t i = 0; i < slots; ++i) m_first[i + 1] += m_first[i];
    m_listed.resize(m_first[slots]);
    // m_first[i] is slot i's cursor while filling, which leaves it at the start of slot i + 1.
    for (size_t t = 0; t < nt; ++t) for_each_slot(t, [&](size_t i) { m_listed[m_first[i]++] = uint32_t(t); });
    std::copy_backward(m_first.begin(), m_first.begin() + ptrdiff_t(slots - 1), m_first.begin() + ptrdiff_t(slots));
    m_first[0] = 0;
}

size_t ClosestPointIndex::slot(const glm::ivec3& c) const {
    const glm::ivec3 b = c / kBlock, in = c - b * kBlock;
    const uint32_t block = m_block[(size_t(b.z) * m_block_dims.y + b.y) * m_block_dims.x + b.x];
    if (block == kNoBlock) return kNoSlot;
    return size_t(block) * kBlockCells + size_t((in.z * kBlock + in.y) * kBlock + in.x);
}

ClosestPointIndex::~ClosestPointIndex() = default;

const MeshBvh& ClosestPointIndex::bvh() const {
    // Isolated: while Embree builds in parallel, this thread must not pick up another query that
    // would wait on this same once_flag.
    std::call_once(m_bvh_built, [&] { tbb::this_task_arena::isolate([&] { m_bvh = std::make_unique<MeshBvh>(m_mesh, BvhQuality::medium); }); });
    return *m_bvh;
}

bool ClosestPointIndex::closest_point(const Vec3f& p, float max_distance, ClosestPoint& out) const {
    if (m_mesh->triangles.empty() || !(max_distance >= 0.f)) return false;
    Best best;
    const Vec3f rel = (p - m_origin) / m_cell;
    const glm::ivec3 cell = finite(rel) ? glm::ivec3(glm::floor(glm::clamp(rel, Vec3f(-1.f), Vec3f(m_dims)))) : glm::ivec3(-1);
    bool exact = false;
    if (!m_listed.empty() && glm::all(glm::greaterThanEqual(cell, glm::ivec3(0))) &&
        glm::all(glm::lessThan(cell, m_dims))) {
        // How far p is from its cell's walls: a ball that small lies in the cell, one k cells
        // larger in the block of cells at most k away.
        const Vec3f lo = m_origin + Vec3f(cell) * m_cell, hi = lo + m_cell;
        const Vec3f to_lo = p - lo, to_hi = hi - p;
        const float wall = std::max(0.f, std::min({to_lo.x, to_lo.y, to_lo.z, to_hi.x, to_hi.y, to_hi.z}));
        // Far searches (a sample with nothing near) are rare in a comparison; when they are not
        // (a mesh in the wrong place) the BVH takes over sooner.
        const int rings = m_long_searches.load(std::memory_order_relaxed) < kLongSearchBudget ? kMaxRings : kShortRings;
        for (int k = 0; k <= rings && !exact; ++k) {
            if (k == kShortRings + 1) m_long_searches.fetch_add(1, std::memory_order_relaxed);
            // The cells at Chebyshev distance k, each unless its box is farther than the best so
            // far or than max_distance.
            const float limit2 = std::min(best.distance2, max_distance * max_distance);
            for (int dz = -k; dz <= k; ++dz)
                for (int dy = -k; dy <= k; ++dy)
                    for (int dx = -k; dx <= k; ++dx) {
                        if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != k) {
                            dx = k - 1;  // inside the ring: skip to its far side
                            continue;
                        }
                        const glm::ivec3 n = cell + glm::ivec3(dx, dy, dz);
                        if (glm::any(glm::lessThan(n, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(n, m_dims))) continue;
                        auto gap = [&](int d, float below, float above) {
                            return d < 0 ? below + float(-d - 1) * m_cell : d > 0 ? above + float(d - 1) * m_cell : 0.f;
                        };
                        const Vec3f g(gap(dx, to_lo.x, to_hi.x), gap(dy, to_lo.y, to_hi.y), gap(dz, to_lo.z, to_hi.z));
                        if (k > 0 && !(glm::dot(g, g) <= limit2)) continue;
                        const size_t i = slot(n);
                        if (i != kNoSlot) test_triangles(*m_mesh, m_listed.data() + m_first[i], m_first[i + 1] - m_first[i], p, best);
                    }
            const float reach = wall + float(k) * m_cell;
            exact = (best.found && best.distance2 <= reach * reach) || reach >= max_distance;
        }
    }
    if (!exact) {
        // p beyond the grid, or nothing within the rings searched: the BVH, within what the grid
        // has found already.
        m_fallbacks.fetch_add(1, std::memory_order_relaxed);
        ClosestPoint c;
        const float reach = best.found ? std::min(max_distance, std::sqrt(best.distance2)) : max_distance;
        if (bvh().closest_point(p, reach, c) && c.distance * c.distance < best.distance2) {
            best.distance2 = c.distance * c.distance;
            best.point = c.point;
            best.triangle = c.triangle;
            best.found = true;
        }
    }
    if (!best.found) return false;
    const float distance = std::sqrt(best.distance2);
    if (!(distance <= max_distance)) return false;
    out.point = best.point;
    out.distance = distance;
    out.triangle = best.triangle;
    return true;
}

}  // namespace voxray
