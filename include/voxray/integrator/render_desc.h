// What the scene's [render] table chooses: the ray-processing stage (seed 003 §4.5-4.9).
#pragma once

#include <string>

#include <toml++/toml.h>

namespace voxray {

enum class RayMode { dvr };  // the ray-processing modes; docs/scene-format.md lists them

struct RenderDesc {
    RayMode mode = RayMode::dvr;
    float aov_threshold = 0.5f;  // depth/normal AOVs are taken where opacity first reaches this
};

// [render] -> RenderDesc; errors cite file:line:col (src/integrator/parse_render.cpp).
RenderDesc parse_render_desc(const toml::table& table, const std::string& file);

}  // namespace voxray
