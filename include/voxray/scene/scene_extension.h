// Sections of a scene file that another program reads: `voxray mill` keeps its [mill] and
// [[tool]] tables in the same file as the part's [[csg]]/[[mesh]], camera and lights. The scene
// parser accepts the extension's top-level keys and hands it the whole root table (after --set
// overrides), so its errors cite file:line:col like the scene's own.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "voxray/scene/scene_desc.h"

namespace voxray {

struct SceneExtension {
    std::vector<std::string> keys;  // top-level keys it reads, e.g. {"mill", "tool"}
    std::function<void(const toml::table& root, const std::string& path)> parse;
};

SceneDesc parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides,
                      const SceneExtension& extension);
SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides,
                          const SceneExtension& extension);

}  // namespace voxray
