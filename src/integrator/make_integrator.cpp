#include "dvr.h"
#include "hybrid.h"
#include "modes.h"

namespace voxray {

std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera) {
    if (needs_hybrid_integrator(scene)) return make_hybrid_integrator(scene, camera);
    switch (scene.desc.render.mode) {
        case RayMode::dvr: return make_dvr_integrator(scene, camera);
        case RayMode::mip: return make_mip_integrator(scene, camera);
        case RayMode::minip: return make_minip_integrator(scene, camera);
        case RayMode::sum: return make_sum_integrator(scene, camera);
        case RayMode::average: return make_average_integrator(scene, camera);
        case RayMode::isosurface: return make_isosurface_integrator(scene, camera);
    }
    throw Error("unknown render mode");
}

}  // namespace voxray
