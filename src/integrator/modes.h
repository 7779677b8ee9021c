// Factories of the ray-processing modes other than DVR (dvr.h); make_integrator picks one.
#pragma once

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

std::unique_ptr<Integrator> make_mip_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_minip_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_sum_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_average_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_absorption_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_isosurface_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_adaptive_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_two_level_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);

}  // namespace voxray
