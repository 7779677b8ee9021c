// Scene keys of the classification stage: [volume.opacity], [volume.material] and [volume.medium].
#pragma once

#include <string>

#include <toml++/toml.h>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/medium.h"
#include "voxray/classify/opacity_classifier.h"
#include "voxray/core/error.h"

namespace voxray {

// `method` picks the classifier (documented in docs/scene-format.md); errors cite file:line:col.
// With `field` given, the table may also hold `field = "name"` (multifield classification: the
// [[field]] the classifier reads); it is stored there with its location, else left empty.
struct ClassifierField {
    std::string name;
    SourceLoc loc;
};
OpacityClassifier parse_opacity_classifier(const toml::table& table, const std::string& file,
                                           ClassifierField* field = nullptr);
LinearMaterial parse_material_classifier(const toml::table& table, const std::string& file,
                                         ClassifierField* field = nullptr);
// [volume.medium]: the path tracer's participating medium (src/classify/parse_medium.cpp).
MediumDesc parse_medium(const toml::table& table, const std::string& file);

}  // namespace voxray
