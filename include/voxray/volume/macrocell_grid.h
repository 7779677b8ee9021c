// Bounds of the reconstructed field over coarse cells, for empty-space skipping (the ray caster)
// and majorants (the path tracer). A cell of size C covers index range [c*C, (c+1)*C] on each
// axis, and [min, max] bounds every value the volume's reconstruction filter can return at a
// point of that range -- not just the voxels in it:
//   nearest, trilinear      the voxels of [c*C, (c+1)*C] (both ends: trilinear samples are convex
//                           combinations of exactly those voxels)
//   tricubic B-spline       the voxels of [c*C - 1, (c+1)*C + 1] (the 4-tap support reaches one
//                           voxel further; non-negative weights keep it a convex combination),
//                           or with prefilter the B-spline coefficients over that range
//   Catmull-Rom             that range widened by 0.4766 (max - min) on both sides: the filter
//                           has negative lobes, up to (1.25^3 - 1) / 2 of the weight
// so a classifier that is transparent over [min, max] is transparent at every sample in the
// cell. NaN voxels are ignored. tests/unit/volume/macrocell_bounds_test.cpp samples every filter
// at random points of every cell against these bounds.
#pragma once

#include <functional>
#include <vector>

#include "voxray/core/math.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

struct SamplingData;

class MacrocellGrid {
public:
    static constexpr int kCellSize = 8;  // the ray caster's cells; the path tracer's majorants choose their own
    // The DVR marcher's second level inside each macrocell (integrator/ray_march.h FineCells).
    static constexpr int kFineCellSize = 4;
    static_assert(kCellSize % kFineCellSize == 0, "fine cells tile a macrocell");
    // The negative weight a Catmull-Rom tensor filter can carry: per axis |w0| + |w3| <= 1/8,
    // so sum |w| <= 1.25^3 and the negative part is at most (1.25^3 - 1) / 2.
    static constexpr float kCatmullRomOvershoot = 0.4765625f;

    MacrocellGrid() = default;
    // Parallel over cell slabs. `data` holds the prefiltered coefficients when the sampling
    // asks for them (prepare_sampling).
    explicit MacrocellGrid(const Volume& volume, const SamplingDesc& sampling = {}, const SamplingData* data = nullptr,
                           int cell_size = kCellSize);

    int cell_size() const { return m_cell_size; }

    const Vec3i& cells() const { return m_cells; }
    size_t cell_index(int x, int y, int z) const {
        return (size_t(z) * size_t(m_cells.y) + size_t(y)) * size_t(m_cells.x) + size_t(x);
    }
    size_t cell_count() const { return m_min.size(); }
    float min(size_t cell) const { return m_min[cell]; }
    float max(size_t cell) const { return m_max[cell]; }

    // One flag per cell: does the classifier give any opacity in [min, max]? Rebuilt whenever
    // the classification changes; `max_alpha(lo, hi)` is the classifier's bound.
    template <class MaxAlpha>
    std::vector<uint8_t> occupancy(MaxAlpha&& max_alpha) const {
        std::vector<uint8_t> occ(m_min.size());
        for (size_t c = 0; c < occ.size(); ++c)
            occ[c] = m_min[c] <= m_max[c] && max_alpha(m_min[c], m_max[c]) > 0.f ? 1 : 0;
        return occ;
    }

    size_t size_bytes() const { return (m_min.size() + m_max.size()) * sizeof(float); }

    // The occupancy a grid of `cell_size` would give, without keeping its bounds (the DVR scan's
    // small cells: a float pair per 8 voxels is more than the flags are worth). Same cells,
    // bounds and flags as MacrocellGrid(volume, sampling, data, cell_size).occupancy(max_alpha).
    // With `only`, the cells it rejects are left empty without reading their voxels (the scan's
    // cells inside fine cells already known to be empty).
    static std::vector<uint8_t> occupancy(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data,
                                          int cell_size, const std::function<float(float, float)>& max_alpha,
                                          const std::function<bool(const Vec3i& cell)>& only = {});
    // The cells per axis of a grid of `cell_size` over `dims` voxels.
    static Vec3i cells_for(const Vec3i& dims, int cell_size);

private:
    // Calls cell(index, min, max) for every cell, parallel over slabs of cells.
    static void for_each_cell_bounds(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data,
                                     int cell_size, const std::function<void(size_t, float, float)>& cell,
                                     const std::function<bool(const Vec3i& cell)>& only = {});

    Vec3i m_cells{0};
    int m_cell_size = kCellSize;
    std::vector<float> m_min, m_max;
};

}  // namespace voxray
