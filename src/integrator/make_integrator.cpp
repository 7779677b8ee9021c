#include "dvr.h"
#include "hybrid.h"
#include "modes.h"
#include "path/path_integrator.h"

namespace voxray {

std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette) {
    if (scene.desc.render.mode == RayMode::path) return make_path_integrator(scene, camera, palette);
    if (needs_hybrid_integrator(scene)) return make_hybrid_integrator(scene, camera, palette);
    switch (scene.desc.render.mode) {
        case RayMode::dvr: return make_dvr_integrator(scene, camera, palette);
        case RayMode::mip: return make_mip_integrator(scene, camera, palette);
        case RayMode::minip: return make_minip_integrator(scene, camera, palette);
        case RayMode::sum: return make_sum_integrator(scene, camera, palette);
        case RayMode::average: return make_average_integrator(scene, camera, palette);
        case RayMode::absorption: return make_absorption_integrator(scene, camera, palette);
        case RayMode::isosurface: return make_isosurface_integrator(scene, camera, palette);
        case RayMode::adaptive_dvr: case RayMode::adaptive_additive: return make_adaptive_integrator(scene, camera, palette);
        case RayMode::two_level: return make_two_level_integrator(scene, camera, palette);
        case RayMode::path: break;  // above
    }
    throw Error("unknown render mode");
}

std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera) {
    return make_integrator(scene, camera, scene_palette(scene));
}

}  // namespace voxray
