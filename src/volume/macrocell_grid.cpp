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

Vec3i MacrocellGrid::cells_for(const Vec3i& dims, int cell_size) {
    const int C = std::max(1, cell_size);
    // Cells cover sample intervals, of which there are dims-1 per axis (at least one cell).
    auto count = [&](int n) { return std::max(1, (n - 1 + C - 1) / C); };
    return Vec3i(count(dims.x), count(dims.y), count(dims.z));
}

void MacrocellGrid::for_each_cell_bounds(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data,
                                         int cell_size, const std::function<void(size_t, float, float)>& cell,
                                         const std::function<bool(const Vec3i& cell)>& only) {
    const Vec3i dims = volume.dims();
    const int C = std::max(1, cell_size);
    const Vec3i cells = cells_for(dims, C);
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
        tbb::parallel_for(0, cells.z, [&](int cz) {
            for (int cy = 0; cy < cells.y; ++cy)
                for (int cx = 0; cx < cells.x; ++cx) {
                    if (only && !only(Vec3i(cx, cy, cz))) continue;
                    const Vec3i lo = Vec3i(cx, cy, cz) * C - margin, hi = Vec3i(cx, cy, cz) * C + C + margin;
                    float a, b;
                    if (coefficients) box_range(coefficients, dims, lo, hi, a, b);
                    else box_range(voxels, dims, lo, hi, a, b);
                    if (overshoot > 0.f && a <= b) {
                        const float w = overshoot * (b - a);
                        a -= w;
                        b += w;
                    }
                    cell((size_t(cz) * size_t(cells.y) + size_t(cy)) * size_t(cells.x) + size_t(cx), a, b);
                }
        });
    });
}

MacrocellGrid::MacrocellGrid(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data, int cell_size)
    : m_cells(cells_for(volume.dims(), cell_size)), m_cell_size(std::max(1, cell_size)) {
    const size_t n = size_t(m_cells.x) * m_cells.y * m_cells.z;
    m_min.assign(n, std::numeric_limits<float>::infinity());
    m_max.assign(n, -std::numeric_limits<float>::infinity());
    for_each_cell_bounds(volume, sampling, data, m_cell_size, [&](size_t c, float a, float b) {
        m_min[c] = a;
        m_max[c] = b;
    });
}

std::vector<uint8_t> MacrocellGrid::occupancy(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data,
                                              int cell_size, const std::function<float(float, float)>& max_alpha,
                                              const std::function<bool(const Vec3i& cell)>& only) {
    const Vec3i cells = cells_for(volume.dims(), cell_size);
    std::vector<uint8_t> occ(size_t(cells.x) * cells.y * cells.z, 0);
    for_each_cell_bounds(
        volume, sampling, data, cell_size, [&](size_t c, float a, float b) { occ[c] = a <= b && max_alpha(a, b) > 0.f ? 1 : 0; },
        only);
    return occ;
}

}  // namespace voxray
