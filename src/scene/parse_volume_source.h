// The keys that say where a volume's data comes from -- file (with [*.raw]), [*.phantom] or
// [*.voxelize], translate, the manipulation filters and the sampling keys -- shared by
// [[volume]] and [[field]] (src/scene/parse_scene.cpp, parse_fields.cpp).
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

// `file` relative to the scene file's folder; unchanged for absolute paths and in-memory scenes.
std::string resolve_path(const std::string& scene_path, const std::string& file);

// The keys parse_volume_source reads.
const std::vector<std::string>& volume_source_keys();

// Reads the source keys of table `r` into v (file, raw, phantom, voxelize, translate, filters,
// sampling) and sets v.data_key. `section` names the table in messages ("volume", "field").
void parse_volume_source(TableReader& r, const std::string& scene_path, VolumeDesc& v, const char* section);

}  // namespace voxray::scene
