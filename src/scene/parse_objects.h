// Scene keys of two-level rendering in a [[volume]] (seed 001): `labels` and the
// [[volume.object]] tables (src/scene/parse_objects.cpp; docs/scene-format.md, ## Two-level
// rendering).
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

// The [[volume]] keys this parser reads.
const std::vector<std::string>& object_volume_keys();

// Reads `labels` (resolved against `scene_dir`) and every [[volume.object]] of the volume `r`.
void parse_objects(TableReader& r, const std::string& scene_dir, VolumeDesc& volume);

}  // namespace voxray::scene
