#pragma once

#include <string>

#include <toml++/toml.h>

namespace voxray::scene {

// Applies one "key.path=value" (--set). Array entries are addressed by index ("volume.0.step");
// an array of one entry may omit it ("volume.step").
void apply_override(toml::table& root, const std::string& assignment);

}  // namespace voxray::scene
