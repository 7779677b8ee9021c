// The frame loop: image tiles in parallel (TBB), each pixel's samples seeded by
// (seed, pixel, sample) so the result does not depend on the thread count.
#pragma once

#include <atomic>
#include <cstdint>

#include "voxray/film/film.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

struct RenderOptions {
    int threads = 0;                          // 0: all cores
    bool quiet = false;                       // no progress line
    const std::atomic<bool>* cancel = nullptr;  // set (e.g. by SIGINT) to stop after current tiles
    int tile_size = 16;
};

struct RenderStats {
    double seconds = 0.0;
    SampleCounters counters;
    int tiles_done = 0;
    int tiles_total = 0;
    bool cancelled = false;
    int threads = 0;
};

// Renders into `film` (which fixes the size and the AOVs). Pixels of tiles not rendered
// because of a cancel stay at zero with done = 0.
RenderStats render(const RenderScene& scene, Film& film, const RenderOptions& options);

// One pixel sample, exactly as render() computes it: for tests and for re-running a sample.
PixelSample render_pixel_sample(const RenderScene& scene, const Camera& camera, const Integrator& integrator,
                                int x, int y, int sample, SampleCounters& counters);

}  // namespace voxray
