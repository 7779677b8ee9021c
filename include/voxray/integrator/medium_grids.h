// What the path tracer needs built for a volume, made by build_scene only for mode = "path"
// ("model no more than a scene needs"): the medium classifier, the majorant grid -- per
// macrocell an upper bound of sigma_t, walked by DDA so that empty space costs nothing and
// delta/ratio tracking stay unbiased -- and, for classification = "pre", sigma_t at every voxel.
//
// The majorant of a cell is the classifier's bound over the cell's value range, and that range
// covers the reconstruction filter's support (volume/macrocell_grid.h), so it bounds sigma_t at
// every point the filter can be asked about in the cell. For "pre" the sigma_t voxels get their
// own macrocell ranges, with the same filter. tests/unit/medium/majorant_test.cpp samples
// sigma_t against its cell's bound for every filter.
#pragma once

#include <memory>
#include <vector>

#include "voxray/classify/medium_classifier.h"
#include "voxray/core/math.h"
#include "voxray/volume/macrocell_grid.h"
#include "voxray/volume/volume.h"

namespace voxray {

class MajorantGrid {
public:
    MajorantGrid() = default;
    // cell_size: voxels per cell edge; cell c covers index range [c C, (c + 1) C] per axis.
    MajorantGrid(Vec3i cells, int cell_size, std::vector<float> sigma_max);

    const Vec3i& cells() const { return m_cells; }
    int cell_size() const { return m_cell_size; }
    size_t cell_index(int x, int y, int z) const {
        return (size_t(z) * size_t(m_cells.y) + size_t(y)) * size_t(m_cells.x) + size_t(x);
    }
    float operator[](size_t cell) const { return m_sigma_max[cell]; }
    // Proximity (Cohen & Sheffer 1994): for an empty cell (bound 0), the Chebyshev distance in
    // cells to the nearest cell with material, capped at 255; 0 for cells with material. Every
    // cell within distance run - 1 of an empty cell is empty too, so a ray may jump through
    // that cube of cells in one step.
    uint8_t empty_run(size_t cell) const { return m_empty_run[cell]; }
    float max() const { return m_max; }  // over all cells
    size_t size_bytes() const { return m_sigma_max.size() * sizeof(float) + m_empty_run.size(); }

private:
    Vec3i m_cells{0};
    int m_cell_size = MacrocellGrid::kCellSize;
    std::vector<float> m_sigma_max;
    std::vector<uint8_t> m_empty_run;
    float m_max = 0.f;
};

struct MediumGrids {
    MediumClassifier classifier;
    MajorantGrid majorants;
    // classification = "pre": sigma_t (per mm, density scale applied) at each voxel, on the
    // volume's grid, with the prefiltered coefficients its filter may need; empty otherwise.
    std::shared_ptr<const Volume> sigma_volume;
    std::shared_ptr<const struct SamplingData> sigma_sampling_data;
    size_t size_bytes() const;
};

struct VolumeObject;
struct MediumDesc;

// For obj (its classification, macrocells and sampling already built), with cells of
// desc.majorant_cell voxels. `field_ranges`: with a multifield opacity field, the field's value
// range per macrocell of obj (scene/build_fields.h; the majorants then use those cells), else
// null. Throws voxray::Error (at desc.loc) for a choice the medium cannot take.
MediumGrids build_medium_grids(const VolumeObject& obj, const MediumDesc& desc, const std::vector<Vec2f>* field_ranges);

}  // namespace voxray
