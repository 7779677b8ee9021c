// Writing a volume as an OpenVDB file (docs/openvdb.md): one FloatGrid whose linear transform
// is the volume's geometry (voxel centre (i,j,k) -> origin + direction * spacing * (i,j,k)),
// sparse: voxels equal to the background (tolerance 0) are inactive. Read back by read_volume.
#pragma once

#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

enum class VdbGridClass {
    fog_volume,  // a density; inactive voxels are `background`
    level_set,   // a signed distance in world units (mm), negative inside; inactive voxels are
                 // +background outside and -background inside (OpenVDB's narrow band)
};

struct VdbWriteOptions {
    std::string grid_name = "density";
    VdbGridClass grid_class = VdbGridClass::fog_volume;
    // Fog: the value of inactive voxels (0). Level set: the half width of the narrow band; <= 0
    // takes the largest |value| of the volume (a voxelized SDF is clamped to +-its band).
    double background = 0.0;
};

// Writes `volume` (any voxel type, converted to float) atomically: a temporary beside `path`,
// renamed over it when complete. Throws voxray::Error naming `path`.
void write_vdb(const Volume& volume, const std::string& path, const VdbWriteOptions& options = {});

}  // namespace voxray
