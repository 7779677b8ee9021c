// Volume overlap of a compare: the mesh voxelized on the volume's own grid (binary, majority
// vote of ray parity) against the voxels whose value is above the iso value. Only the grid's part
// around the mesh is voxelized; material elsewhere counts as missing.
#pragma once

#include <cstdint>

#include "voxray/surface/mesh_bvh.h"
#include "voxray/volume/volume.h"

namespace voxray {

struct VolumeOverlap {
    double dice = 0, jaccard = 0;
    double mesh_mm3 = 0, volume_mm3 = 0;  // inside the mesh; above iso
    double excess_mm3 = 0;                // inside the mesh, not above iso
    double missing_mm3 = 0;               // above iso, not inside the mesh
    double voxel_mm3 = 0;
};

// `material_below`: material is value < iso (a signed distance negative inside, a mould).
VolumeOverlap volume_overlap(const Volume& volume, double iso, const MeshBvh& mesh, bool material_below = false);

}  // namespace voxray
