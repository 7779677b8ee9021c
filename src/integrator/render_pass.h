// One pass of the frame loop over a range of each pixel's samples with a given palette; render()
// is one such pass, the spectral mode several (spectral_render.h).
#pragma once

#include "voxray/core/progress.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

struct SampleRange {
    int begin = 0, end = 1;  // pixel samples [begin, end) of film.spp; the pass averages them
};

// An adaptive pass (integrator/progressive.h): only the pixels `active` marks are traced, each
// from its own sample index first_sample[pixel] on (so a pixel's samples are the same whichever
// passes it took them in); the others keep what the film holds.
struct PassPixels {
    const std::vector<uint8_t>* active = nullptr;
    const std::vector<int>* first_sample = nullptr;
};

// Tiles of one pass over `film` (for sizing a Progress over several passes).
int tile_count(const Film& film, const RenderOptions& options);

// Writes film.rgba (composited over the palette's background unless the film is transparent),
// the AOVs of the range's first sample (the denoiser's albedo and normal: the range's mean), and done.
// `progress` advances by one per tile; the caller finishes it.
// `integrator`: one made for this scene, palette and film size by the caller, which renders
// many passes (building a path integrator costs ~4 % of a 4-spp pass); null: made here.
RenderStats render_pass(const RenderScene& scene, const ScenePalette& palette, Film& film, const RenderOptions& options,
                        SampleRange samples, Progress& progress, const PassPixels* pixels = nullptr,
                        const Integrator* integrator = nullptr);

}  // namespace voxray
