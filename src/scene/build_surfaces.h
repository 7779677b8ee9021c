#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/surface/surface_scene.h"

namespace voxray {

// Object ids start at `first_object_id` (volumes take the ids before it). Reader warnings are
// appended to `warnings`.
SurfaceScene build_surfaces(const SceneDesc& desc, uint32_t first_object_id, std::vector<std::string>& warnings);

}  // namespace voxray
