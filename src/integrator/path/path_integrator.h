// The volumetric path tracer ([render] mode = "path"), docs/path-tracing.md. make_integrator
// picks it for path scenes, with or without a volume and with or without surfaces.
#pragma once

#include <memory>

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

struct HeroLanes;  // hero_lanes.h

// lanes: a four-wavelength hero path's fourth lane (progressive/spectral_passes.cpp); null for
// RGB paths and the spectral bins' three channels.
std::unique_ptr<Integrator> make_path_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette,
                                                 const HeroLanes* lanes = nullptr);

}  // namespace voxray
