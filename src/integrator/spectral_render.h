// The spectral mode's frame (film.colour = "spectral"): the scene rendered once per pass of
// plan_spectral_passes, each pass with the palette of its three wavelengths in the three
// channels (scene/spectral_palette.h), and every pass's radiance weighed into XYZ by the CIE
// 1931 observer. The XYZ is then white-balanced -- scaled per component so that unit white
// light on a white reflector, integrated the same way, lands exactly on D65 (this removes the
// few 1e-4 a coarse discretisation of the white would otherwise leave) -- and converted to the
// film's scene-linear Rec.709. Alpha and the AOVs come from the first pass. The path tracer's
// wavelength bins render here too; its hero paths render progressively
// (progressive/spectral_passes.h, docs/spectral-paths.md).
#pragma once

#include "voxray/integrator/render.h"

namespace voxray {

RenderStats render_spectral(const RenderScene& scene, Film& film, const RenderOptions& options);

// Whether a surface is a rough glass with a dispersive index: the hero MIS then weighs the
// wavelengths' different densities, and the plan rotates each set of wavelengths through the
// hero (colour/spectral_sampling.h, rotated_sets).
bool has_rough_dispersive_glass(const RenderScene& scene);

}  // namespace voxray
