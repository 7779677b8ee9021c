// Maximum intensity projection (seed 003 §4.8); the walk and its skipping rule are in
// extremum_projection.h, shared with minip.cpp.
#include "extremum_projection.h"
#include "modes.h"

namespace voxray {

std::unique_ptr<Integrator> make_mip_integrator(const RenderScene& scene, const Camera&, const ScenePalette& palette) {
    return make_extremum_integrator<true>(scene, palette);
}

}  // namespace voxray
