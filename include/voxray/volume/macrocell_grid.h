// Min/max of the voxel values over coarse cells, for empty-space skipping. A cell of size C
// covers index range [c*C, (c+1)*C] on each axis (both ends: trilinear samples inside the cell
// are convex combinations of exactly those voxels), so a classifier that is transparent over
// [min, max] is transparent for every sample in the cell. NaN voxels are ignored.
#pragma once

#include <vector>

#include "voxray/core/math.h"
#include "voxray/volume/volume.h"

namespace voxray {

class MacrocellGrid {
public:
    static constexpr int kCellSize = 8;

    MacrocellGrid() = default;
    explicit MacrocellGrid(const Volume& volume);  // parallel over cell slabs

    const Vec3i& cells() const { return m_cells; }
    size_t cell_index(int x, int y, int z) const {
        return (size_t(z) * size_t(m_cells.y) + size_t(y)) * size_t(m_cells.x) + size_t(x);
    }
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

private:
    Vec3i m_cells{0};
    std::vector<float> m_min, m_max;
};

}  // namespace voxray
