// A scene's [[csg]] or [[mesh]] by name, voxelized (seed 003 §3.1): what [volume.voxelize]
// draws, and what `voxray mill` compares the cut stock with.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"

namespace voxray {

// Throws (at source.loc, with a did-you-mean) when no solid or mesh has that name. Reader
// warnings (an open mesh, ...) are appended to `warnings`.
Volume voxelize_scene_object(const SceneDesc& desc, const VoxelizeSource& source, std::vector<std::string>& warnings);

// A [[mesh]]'s triangles in world millimetres (its units and transform applied to a copy): the
// file read, or the in-memory mesh a program gave.
std::shared_ptr<TriangleMesh> scene_mesh_in_world(const MeshDesc& mesh, std::vector<std::string>& warnings);

}  // namespace voxray
