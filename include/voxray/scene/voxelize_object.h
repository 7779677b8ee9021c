// A scene's [[csg]] or [[mesh]] by name, voxelized (seed 003 §3.1): what [volume.voxelize]
// draws, and what `voxray mill` compares the cut stock with.
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"

namespace voxray {

// Throws (at source.loc, with a did-you-mean) when no solid or mesh has that name. Reader
// warnings (an open mesh, ...) are appended to `warnings`.
Volume voxelize_scene_object(const SceneDesc& desc, const VoxelizeSource& source, std::vector<std::string>& warnings);

}  // namespace voxray
