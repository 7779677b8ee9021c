#include "dvr.h"

namespace voxray {

std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera) {
    switch (scene.desc.render.mode) {
        case RayMode::dvr: return make_dvr_integrator(scene, camera);
    }
    throw Error("unknown render mode");
}

}  // namespace voxray
