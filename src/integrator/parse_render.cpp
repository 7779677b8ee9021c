// [render] -> RenderDesc.
#include "voxray/integrator/render_desc.h"

#include "voxray/scene/toml_reader.h"

namespace voxray {

RenderDesc parse_render_desc(const toml::table& table, const std::string& file) {
    scene::TableReader r(table, file, "[render]", {"mode", "aov_threshold"});
    RenderDesc render;
    if (auto v = r.choice("mode", {"dvr"})) render.mode = RayMode::dvr;
    if (auto v = r.number("aov_threshold", 1e-6, 1.0)) render.aov_threshold = float(*v);
    r.finish();
    return render;
}

}  // namespace voxray
