// The pass loop of render_progressive (progressive.h): passes of budget.pass_spp samples into
// alternating half buffers, the budget checked after each whole pass, a progress line with the
// passes, samples, elapsed time, ETA and the current error estimate.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "../render_pass.h"
#include "voxray/integrator/progressive.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

namespace {

// The time still needed, from what the passes so far cost: by samples for an spp budget, by
// the 1/sqrt(n) fall of the error for a noise target, the rest of the time for a time budget.
double eta_seconds(const RenderBudget& b, int max_spp, const PassReport& p) {
    double eta = p.seconds * double(max_spp - p.spp) / double(std::max(1, p.spp));
    if (b.noise > 0 && std::isfinite(p.error) && p.error > 0)
        eta = std::min(eta, p.seconds * std::max(0.0, (p.error / b.noise) * (p.error / b.noise) - 1.0));
    if (b.seconds > 0) eta = std::min(eta, std::max(0.0, b.seconds - p.seconds));
    return eta;
}

void draw(const PassReport& p, const RenderBudget& b, int max_spp, bool final) {
    char err[32] = "-";
    if (std::isfinite(p.error)) std::snprintf(err, sizeof err, "%.2f %%", 100.0 * p.error);
    std::fprintf(stderr, "\r\033[Krender: pass %d, %d spp, %.1fs elapsed, ETA %.0fs, error %s%s", p.pass, p.spp, p.seconds,
                 final ? 0.0 : eta_seconds(b, max_spp, p), err, final ? "\n" : "");
    std::fflush(stderr);
}

}  // namespace

RenderStats render_progressive(const RenderScene& scene, Film& film, const RenderOptions& options) {
    const RenderBudget& budget = options.budget;
    const int max_spp = std::max(1, scene.desc.film.spp);
    const auto t0 = std::chrono::steady_clock::now();
    const bool show = !options.quiet && isatty(STDERR_FILENO);
    const ScenePalette palette = scene_palette(scene);
    HalfBuffers halves(film.width(), film.height());
    Film pass_film(film.width(), film.height(), film.aovs());
    RenderStats out;
    out.tiles_total = tile_count(film, options);
    Progress silent("render", 1, "tiles", true);  // the pass line below is the progress
    const int step = std::max(1, budget.pass_spp);
    for (int pass = 0, spp = 0; spp < max_spp; ++pass) {
        const int n = std::min(step, max_spp - spp);
        // The first pass leaves its AOVs (and alpha-less extras) in the film itself.
        Film& target = pass == 0 ? film : pass_film;
        const RenderStats s = render_pass(scene, palette, target, options, SampleRange{spp, spp + n}, silent);
        out.counters.add(s.counters);
        out.threads = s.threads;
        if (s.cancelled) {
            // A pass cut short is dropped unless it is all there is (then its tiles are the picture).
            out.cancelled = true;
            out.tiles_done = pass == 0 ? s.tiles_done : out.tiles_total;
            out.stopped_by = "cancel";
            break;
        }
        halves.add_pass(target, n, pass & 1);
        spp += n;
        PassReport r;
        r.pass = pass + 1;
        r.spp = spp;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        r.error = halves.relative_error();
        out.passes.push_back(r);
        out.tiles_done = out.tiles_total;
        if (show) draw(r, budget, max_spp, false);
        if (spp >= max_spp) out.stopped_by = "spp";
        else if (budget.noise > 0 && std::isfinite(r.error) && r.error <= budget.noise) out.stopped_by = "noise";
        else if (budget.seconds > 0 && r.seconds >= budget.seconds) out.stopped_by = "time";
        if (!out.stopped_by.empty()) break;
    }
    if (halves.spp() > 0) halves.resolve(film);
    out.error_estimate = halves.relative_error();
    if (show && !out.passes.empty()) draw(out.passes.back(), budget, max_spp, true);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace voxray
