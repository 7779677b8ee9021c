// The pass loop of render_progressive (progressive.h): passes of budget.pass_spp samples into
// alternating half buffers, the budget checked after each whole pass, a progress line with the
// passes, samples, elapsed time, ETA and the current error estimate.
#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <optional>
#include <unistd.h>

#include "../render_pass.h"
#include "spectral_passes.h"
#include "voxray/core/error.h"
#include "voxray/distributed/ranks.h"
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

// The estimated relative error of each pixel: relative to its value, but never to less than a
// tenth of the image's mean (a black pixel's relative error would never fall). `stats`: each
// pixel's mean and variance (HalfBuffers::last_pixel_stats).
double pixel_error(const glm::dvec2& stats, double floor) {
    const double value = std::max(stats.x, floor), var = stats.y;
    return !std::isfinite(var) ? INFINITY : value > 0 ? std::sqrt(var) / value : (var == 0.0 ? 0.0 : INFINITY);
}

std::vector<double> pixel_errors(const std::vector<glm::dvec2>& stats, double image_mean) {
    std::vector<double> e(stats.size());
    for (size_t i = 0; i < e.size(); ++i) e[i] = pixel_error(stats[i], 0.1 * image_mean);
    return e;
}

std::vector<double> pixel_errors(const HalfBuffers& halves, double image_mean) {
    std::vector<glm::dvec2> stats(halves.pixels());
    for (size_t i = 0; i < stats.size(); ++i) {
        const glm::dvec3 m = halves.pixel_mean(i);
        stats[i] = glm::dvec2((m.x + m.y + m.z) / 3.0, halves.pixel_variance(i));
    }
    return pixel_errors(stats, image_mean);
}

// The largest error in a pixel's 3x3 neighbourhood: one pixel's few samples can agree by
// chance, its neighbours' rarely all do.
double neighbourhood_error(const std::vector<double>& e, int w, int h, int x, int y) {
    double worst = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
            worst = std::max(worst, e[size_t(yy) * size_t(w) + size_t(xx)]);
        }
    return worst;
}

// Adaptive: stops the active pixels whose neighbourhood meets the target after min_spp
// samples; returns how many stopped.
size_t stop_converged(ProgressiveState& st, const RenderBudget& budget, double image_mean) {
    const std::vector<double> e = pixel_errors(st.halves.last_pixel_stats(), image_mean);
    std::vector<uint8_t> stop(e.size(), 0);
    for (int y = 0; y < st.height; ++y)
        for (int x = 0; x < st.width; ++x) {
            const size_t i = size_t(y) * size_t(st.width) + size_t(x);
            if (st.active[i] && st.halves.samples(i) >= budget.min_spp)
                stop[i] = neighbourhood_error(e, st.width, st.height, x, y) <= budget.noise;
        }
    size_t stopped = 0;
    for (size_t i = 0; i < e.size(); ++i)
        if (stop[i]) {
            st.active[i] = 0;
            ++stopped;
        }
    return stopped;
}

// A resumed adaptive render with a lower target: the stopped pixels that miss it take samples
// again, from their next sample index on.
void reactivate(ProgressiveState& st, double target) {
    const std::vector<double> e = pixel_errors(st.halves, st.halves.image_mean());
    for (int y = 0; y < st.height; ++y)
        for (int x = 0; x < st.width; ++x) {
            const size_t i = size_t(y) * size_t(st.width) + size_t(x);
            if (!st.active[i] && neighbourhood_error(e, st.width, st.height, x, y) > target) st.active[i] = 1;
        }
}

void check_resumable(const ProgressiveState& st, const Film& film, const RenderBudget& budget) {
    if (st.width != film.width() || st.height != film.height())
        throw Error("the render to continue is " + std::to_string(st.width) + "x" + std::to_string(st.height) +
                    ", this one " + std::to_string(film.width()) + "x" + std::to_string(film.height()));
    if (st.adaptive != budget.adaptive)
        throw Error(std::string("the render to continue was ") + (st.adaptive ? "adaptive: continue it with --adaptive --noise"
                                                                                : "not adaptive: continue it without --adaptive"));
    if (st.halves.pixels() != size_t(st.width) * size_t(st.height) ||
        (st.adaptive && (st.active.size() != st.halves.pixels() || st.next_sample.size() != st.halves.pixels())) ||
        st.pass_spp < 1)
        throw Error("the render to continue has an inconsistent state");
    if (size_t(film.aov_words()) * st.halves.pixels() != st.aovs.size())
        throw Error("the render to continue has other AOVs than this one (it was written for a different output kind)");
}

// The largest sample count of any pixel (the spectral white balance's table reaches it).
int max_samples(const ProgressiveState& st) {
    int n = st.spp;
    for (const int s : st.next_sample) n = std::max(n, s);
    return n;
}

// What rank 0 decided after a pass, on every rank: its reason to stop ("" to go on) and, for
// adaptive sampling, the pixels still taking samples (`active`, overwritten on the others). Only
// rank 0 has the whole pass's pixels and so the sums these come from; the other ranks need no
// more than this to render their share of the next pass. "cancel" on rank 0 when `cancel` came
// before every rank had it (Ranks::broadcast).
std::string agree_on_pass(const Ranks& ranks, const std::string& reason, std::vector<uint8_t>* active,
                          const std::atomic<bool>* cancel) {
    static const char* const kReasons[] = {"", "spp", "noise", "time"};
    std::vector<uint8_t> message(1 + (active ? active->size() : 0), 0);
    if (ranks.root()) {
        for (uint8_t i = 0; i < 4; ++i)
            if (reason == kReasons[i]) message[0] = i;
        if (active) std::copy(active->begin(), active->end(), message.begin() + 1);
    }
    if (!ranks.broadcast(message.data(), message.size(), cancel)) return "cancel";
    if (!ranks.root() && active) std::copy(message.begin() + 1, message.end(), active->begin());
    return kReasons[std::min<uint8_t>(message[0], 3)];
}

}  // namespace

void resolve_state(const ProgressiveState& state, Film& film) {
    state.halves.resolve(film);
    if (!state.aovs.empty()) film.unpack_aovs(state.aovs);
    if (state.white_balance.empty()) return;
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const size_t n = size_t(state.halves.samples(i));
        if (n == 0 || n >= state.white_balance.size()) continue;
        const glm::dmat3& m = state.white_balance[n];
        film.rgba[i] = Vec4f(Vec3f(m * glm::dvec3(Vec3f(film.rgba[i]))), film.rgba[i].a);
        if (!film.albedo.empty()) film.albedo[i] = Vec3f(m * glm::dvec3(film.albedo[i]));
    }
}

RenderStats render_progressive(const RenderScene& scene, Film& film, const RenderOptions& options) {
    const RenderBudget& budget = options.budget;
    const int max_spp = std::max(1, scene.desc.film.spp);
    const auto t0 = std::chrono::steady_clock::now();
    const bool show = !options.quiet && isatty(STDERR_FILENO);
    const ScenePalette palette = scene_palette(scene);
    const Camera camera(scene.camera, film.width(), film.height());
    // RGB: one integrator for every pass. Spectral: one per sample, of its wavelengths.
    std::unique_ptr<Integrator> integrator;
    std::optional<SpectralPathPasses> spectral;
    if (scene.desc.film.colour == ColourMode::spectral) spectral.emplace(scene, camera);
    else integrator = make_integrator(scene, camera, palette);
    if (budget.adaptive && !(budget.noise > 0)) throw Error("adaptive sampling needs a noise target (--noise)");
    ProgressiveState fresh;
    ProgressiveState& st = options.progressive_state ? *options.progressive_state : fresh;
    const size_t pixels = size_t(film.width()) * size_t(film.height());
    st.white_balance.clear();
    if (st.passes > 0) {
        check_resumable(st, film, budget);
        if (spectral) spectral->extend_white_balance(st.white_balance, max_samples(st));
        resolve_state(st, film);  // the picture so far (and the AOVs) until a pass adds to it
        if (budget.adaptive && budget.noise < st.noise_target) reactivate(st, budget.noise);
    } else {
        st = ProgressiveState{};
        st.width = film.width();
        st.height = film.height();
        st.pass_spp = std::max(1, budget.pass_spp);
        st.adaptive = budget.adaptive;
        st.halves = HalfBuffers(film.width(), film.height());
        if (st.adaptive) {
            st.active.assign(pixels, 1);
            st.next_sample.assign(pixels, 0);
        }
    }
    if (st.adaptive) st.noise_target = budget.noise;
    const double seconds_before = st.seconds;
    HalfBuffers& halves = st.halves;
    Film pass_film(film.width(), film.height(), film.aovs());
    std::optional<Film> scratch;  // spectral: each sample's own film
    if (spectral) scratch.emplace(film.width(), film.height(), film.aovs());
    RenderStats out;
    out.tiles_total = tile_count(film, options);
    Progress silent("render", 1, "tiles", true);  // the pass line below is the progress
    const PassPixels pass_pixels{&st.active, &st.next_sample};
    size_t active_count = st.adaptive ? size_t(std::count(st.active.begin(), st.active.end(), uint8_t(1))) : pixels;
    double last_checkpoint = 0.0;
    bool any_samples = st.passes > 0;
    // In a distributed render rank 0 alone has every pass's pixels: it keeps the sums, decides
    // and tells the other ranks (agree_on_pass), which keep only the sample indices.
    const bool distributed = options.ranks && options.ranks->distributed();
    const bool decides = !distributed || options.ranks->root();
    for (int pass = st.passes; active_count > 0 && st.spp < max_spp; ++pass) {
        // Every pixel never stopped has taken every pass so far: st.spp samples.
        const int spp = st.spp;
        const int step = st.pass_spp;
        const int n = std::min(step, max_spp - spp);
        // The first pass leaves its AOVs in the film itself.
        Film& target = pass == 0 ? film : pass_film;
        const PassPixels* which = st.adaptive ? &pass_pixels : nullptr;
        const RenderStats s = spectral ? spectral->render(target, *scratch, options, spp, n, which, silent)
                                       : render_pass(scene, palette, target, options, SampleRange{spp, spp + n}, silent, which,
                                                     integrator.get());
        out.counters.add(s.counters);
        out.threads = s.threads;
        out.chunks_sent += s.chunks_sent;
        out.serve_seconds += s.serve_seconds;
        out.share_seconds += s.share_seconds;
        if (s.cancelled) {
            // A pass cut short is dropped unless it is all there is (then its tiles are the picture).
            out.cancelled = true;
            out.unfinished_ranks = s.unfinished_ranks;
            out.tiles_done = pass == 0 ? s.tiles_done : out.tiles_total;
            out.stopped_by = "cancel";
            break;
        }
        HalfBuffers::Estimate estimate;
        if (decides) estimate = halves.add_pass(target, n, pass & 1, st.adaptive ? &st.active : nullptr);
        if (pass == 0 && decides) st.aovs = film.pack_aovs();
        any_samples = true;
        st.passes = pass + 1;
        st.spp = spp + n;
        PassReport r;
        r.pass = pass + 1;
        r.spp = spp + n;
        r.active = double(active_count) / double(pixels);
        const double mean = estimate.image_mean;
        r.error = estimate.relative_error;
        if (st.adaptive) {
            for (size_t i = 0; i < pixels; ++i)
                if (st.active[i]) st.next_sample[i] += n;
        }
        if (spectral) spectral->extend_white_balance(st.white_balance, max_samples(st));
        if (st.adaptive && decides) active_count -= stop_converged(st, budget, mean);
        r.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        st.seconds = r.seconds;
        out.passes.push_back(r);
        out.tiles_done = out.tiles_total;
        if (show) draw(r, budget, max_spp, false);
        if (st.adaptive && active_count == 0) out.stopped_by = "noise";
        else if (r.spp >= max_spp) out.stopped_by = "spp";
        else if (!st.adaptive && budget.noise > 0 && std::isfinite(r.error) && r.error <= budget.noise) out.stopped_by = "noise";
        else if (budget.seconds > 0 && r.seconds >= budget.seconds) out.stopped_by = "time";
        // The ranks of a distributed render go on or stop together, as rank 0 says (the clocks
        // of a time budget differ between them), with the same pixels.
        if (distributed) {
            const auto shared = std::chrono::steady_clock::now();
            out.stopped_by = agree_on_pass(*options.ranks, out.stopped_by, st.adaptive ? &st.active : nullptr, options.cancel);
            out.share_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - shared).count();
            if (st.adaptive && !decides) active_count = size_t(std::count(st.active.begin(), st.active.end(), uint8_t(1)));
        }
        if (out.stopped_by == "cancel") out.cancelled = true;
        if (!out.stopped_by.empty()) break;
        if (options.checkpoint && options.checkpoint_seconds > 0 && r.seconds - last_checkpoint >= options.checkpoint_seconds) {
            options.checkpoint(st);
            last_checkpoint = r.seconds;
        }
    }
    // A resumed render with nothing left to do (its budget already met) stops at once.
    if (out.stopped_by.empty()) out.stopped_by = st.adaptive && active_count == 0 ? "noise" : "spp";
    if (any_samples) resolve_state(st, film);
    out.error_estimate = halves.relative_error();
    if (show && !out.passes.empty()) draw(out.passes.back(), budget, max_spp, true);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace voxray
