// The SIMD kernel of OccupiedSamples, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "volume/simd/occupied_samples.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/simd/lanes-inl.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#include "voxray/volume/occupied_samples.h"

// Defined once, before the per-target namespaces (this file is included once per target).
#ifndef VOXRAY_OCCUPIED_SAMPLES_GRID
#define VOXRAY_OCCUPIED_SAMPLES_GRID
namespace voxray {
struct ScanGrid {
    const uint8_t* distance;  // OccupiedSamples::distances()
    int cx, cy, cz;           // cells per axis
    int nx, ny, nz;           // voxels per axis
    int shift;                // log2 of the cell size
};

}  // namespace voxray
#endif

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One axis of the cell a point's reconstruction reads: Sampler's cell min(int(clamp(x, 0, n - 1)),
// n - 2), then the occupancy cell holding it, min(voxel >> shift, cells - 1). For x >= 0 that is
// min(int(x / C), (n - 2) >> shift, cells - 1) (floor(floor(x) / C) = floor(x / C)), and x / C is
// exact (C a power of two); a negative x truncates to 0 or below, where max(0) puts it: four
// operations where the clamps in that order take six.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> CellOf(DF df, VF x, int n, int cells, int shift) {
    const hn::RebindToSigned<DF> di;
    const auto c = TruncateToIndex(df, hn::Mul(x, hn::Set(df, 1.f / float(1 << shift))));
    return hn::Min(hn::Max(c, hn::Zero(di)), hn::Set(di, std::min((n - 2) >> shift, cells - 1)));
}

// The vector of the ray's points from index k on: t_k = (k + jitter) dt as the walk computes it
// (float(k) + i is exact for the k a ray has), which of them exist (t <= t1), their positions,
// and the distance byte of each one's cell, read with one gather.
template <class DF, class VF = hn::Vec<DF>, class VI = hn::Vec<hn::RebindToSigned<DF>>>
HWY_INLINE VI PointsAt(DF df, const ScanGrid& g, const OccupiedSamples::Ray& ray, long long k, VF& t, hn::Mask<DF>& valid,
                       VF& x, VF& y, VF& z) {
    const hn::RebindToSigned<DF> di;
    t = hn::Mul(hn::Add(hn::Add(hn::Set(df, float(k)), hn::Iota(df, 0.f)), hn::Set(df, ray.jitter)), hn::Set(df, ray.dt));
    valid = hn::Le(t, hn::Set(df, ray.t1));
    x = hn::MulAdd(t, hn::Set(df, ray.d.x), hn::Set(df, ray.o.x));
    y = hn::MulAdd(t, hn::Set(df, ray.d.y), hn::Set(df, ray.o.y));
    z = hn::MulAdd(t, hn::Set(df, ray.d.z), hn::Set(df, ray.o.z));
    const auto at = hn::Add(hn::Add(hn::Mul(CellOf(df, z, g.nz, g.cz, g.shift), hn::Set(di, g.cx * g.cy)),
                                      hn::Mul(CellOf(df, y, g.ny, g.cy, g.shift), hn::Set(di, g.cx))),
                              CellOf(df, x, g.nx, g.cx, g.shift));
    return hn::And(hn::GatherOffset(di, reinterpret_cast<const int32_t*>(g.distance), at), hn::Set(di, 0xFF));
}

// A leap from a point in a cell at distance L >= 2: every point within (L - 1) C voxels of it
// along each axis lies in a cell within L - 1 of its own, so empty. The ray moves max_i |d_i|
// voxels per millimetre along its fastest axis; one voxel is kept back against the rounding of
// t and of the points. leap(L) is the number of points to pass over (0 below 2).
struct Leap {
    float points_per_voxel, cell;
    Leap(const ScanGrid& g, const OccupiedSamples::Ray& ray) : cell(float(1 << g.shift)) {
        const float fastest = std::max(std::max(std::abs(ray.d.x), std::abs(ray.d.y)), std::abs(ray.d.z));
        points_per_voxel = fastest > 0.f ? 1.f / (fastest * ray.dt) : 0.f;
    }
    long long operator()(int L) const { return L >= 2 ? (long long)((float(L - 1) * cell - 1.f) * points_per_voxel) : 0; }
};

bool ScanOccupied(const ScanGrid& grid, const OccupiedSamples::Ray& ray_in, long long& k_io, OccupiedSamples::Points& out) {
    // Locals, not the references: the stores into `out` could alias them, and the compiler would
    // reload k, the ray and the grid after every vector's stores.
    const ScanGrid g = grid;
    const OccupiedSamples::Ray ray = ray_in;
    long long k = k_io;
    const hn::CappedTag<float, OccupiedSamples::kBatch> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    const Leap leap(g, ray);
    int n = out.n;
    while (n < OccupiedSamples::kBatch) {
        hn::Vec<decltype(df)> t, x, y, z;
        hn::Mask<decltype(df)> valid;
        const auto distance = PointsAt(df, g, ray, k, t, valid, x, y, z);
        const auto take = hn::And(valid, hn::RebindMask(df, hn::Eq(distance, hn::Zero(di))));
        // Stored whatever the count: a branch on it would be mispredicted at every other vector
        // near a surface, and the next vector's gather would wait for this one's.
        hn::StoreU(hn::Compress(t, take), df, out.t + n);
        hn::StoreU(hn::Compress(x, take), df, out.x + n);
        hn::StoreU(hn::Compress(y, take), df, out.y + n);
        hn::StoreU(hn::Compress(z, take), df, out.z + n);
        n += int(hn::CountTrue(df, take));
        k += lanes;
        if (!hn::AllTrue(df, valid)) {
            out.n = n;
            k_io = k;
            return false;
        }
        k += leap(hn::ExtractLane(distance, size_t(lanes - 1)));
    }
    out.n = n;
    k_io = k;
    return true;
}

// The first point from k on whose cell is within `margin` of an occupied one (near) or beyond it
// (!near), or a k past the ray's end.
long long SeekOccupied(const ScanGrid& g, const OccupiedSamples::Ray& ray, long long k, int margin, bool near) {
    const hn::CappedTag<float, OccupiedSamples::kBatch> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    const Leap leap(g, ray);
    const auto beyond = hn::Set(di, margin + 1);
    for (;;) {
        hn::Vec<decltype(df)> t, x, y, z;
        hn::Mask<decltype(df)> valid;
        const auto distance = PointsAt(df, g, ray, k, t, valid, x, y, z);
        const auto close = hn::RebindMask(df, hn::Lt(distance, beyond));
        const intptr_t first = hn::FindFirstTrue(df, hn::And(valid, near ? close : hn::Not(close)));
        if (first >= 0) return k + first;
        if (!hn::AllTrue(df, valid)) return k + lanes;  // past the end: the caller clamps to last_index + 1
        k += lanes;
        // Looking for a near point: the scan's leap with the margin taken off the distance, so
        // the points leapt over are as far from occupied cells as the ones looked at.
        if (near) k += leap(hn::ExtractLane(distance, size_t(lanes - 1)) - margin);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(ScanOccupied);
HWY_EXPORT(SeekOccupied);

namespace {

// Two raster passes of the 26-neighbour chamfer with unit weights, exact for the chessboard
// metric (Rosenfeld & Pfaltz, "Distance functions on digital pictures", 1968): the forward pass
// takes the 13 neighbours already visited in x-fastest order, the backward pass the other 13.
void chessboard_distances(const Vec3i& cells, uint8_t* d) {
    const int nx = cells.x, ny = cells.y, nz = cells.z;
    auto at = [&](int x, int y, int z) -> uint8_t& { return d[(size_t(z) * size_t(ny) + size_t(y)) * size_t(nx) + size_t(x)]; };
    auto pass = [&](int sign) {
        for (int zi = 0; zi < nz; ++zi)
            for (int yi = 0; yi < ny; ++yi)
                for (int xi = 0; xi < nx; ++xi) {
                    const int x = sign > 0 ? xi : nx - 1 - xi, y = sign > 0 ? yi : ny - 1 - yi, z = sign > 0 ? zi : nz - 1 - zi;
                    int best = at(x, y, z);
                    if (best <= 1) continue;
                    for (int dz = -1; dz <= 0; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                // The neighbours before (x, y, z) in this pass's order.
                                if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))) continue;
                                const int qx = x + sign * dx, qy = y + sign * dy, qz = z + sign * dz;
                                if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny || qz >= nz) continue;
                                best = std::min(best, int(at(qx, qy, qz)) + 1);
                            }
                    at(x, y, z) = uint8_t(std::min(best, 255));
                }
    };
    pass(+1);
    pass(-1);
}

}  // namespace

bool OccupiedSamples::fits(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims) {
    return cells.x >= 1 && cells.y >= 1 && cells.z >= 1 && occupied.size() == size_t(cells.x) * size_t(cells.y) * size_t(cells.z) &&
           cell_size > 0 && (cell_size & (cell_size - 1)) == 0 && dims.x >= 2 && dims.y >= 2 && dims.z >= 2 &&
           double(cells.x) * cells.y * cells.z < 2147483000.0;  // cell indices are 32-bit lanes
}

OccupiedSamples::OccupiedSamples(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims)
    : m_cells(cells), m_dims(dims) {
    if (!fits(occupied, cells, cell_size, dims)) return;
    while ((1 << m_shift) < cell_size) ++m_shift;
    m_count = occupied.size();
    m_distance.assign(m_count + sizeof(int32_t), 0);
    for (size_t c = 0; c < m_count; ++c) m_distance[c] = occupied[c] ? 0 : 255;
    chessboard_distances(cells, m_distance.data());
}

OccupiedSamples::OccupiedSamples(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims,
                                 const OccupiedSamples& coarse)
    : m_cells(cells), m_dims(dims) {
    if (!fits(occupied, cells, cell_size, dims) || coarse.empty() || coarse.m_dims != dims || coarse.cell_size() <= cell_size ||
        coarse.cell_size() % cell_size != 0)
        return;
    while ((1 << m_shift) < cell_size) ++m_shift;
    m_count = occupied.size();
    m_distance.assign(m_count + sizeof(int32_t), 0);
    // A coarse cell at distance D >= 1 has no occupied coarse cell within D - 1 of it, so its
    // fine cells have no occupied fine cell within (D - 1) R of them (R fine cells per coarse
    // one): their distance is at least (D - 1) R + 1. An empty fine cell in an occupied coarse
    // cell is at least 1 away.
    const int R = coarse.cell_size() / cell_size;
    const Vec3i cc = coarse.m_cells;
    tbb::parallel_for(0, cells.z, [&](int z) {
        for (int y = 0; y < cells.y; ++y)
            for (int x = 0; x < cells.x; ++x) {
                const size_t c = (size_t(z) * size_t(cells.y) + size_t(y)) * size_t(cells.x) + size_t(x);
                const size_t parent = (size_t(std::min(z / R, cc.z - 1)) * size_t(cc.y) + size_t(std::min(y / R, cc.y - 1))) *
                                          size_t(cc.x) +
                                      size_t(std::min(x / R, cc.x - 1));
                const int D = coarse.m_distance[parent];
                m_distance[c] = occupied[c] ? 0 : uint8_t(std::min(255, D == 0 ? 1 : (D - 1) * R + 1));
            }
    });
}

bool OccupiedSamples::operator()(const Ray& ray, long long& k, Points& out) const {
    const ScanGrid g{m_distance.data(), m_cells.x, m_cells.y, m_cells.z, m_dims.x, m_dims.y, m_dims.z, m_shift};
    return HWY_DYNAMIC_DISPATCH(ScanOccupied)(g, ray, k, out);
}

long long OccupiedSamples::first_near_occupied(const Ray& ray, long long k, int margin) const { return seek(ray, k, margin, true); }
long long OccupiedSamples::first_far_from_occupied(const Ray& ray, long long k, int margin) const { return seek(ray, k, margin, false); }

long long OccupiedSamples::seek(const Ray& ray, long long k, int margin, bool near) const {
    const long long end = last_index(ray) + 1;
    if (k >= end) return end;
    const ScanGrid g{m_distance.data(), m_cells.x, m_cells.y, m_cells.z, m_dims.x, m_dims.y, m_dims.z, m_shift};
    return std::min(HWY_DYNAMIC_DISPATCH(SeekOccupied)(g, ray, k, std::max(margin, 0), near), end);
}

long long OccupiedSamples::last_index(const Ray& ray) {
    const float estimate = ray.t1 / ray.dt - ray.jitter;
    if (!(std::abs(estimate) < 1e15f)) return estimate > 0.f ? (1LL << 50) : -(1LL << 50);
    auto t_of = [&](long long k) { return (float(k) + ray.jitter) * ray.dt; };
    long long k = (long long)std::floor(estimate);
    while (t_of(k + 1) <= ray.t1) ++k;
    while (!(t_of(k) <= ray.t1)) --k;
    return k;
}

void OccupiedSamples::Points::drop_front(int count) {
    const int rest = n - count;
    if (rest > 0 && count == kBatch) {
        // The marcher's case, a batch taken: the rest fits one fixed-size copy (no memmove call).
        static_assert(kCapacity == 2 * kBatch, "the rest of a batch lies within one batch");
        for (float* v : {t, x, y, z})
            for (int i = 0; i < kBatch; ++i) v[i] = v[i + kBatch];
    } else if (rest > 0) {
        std::memmove(t, t + count, sizeof(float) * size_t(rest));
        std::memmove(x, x + count, sizeof(float) * size_t(rest));
        std::memmove(y, y + count, sizeof(float) * size_t(rest));
        std::memmove(z, z + count, sizeof(float) * size_t(rest));
    }
    n = std::max(rest, 0);
}

}  // namespace voxray
#endif  // HWY_ONCE
