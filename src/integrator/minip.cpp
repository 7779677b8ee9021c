// Minimum intensity projection: MIP with the comparison reversed (extremum_projection.h).
// Useful for air-filled structures in CT; the skipping rule keeps cells whose min is below
// the current minimum.
#include "extremum_projection.h"
#include "modes.h"

namespace voxray {

std::unique_ptr<Integrator> make_minip_integrator(const RenderScene& scene, const Camera&, const ScenePalette& palette) {
    return make_extremum_integrator<false>(scene, palette);
}

}  // namespace voxray
