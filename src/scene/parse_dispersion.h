// material.ior as a table: a dispersive glass (shading/bsdf/dispersion.h).
#pragma once

#include "voxray/scene/toml_reader.h"
#include "voxray/shading/bsdf/dispersion.h"

namespace voxray::scene {

// Exactly one of cauchy = [A, B(, C)], sellmeier = { b = [B1, B2, B3], c = [C1, C2, C3] } or
// glass = "BK7" | "fused silica"; the index must stay in (1, 10] over 380-780 nm.
Dispersion parse_dispersion(TableReader r);

}  // namespace voxray::scene
