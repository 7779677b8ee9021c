#pragma once

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

// Scenes with meshes, CSG solids or scene-wide clips go through the hybrid integrator.
bool needs_hybrid_integrator(const RenderScene& scene);
std::unique_ptr<Integrator> make_hybrid_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);

}  // namespace voxray
