#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/scene/voxelize_object.h"
#include "voxray/surface/surface_scene.h"

namespace voxray {

// One [[csg]] solid with its mesh operands loaded (units applied) and traced by their BVHs.
std::shared_ptr<const CsgSolid> build_csg_solid(const CsgDesc& c, std::vector<std::string>& warnings);


// The Embree frame scene of the scene's [[mesh]]es and [[csg]] solids. Object ids start at
// `first_object_id` (volumes take the ids before it). Reader warnings are appended to `warnings`.
// Material colours and colour maps are taken into the film's colour mode and working space by
// `to_film` (colour/colour_mode.h; identity for rgb in Rec.709).
SurfaceScene build_surfaces(const SceneDesc& desc, uint32_t first_object_id, std::vector<std::string>& warnings,
                            const FilmColourTransform& to_film = FilmColourTransform{});

}  // namespace voxray
