#pragma once

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

std::unique_ptr<Integrator> make_dvr_integrator(const RenderScene& scene, const Camera& camera);

}  // namespace voxray
