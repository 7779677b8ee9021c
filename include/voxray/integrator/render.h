// The frame loop: image tiles in parallel (TBB), each pixel's samples seeded by
// (seed, pixel, sample) so the result does not depend on the thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "voxray/film/film.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

struct ProgressiveState;  // integrator/progressive.h
class Ranks;              // distributed/ranks.h

// The path tracer's budget (integrator/progressive.h): whole passes until the first of film.spp
// samples per pixel, `seconds` or an estimated relative error of `noise` is reached.
struct RenderBudget {
    double seconds = 0.0;  // > 0: stop after the pass that reaches this time
    double noise = 0.0;    // > 0: stop once the estimated relative error is at or below it
    int pass_spp = 4;      // samples per pixel in one pass
    // Adaptive sampling (needs `noise`): a pixel whose own estimated relative error is at or
    // below `noise` after at least `min_spp` samples takes no more (progressive.h).
    bool adaptive = false;
    int min_spp = 16;
};

struct PassReport {
    int pass = 0;
    int spp = 0;           // samples per pixel after the pass
    double seconds = 0.0;  // elapsed since the render began
    double error = 0.0;    // the estimated relative RMSE after the pass (NaN before two passes)
    double active = 1.0;   // the fraction of pixels the pass traced (adaptive sampling)
};

struct RenderOptions {
    RenderBudget budget;                        // the path tracer's; the ray caster renders film.spp
    int threads = 0;                          // 0: all cores
    bool quiet = false;                       // no progress line
    const std::atomic<bool>* cancel = nullptr;  // set (e.g. by SIGINT) to stop after current tiles
    int tile_size = 16;
    // The path tracer's progressive state (progressive.h): continued from when it holds passes,
    // and left with the state of the last whole pass. Null: a fresh render, nothing kept.
    ProgressiveState* progressive_state = nullptr;
    // Called after a whole pass once checkpoint_seconds have passed since the render began or
    // the last call (the caller writes the state to disk); not called when 0 or empty.
    double checkpoint_seconds = 0.0;
    std::function<void(const ProgressiveState&)> checkpoint;
    // The ranks of an MPI job sharing this render (distributed/ranks.h: every rank calls
    // render() with the same scene and options; rank 0 ends with the film, and the others too
    // with film_on_every_rank). Null: this process alone. The film is the same either way, bit
    // for bit.
    const Ranks* ranks = nullptr;
    bool film_on_every_rank = false;
};

struct RenderStats {
    double seconds = 0.0;
    SampleCounters counters;
    int tiles_done = 0;
    int tiles_total = 0;
    bool cancelled = false;
    int threads = 0;
    // The path tracer's passes (progressive.h); empty for the ray caster.
    std::vector<PassReport> passes;
    double error_estimate = 0.0;  // the final estimated relative RMSE (NaN: one pass only)
    std::string stopped_by;       // "spp", "time", "noise" or "cancel"
    // A distributed render cancelled on rank 0: the ranks whose last chunk never came back.
    std::vector<int> unfinished_ranks;
    // A distributed render, on rank 0: chunks handed to the other ranks, the time its scheduler
    // spent answering them, and the time telling every rank what it decided after each pass
    // (the path tracer's stop and adaptive pixels; the film with film_on_every_rank).
    uint64_t chunks_sent = 0;
    double serve_seconds = 0.0, share_seconds = 0.0;
};

// Renders into `film` (which fixes the size and the AOVs). Pixels of tiles not rendered
// because of a cancel stay at zero with done = 0.
RenderStats render(const RenderScene& scene, Film& film, const RenderOptions& options);

// Whether render() takes the scene in passes that budgets, adaptive sampling and resume work
// on (integrator/progressive.h): the path tracer, in RGB or with hero wavelengths.
bool renders_progressively(const SceneDesc& desc);

// One pixel sample, exactly as render() computes it: for tests and for re-running a sample.
PixelSample render_pixel_sample(const RenderScene& scene, const Camera& camera, const Integrator& integrator,
                                int x, int y, int sample, SampleCounters& counters);

}  // namespace voxray
