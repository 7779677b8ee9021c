// The affine transform of a scene object: `matrix` (16 numbers, row-major, last row 0 0 0 1)
// or any of `scale` (number or 3), `rotate` (degrees about x, then y, then z) and `translate`
// (3), applied in that order: world = T * Rz * Ry * Rx * S * object. Callers list the keys
// kTransformKeys among their table's known keys.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxray/core/math.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

inline const std::vector<std::string> kTransformKeys = {"matrix", "scale", "rotate", "translate"};

// Empty when the table names no transform key.
std::optional<Mat4d> parse_transform(TableReader& r);

// Millimetres per unit: "mm" 1, "cm" 10, "m" 1000, "in" 25.4 (did-you-mean on anything else).
double parse_units(TableReader& r, const char* key = "units");

}  // namespace voxray::scene
