#pragma once

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

std::unique_ptr<Integrator> make_dvr_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);

}  // namespace voxray
