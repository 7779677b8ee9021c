// Scene keys of multifield classification (seed 004): the [[field]] tables, and the check that
// every field a classifier or another field names exists (src/scene/parse_fields.cpp;
// docs/scene-format.md, ## Multifield classification).
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

// The [[field]] keys.
const std::vector<std::string>& field_keys();

// One [[field]] table.
FieldDesc parse_field(TableReader r, const std::string& scene_path, int index);

// Names are unique across [[volume]]s and [[field]]s; `opacity.field`, `material.field` and
// `from` name one of them (did-you-mean otherwise); derived fields form no cycle.
void check_field_names(const SceneDesc& scene);

}  // namespace voxray::scene
