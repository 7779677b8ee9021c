// Which side of the iso value the material lies on. A CT has its material above (bone is
// bright); a signed distance that is negative inside (`voxray voxelize --mode sdf`), an inverted
// scan or a mould has it below, and measuring such a field as if it were a CT reports Dice 0 and
// every deviation with the wrong sign. compare takes the side from --material, or detects it:
//   1. from the mesh: at ~5000 points uniform in its area, the field one and three voxels along
//      the outward normal and against it; where the two straddle the iso value, the inside tells
//      the material's side. A closed mesh's orientation is taken from its signed volume (an inside-out STL
//      counts right); an open one's winding is trusted. A clear majority (>= 80 % of >= 20
//      straddling points) decides;
//   2. otherwise (the mesh is far from the surface: an unknown pose) from the grid's border:
//      the scanned object rarely touches it, so the border's median value tells the outside's
//      side.
#pragma once

#include <cstddef>
#include <string>

#include "voxray/mesh/triangle_mesh.h"
#include "voxray/volume/volume.h"

namespace voxray {

enum class MaterialSide { detect, above, below };

struct Polarity {
    bool material_below = false;
    bool detected = false;              // false: given
    size_t votes_above = 0, votes_below = 0;  // straddling points of each reading
    double border_median = 0;           // the grid border's median value (stored units)
    std::string how;                    // one sentence for the report
};

// `iso` in stored units. `side` given (above/below) is taken as it is, with the evidence still
// counted, so a report can warn when the data disagree with what was given.
Polarity material_polarity(const Volume& volume, const TriangleMesh& mesh, double iso, MaterialSide side);

const char* material_side_name(bool material_below);

// The median of the grid's border voxels (a subsample of the six faces, NaN skipped): the outside
// of a scanned object in most scans. NaN for an all-NaN border.
double grid_border_median(const Volume& volume);

}  // namespace voxray
