// Scene keys of the classification stage: [volume.opacity] and [volume.material].
#pragma once

#include <string>

#include <toml++/toml.h>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/opacity_classifier.h"

namespace voxray {

// `method` picks the classifier (documented in docs/scene-format.md); errors cite file:line:col.
OpacityClassifier parse_opacity_classifier(const toml::table& table, const std::string& file);
LinearMaterial parse_material_classifier(const toml::table& table, const std::string& file);

}  // namespace voxray
