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

// The length units a mesh may be in, and millimetres per unit: "mm" 1, "cm" 10, "m" 1000,
// "in" 25.4; nullopt for any other name. Shared by the scene's `units` and `--mesh-units`.
const std::vector<std::string>& unit_names();
std::optional<double> mm_per_unit(const std::string& name);

// The table's units key through mm_per_unit (did-you-mean on anything else); "mm" when absent.
double parse_units(TableReader& r, const char* key = "units");

}  // namespace voxray::scene
