#include "voxray/volume/macrocell_grid.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

namespace voxray {

MacrocellGrid::MacrocellGrid(const Volume& volume) {
    const Vec3i dims = volume.dims();
    const int C = kCellSize;
    // Cells cover sample intervals, of which there are dims-1 per axis (at least one cell).
    auto count = [&](int n) { return std::max(1, (n - 1 + C - 1) / C); };
    m_cells = Vec3i(count(dims.x), count(dims.y), count(dims.z));
    const size_t n = size_t(m_cells.x) * m_cells.y * m_cells.z;
    m_min.assign(n, std::numeric_limits<float>::infinity());
    m_max.assign(n, -std::numeric_limits<float>::infinity());

    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* data = volume.data<T>();
        tbb::parallel_for(0, m_cells.z, [&](int cz) {
            for (int cy = 0; cy < m_cells.y; ++cy)
                for (int cx = 0; cx < m_cells.x; ++cx) {
                    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
                    const int k1 = std::min(cz * C + C, dims.z - 1), j1 = std::min(cy * C + C, dims.y - 1),
                              i1 = std::min(cx * C + C, dims.x - 1);
                    for (int k = cz * C; k <= k1; ++k)
                        for (int j = cy * C; j <= j1; ++j) {
                            const T* row = data + volume.index(0, j, k);
                            for (int i = cx * C; i <= i1; ++i) {
                                float v = float(row[i]);
                                if constexpr (std::is_floating_point_v<T>)
                                    if (std::isnan(v)) continue;
                                lo = std::min(lo, v);
                                hi = std::max(hi, v);
                            }
                        }
                    size_t c = cell_index(cx, cy, cz);
                    m_min[c] = lo;
                    m_max[c] = hi;
                }
        });
    });
}

}  // namespace voxray
