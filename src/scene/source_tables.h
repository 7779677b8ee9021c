// The scene's TOML split into its top-level tables as text (SceneDesc::source_tables).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace voxray::scene {

std::vector<std::pair<std::string, std::string>> source_tables(const toml::table& root);

}  // namespace voxray::scene
