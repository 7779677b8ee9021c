// Connected regions of one phase of a volume, as runs along x: the voids (value <= iso, NaN
// voxels too) or the inclusions (value > a second threshold). 6-connectivity: two voxels of the
// phase belong together when they share a face. The trilinear iso-surface separates voxels that
// meet only at an edge or a corner unless the face's saddle joins them, so face-connectivity
// counts a pore that touches the outside only diagonally as enclosed; see docs/porosity.md.
//
// Labelling is linear in the voxels: runs of each row are found in parallel, then joined with
// the overlapping runs of the row below and the slice below by union-find. Components are
// numbered in scan order (z slowest, then y, then x of the first voxel), whatever the thread
// count. The runs take 12 bytes per run, not per voxel, so a 512^3 scan needs no label volume.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

class Volume;

enum class Phase {
    below,  // value <= threshold, or NaN: the voids (air in a CT is dark)
    above,  // value > threshold: the inclusions (denser than the part)
};

// True when `value` belongs to the phase.
inline bool in_phase(float value, float threshold, Phase phase) {
    return phase == Phase::below ? !(value > threshold) : value > threshold;
}

struct PhaseRun {
    int32_t x0 = 0, x1 = 0;  // voxels [x0, x1) of the row
    uint32_t component = 0;
};

inline constexpr uint32_t kNoComponent = std::numeric_limits<uint32_t>::max();

struct PhaseLabels {
    Vec3i dims{0};
    Phase phase = Phase::below;
    float threshold = 0;
    std::vector<uint64_t> row_begin;  // row r = j + dims.y * k: runs[row_begin[r] .. row_begin[r + 1])
    std::vector<PhaseRun> runs;
    // Per component:
    std::vector<uint8_t> touches_boundary;  // a voxel on a face of the grid: open to the outside
    std::vector<uint64_t> voxels;
    std::vector<Vec3i> lo, hi;              // index bounding box, inclusive

    uint32_t components() const { return uint32_t(voxels.size()); }
    bool row_empty(int j, int k) const {
        const size_t r = size_t(j) + size_t(dims.y) * size_t(k);
        return row_begin[r] == row_begin[r + 1];
    }
    // The component of every voxel of row (j, k), kNoComponent outside the phase; `row` holds dims.x.
    void fill_row(int j, int k, uint32_t* row) const;
};

PhaseLabels label_phase(const Volume& volume, float threshold, Phase phase);

}  // namespace voxray
