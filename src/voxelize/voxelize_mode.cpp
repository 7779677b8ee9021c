// The voxelization modes by name: kept apart from the voxelizer so that the scene parser (and its
// fuzzer) can read [volume.voxelize] without linking Embree.
#include "voxray/voxelize/voxelize.h"

namespace voxray {

const char* voxelize_mode_name(VoxelizeMode m) {
    switch (m) {
        case VoxelizeMode::binary: return "binary";
        case VoxelizeMode::antialiased: return "antialiased";
        case VoxelizeMode::sdf: return "sdf";
    }
    return "binary";
}

bool parse_voxelize_mode(const std::string& name, VoxelizeMode& out) {
    for (VoxelizeMode m : {VoxelizeMode::binary, VoxelizeMode::antialiased, VoxelizeMode::sdf})
        if (name == voxelize_mode_name(m)) {
            out = m;
            return true;
        }
    return false;
}

}  // namespace voxray
