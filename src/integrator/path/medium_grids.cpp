// The path tracer's per-volume grids (integrator/medium_grids.h): majorants from the macrocell
// value ranges, or from the pre-classified sigma_t voxels.
#include "voxray/integrator/medium_grids.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "voxray/scene/render_scene.h"
#include "voxray/volume/sampler.h"

namespace voxray {

MajorantGrid::MajorantGrid(Vec3i cells, int cell_size, std::vector<float> sigma_max)
    : m_cells(cells), m_cell_size(cell_size), m_sigma_max(std::move(sigma_max)) {
    for (float s : m_sigma_max) m_max = std::max(m_max, s);
    // The Chebyshev distance transform of the cells with material: a forward and a backward
    // pass over the 26-neighbourhood, exact for the max-norm. Beyond the grid counts as empty.
    m_empty_run.assign(m_sigma_max.size(), 255);
    for (size_t c = 0; c < m_sigma_max.size(); ++c)
        if (m_sigma_max[c] > 0.f) m_empty_run[c] = 0;
    auto pass = [&](int sign) {
        const int x0 = sign > 0 ? 0 : m_cells.x - 1, y0 = sign > 0 ? 0 : m_cells.y - 1, z0 = sign > 0 ? 0 : m_cells.z - 1;
        for (int z = z0; z >= 0 && z < m_cells.z; z += sign)
            for (int y = y0; y >= 0 && y < m_cells.y; y += sign)
                for (int x = x0; x >= 0 && x < m_cells.x; x += sign) {
                    uint8_t& d = m_empty_run[cell_index(x, y, z)];
                    for (int dz = -1; dz <= 1; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                // Only neighbours already visited in this pass's order.
                                const int order = (dz * 3 + dy) * 3 + dx;
                                if (sign > 0 ? order >= 0 : order <= 0) continue;
                                const int nx = x + dx, ny = y + dy, nz = z + dz;
                                if (nx < 0 || ny < 0 || nz < 0 || nx >= m_cells.x || ny >= m_cells.y || nz >= m_cells.z) continue;
                                d = std::min<uint8_t>(d, uint8_t(std::min(255, m_empty_run[cell_index(nx, ny, nz)] + 1)));
                            }
                }
    };
    pass(+1);
    pass(-1);
}

size_t MediumGrids::size_bytes() const {
    size_t n = majorants.size_bytes();
    if (sigma_volume) n += sigma_volume->size_bytes();
    if (sigma_sampling_data) n += sigma_sampling_data->coefficients.size() * sizeof(float);
    return n;
}

namespace {

// sigma_t of every voxel's value (density scale applied), as an f32 volume on the same grid.
Volume classify_voxels(const Volume& volume, const MediumClassifier& classifier) {
    Volume sigma(volume.geometry(), VoxelType::f32);
    float* out = sigma.data<float>();
    const Vec3i d = volume.dims();
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* in = volume.data<T>();
        tbb::parallel_for(0, d.z, [&](int k) {
            const size_t begin = size_t(k) * size_t(d.x) * size_t(d.y), end = begin + size_t(d.x) * size_t(d.y);
            for (size_t i = begin; i < end; ++i) out[i] = classifier.sigma_t(float(in[i]));
        });
    });
    sigma.update_range();
    return sigma;
}

}  // namespace

MediumGrids build_medium_grids(const VolumeObject& obj, const MediumDesc& desc, const std::vector<Vec2f>* field_ranges) {
    MediumGrids g;
    g.classifier = MediumClassifier(desc, obj.opacity, obj.opacity_unit_mm);
    // A multifield opacity field's ranges come per macrocell of the drawn volume; otherwise the
    // medium gets value ranges of its own (finer cells: tighter majorants, fewer null collisions).
    const MacrocellGrid own = field_ranges || desc.classification == MediumClassification::pre
                                  ? MacrocellGrid()
                                  : MacrocellGrid(obj.volume, obj.sampling, obj.sampling_data.get(), desc.majorant_cell);
    const MacrocellGrid& cells = field_ranges ? obj.macrocells : own;
    std::vector<float> sigma_max(cells.cell_count(), 0.f);
    Vec3i grid_cells = cells.cells();
    int cell_size = cells.cell_size();
    if (desc.classification == MediumClassification::pre) {
        if (obj.opacity_field >= 0)
            throw Error(desc.loc, "classification = \"pre\" classifies the volume's own voxels; with [volume.opacity] field = ... "
                                  "use classification = \"post\"");
        if (g.classifier.needs_gradient())
            throw Error(desc.loc, "classification = \"pre\" classifies voxel values alone; the opacity classifier depends on "
                                  "the gradient magnitude: use classification = \"post\" or a sigma_t curve");
        Volume sigma = classify_voxels(obj.volume, g.classifier);
        g.sigma_sampling_data = prepare_sampling(sigma, obj.sampling);
        // The sigma voxels' own ranges, widened for the filter like any volume's.
        const MacrocellGrid sigma_cells(sigma, obj.sampling, g.sigma_sampling_data.get(), desc.majorant_cell);
        sigma_max.assign(sigma_cells.cell_count(), 0.f);
        grid_cells = sigma_cells.cells();
        cell_size = sigma_cells.cell_size();
        for (size_t c = 0; c < sigma_max.size(); ++c)
            sigma_max[c] = sigma_cells.min(c) <= sigma_cells.max(c) ? std::max(0.f, sigma_cells.max(c)) : 0.f;
        g.sigma_volume = std::make_shared<const Volume>(std::move(sigma));
    } else {
        for (size_t c = 0; c < sigma_max.size(); ++c) {
            const float lo = field_ranges ? (*field_ranges)[c].x : cells.min(c);
            const float hi = field_ranges ? (*field_ranges)[c].y : cells.max(c);
            sigma_max[c] = g.classifier.max_sigma_t(lo, hi);
        }
    }
    g.majorants = MajorantGrid(grid_cells, cell_size, std::move(sigma_max));
    return g;
}

}  // namespace voxray
