// The pass loop of render_progressive (progressive.h): passes of budget.pass_spp samples into
// alternating half buffers, the budget checked after each whole pass, a progress line with the
// passes, samples, elapsed time, ETA and the current error estimate.
#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <unistd.h>

#include "../render_pass.h"
#include "voxray/core/error.h"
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
    const Camera camera(scene.camera, film.width(), film.height());
    const std::unique_ptr<Integrator> integrator = make_integrator(scene, camera, palette);  // once, for every pass
    HalfBuffers halves(film.width(), film.height());
    Film pass_film(film.width(), film.height(), film.aovs());
    RenderStats out;
    out.tiles_total = tile_count(film, options);
    Progress silent("render", 1, "tiles", true);  // the pass line below is the progress
    const int step = std::max(1, budget.pass_spp);
    if (budget.adaptive && !(budget.noise > 0)) throw Error("adaptive sampling needs a noise target (--noise)");
    const size_t pixels = halves.pixels();
    // Adaptive: which pixels still take samples, and each one's next sample index.
    std::vector<uint8_t> active(pixels, 1);
    std::vector<int> next_sample(pixels, 0);
    std::vector<double> pixel_error(pixels, INFINITY);  // each pixel's estimated relative error
    const PassPixels pass_pixels{&active, &next_sample};
    size_t active_count = pixels;
    bool any_samples = false;
    for (int pass = 0; active_count > 0; ++pass) {
        // Every pixel still active has taken every pass so far: pass x pass_spp samples.
        const int spp = pass * step;
        const int n = std::min(step, max_spp - spp);
        // The first pass leaves its AOVs in the film itself.
        Film& target = pass == 0 ? film : pass_film;
        const RenderStats s = render_pass(scene, palette, target, options, SampleRange{spp, spp + n}, silent,
                                          budget.adaptive ? &pass_pixels : nullptr, integrator.get());
        out.counters.add(s.counters);
        out.threads = s.threads;
        if (s.cancelled) {
            // A pass cut short is dropped unless it is all there is (then its tiles are the picture).
            out.cancelled = true;
            out.tiles_done = pass == 0 ? s.tiles_done : out.tiles_total;
            out.stopped_by = "cancel";
            break;
        }
        halves.add_pass(target, n, pass & 1, budget.adaptive ? &active : nullptr);
        any_samples = true;
        PassReport r;
        r.pass = pass + 1;
        r.spp = spp + n;
        r.active = double(active_count) / double(pixels);
        r.error = halves.relative_error();
        if (budget.adaptive) {
            // A pixel's error is relative to its value, but never to less than a tenth of
            // the image's mean (a black pixel's relative error would never fall). It stops once
            // the largest error in its 3x3 neighbourhood meets the target after min_spp
            // samples: one pixel's few samples can agree by chance, its neighbours' rarely all do.
            const double floor = 0.1 * halves.image_mean();
            for (size_t i = 0; i < pixels; ++i) {
                if (!active[i]) continue;
                next_sample[i] += n;
                const glm::dvec3 m = halves.pixel_mean(i);
                const double value = std::max((m.x + m.y + m.z) / 3.0, floor);
                const double var = halves.pixel_variance(i);
                pixel_error[i] = !std::isfinite(var) ? INFINITY : value > 0 ? std::sqrt(var) / value : (var == 0.0 ? 0.0 : INFINITY);
            }
            const int w = film.width(), h = film.height();
            std::vector<uint8_t> stop(pixels, 0);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const size_t i = film.pixel_index(x, y);
                    if (!active[i] || halves.samples(i) < budget.min_spp) continue;
                    double worst = 0;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                            worst = std::max(worst, pixel_error[film.pixel_index(xx, yy)]);
                        }
                    stop[i] = worst <= budget.noise;
                }
            for (size_t i = 0; i < pixels; ++i)
                if (stop[i]) {
                    active[i] = 0;
                    --active_count;
                }
        }
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.passes.push_back(r);
        out.tiles_done = out.tiles_total;
        if (show) draw(r, budget, max_spp, false);
        if (budget.adaptive && active_count == 0) out.stopped_by = "noise";
        else if (r.spp >= max_spp) out.stopped_by = "spp";
        else if (!budget.adaptive && budget.noise > 0 && std::isfinite(r.error) && r.error <= budget.noise) out.stopped_by = "noise";
        else if (budget.seconds > 0 && r.seconds >= budget.seconds) out.stopped_by = "time";
        if (!out.stopped_by.empty()) break;
    }
    if (any_samples) halves.resolve(film);
    out.error_estimate = halves.relative_error();
    if (show && !out.passes.empty()) draw(out.passes.back(), budget, max_spp, true);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace voxray
