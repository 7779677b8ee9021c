#include "voxray/volume/macrocell_grid.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

// Min/max of `data` (x fastest, dims) over the voxel box [lo, hi] (inclusive, clamped to the grid).
template <class T>
void box_range(const T* data, const Vec3i& dims, Vec3i lo, Vec3i hi, float& out_lo, float& out_hi) {
    lo = glm::max(lo, Vec3i(0));
    hi = glm::min(hi, dims - 1);
    float a = std::numeric_limits<float>::infinity(), b = -a;
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j) {
            const T* row = data + (size_t(k) * size_t(dims.y) + size_t(j)) * size_t(dims.x);
            for (int i = lo.x; i <= hi.x; ++i) {
                const float v = float(row[i]);
                if constexpr (std::is_floating_point_v<T>)
                    if (std::isnan(v)) continue;
                a = std::min(a, v);
                b = std::max(b, v);
            }
        }
    out_lo = a;
    out_hi = b;
}

}  // namespace

MacrocellGrid::MacrocellGrid(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data, int cell_size)
    : m_cell_size(std::max(1, cell_size)) {
    const Vec3i dims = volume.dims();
    const int C = m_cell_size;
    // Cells cover sample intervals, of which there are dims-1 per axis (at least one cell).
    auto count = [&](int n) { return std::max(1, (n - 1 + C - 1) / C); };
    m_cells = Vec3i(count(dims.x), count(dims.y), count(dims.z));
    const size_t n = size_t(m_cells.x) * m_cells.y * m_cells.z;
    m_min.assign(n, std::numeric_limits<float>::infinity());
    m_max.assign(n, -std::numeric_limits<float>::infinity());

    const bool cubic = sampling.reconstruction == Reconstruction::tricubic_bspline ||
                       sampling.reconstruction == Reconstruction::catmull_rom;
    const int margin = cubic ? 1 : 0;  // voxels the filter reads beyond the cell
    // The prefiltered spline is a convex combination of its coefficients, not of the voxels.
    const float* coefficients = sampling.reconstruction == Reconstruction::tricubic_bspline && sampling.prefilter && data &&
                                        !data->coefficients.empty()
                                    ? data->coefficients.data()
                                    : nullptr;
    const float overshoot = sampling.reconstruction == Reconstruction::catmull_rom ? kCatmullRomOvershoot : 0.f;

    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* voxels = volume.data<T>();
        tbb::parallel_for(0, m_cells.z, [&](int cz) {
            for (int cy = 0; cy < m_cells.y; ++cy)
                for (int cx = 0; cx < m_cells.x; ++cx) {
                    const Vec3i lo = Vec3i(cx, cy, cz) * C - margin, hi = Vec3i(cx, cy, cz) * C + C + margin;
                    float a, b;
                    if (coefficients) box_range(coefficients, dims, lo, hi, a, b);
                    else box_range(voxels, dims, lo, hi, a, b);
                    if (overshoot > 0.f && a <= b) {
                        const float w = overshoot * (b - a);
                        a -= w;
                        b += w;
                    }
                    const size_t c = cell_index(cx, cy, cz);
                    m_min[c] = a;
                    m_max[c] = b;
                }
        });
    });
}

}  // namespace voxray
