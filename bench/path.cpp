// bench/path: the path tracer's throughput and the cost of its progressive machinery, in one run.
// Scenes: a generated one (tests/data/path/heterogeneous.toml: a Shepp-Logan scattering volume,
// a sun and a sky) at --size^2, and the cranium peer scene (scenes/cranium-path.toml, which needs
// ../shared/data; skipped without it). For each, at 1 and 2 threads: paths/s and samples/s of a
// --spp render in one pass (no half buffers to judge, no per-pass wait); then at 2 threads the
// same samples in passes of 4 with the error estimate (the default; on 1 thread too, where what
// the passes add is work rather than waiting), and adaptive with a target
// no pixel meets (every pixel takes every pass: the bookkeeping alone), as ratios to the single
// pass. Each figure is the median of --frames renders. Then the fixed cost of an adaptive pass
// when few pixels are left (adaptive_tail). Target (issue 17): estimate and adaptive overhead
// under 5 % of a pass.
//   bench/path [--size N] [--spp N] [--frames N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "voxray/core/progress.h"
#include "voxray/integrator/progressive.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

struct Timing {
    double seconds = 0;
    uint64_t paths = 0;
};

Timing median_render(const RenderScene& scene, int size, int frames, const RenderOptions& base) {
    std::vector<Timing> t;
    for (int i = 0; i < frames; ++i) {
        Film film(size, size, AovSet{});
        RenderOptions o = base;
        o.quiet = true;
        const auto t0 = std::chrono::steady_clock::now();
        const RenderStats s = render(scene, film, o);
        t.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), s.counters.rays});
    }
    std::sort(t.begin(), t.end(), [](const Timing& a, const Timing& b) { return a.seconds < b.seconds; });
    return t[t.size() / 2];
}

// The error estimate alone: HalfBuffers::add_pass (the sweep that adds a pass and sums the
// image's mean and variance), timed on a film of the render's size, against a pass's time.
void estimate_cost(int size, double pass_seconds) {
    Film pass(size, size, AovSet{});
    for (size_t i = 0; i < pass.rgba.size(); ++i) pass.rgba[i] = Vec4f(float(i % 7) * 0.1f, 0.2f, float(i % 3) * 0.3f, 1.f);
    HalfBuffers halves(size, size);
    constexpr int kRepeats = 64;
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int k = 0; k < kRepeats; ++k) sink += halves.add_pass(pass, 4, k & 1).relative_error;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kRepeats;
    std::printf("error estimate (add_pass sweep): %.3f ms a pass = %.2f %% of a pass of 4 (%.1f ms)%s\n", seconds * 1e3,
                100 * seconds / pass_seconds, pass_seconds * 1e3, sink < 0 ? "" : "");
    std::printf("{\"bench\":\"path\",\"case\":\"error estimate\",\"size\":%d,\"ms_per_pass\":%.4f,\"pass_ms\":%.3f,"
                "\"fraction\":%.5f}\n", size, seconds * 1e3, pass_seconds * 1e3, seconds / pass_seconds);
}

// The fixed cost of an adaptive pass once most pixels have stopped: an adaptive render at a
// loose target (most pixels stop at min_spp), its passes' times fitted by least squares as
// a + b x (paths traced in the pass). `a` is what a pass costs whatever few pixels it traces
// (its tiles, the estimate and the stopping rule over the whole image), against a full pass
// of 4 (a + b x 4 pixels).
void adaptive_tail(const RenderScene& scene, int size) {
    RenderOptions o;
    o.threads = 2;
    o.quiet = true;
    o.budget.adaptive = true;
    o.budget.noise = 0.2;
    o.budget.min_spp = 8;
    Film film(size, size, AovSet{});
    const RenderStats s = render(scene, film, o);
    const double pixels = double(size) * size;
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t k = 2; k < s.passes.size(); ++k) {
        const double x = s.passes[k].active * pixels * (s.passes[k].spp - s.passes[k - 1].spp);
        const double y = s.passes[k].seconds - s.passes[k - 1].seconds;
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    if (n < 3) {
        std::printf("adaptive tail: too few passes (%zu) to fit\n", s.passes.size());
        return;
    }
    const double b = (n * sxy - sx * sy) / std::max(1e-30, n * sxx - sx * sx), a = (sy - b * sx) / n;
    const double full = a + b * 4 * pixels;
    std::printf("adaptive tail (target 20 %%, min 8 spp): %zu passes to %d spp, %.2f s; fixed cost per pass %.2f ms = %.2f %% "
                "of a full pass of 4 (%.1f ms)\n",
                s.passes.size(), s.passes.back().spp, s.seconds, a * 1e3, 100 * a / full, full * 1e3);
    std::printf("{\"bench\":\"path\",\"case\":\"adaptive tail\",\"size\":%d,\"passes\":%zu,\"fixed_ms_per_pass\":%.3f,"
                "\"full_pass_ms\":%.3f,\"fixed_fraction\":%.4f}\n",
                size, s.passes.size(), a * 1e3, full * 1e3, a / full);
}

void bench_scene(const char* name, const std::string& file, int size, int spp, int frames) {
    const SceneDesc desc = load_scene_file(file, {"film.width=" + std::to_string(size), "film.height=" + std::to_string(size),
                                                  "film.spp=" + std::to_string(spp), "render.mode=\"path\""});
    const RenderScene scene = build_scene(desc);
    const double samples = double(size) * size * spp;
    std::printf("\n%s: %dx%d, %d spp, median of %d (build %.2fs)\n", name, size, size, spp, frames, scene.stats.build_seconds);
    std::printf("%-34s %8s %10s %12s %8s\n", "case", "threads", "seconds", "Mpaths/s", "ratio");
    double one_pass_1t = 0, one_pass_2t = 0;
    auto line = [&](const char* what, int threads, const Timing& t, double ratio_to) {
        const double ratio = ratio_to > 0 ? t.seconds / ratio_to : 1.0;
        std::printf("%-34s %8d %10.3f %12.3f %8.3f\n", what, threads, t.seconds, double(t.paths) / t.seconds * 1e-6, ratio);
        std::printf("{\"bench\":\"path\",\"scene\":\"%s\",\"case\":\"%s\",\"threads\":%d,\"size\":%d,\"spp\":%d,"
                    "\"seconds\":%.4f,\"paths_per_s\":%.0f,\"samples_per_s\":%.0f,\"ratio\":%.4f,\"peak_mib\":%.1f}\n",
                    name, what, threads, size, spp, t.seconds, double(t.paths) / t.seconds, samples / t.seconds, ratio,
                    peak_memory_mib());
    };
    for (int threads : {1, 2}) {
        RenderOptions o;
        o.threads = threads;
        o.budget.pass_spp = spp;  // one pass
        const Timing t = median_render(scene, size, frames, o);
        (threads == 1 ? one_pass_1t : one_pass_2t) = t.seconds;
        line("one pass", threads, t, t.seconds);
    }
    // The passes on one thread too: what they add there is work, not waiting.
    RenderOptions one_thread;
    one_thread.threads = 1;
    line("passes of 4 + error estimate", 1, median_render(scene, size, frames, one_thread), one_pass_1t);
    RenderOptions passes;
    passes.threads = 2;
    const Timing passes_2t = median_render(scene, size, frames, passes);
    line("passes of 4 + error estimate", 2, passes_2t, one_pass_2t);
    estimate_cost(size, passes_2t.seconds / double((spp + 3) / 4));
    RenderOptions adaptive = passes;
    adaptive.budget.adaptive = true;
    adaptive.budget.noise = 1e-9;     // no pixel stops: the per-pass bookkeeping of every pixel
    adaptive.budget.min_spp = 65536;
    line("passes of 4, adaptive (none stop)", 2, median_render(scene, size, frames, adaptive), one_pass_2t);
    adaptive_tail(scene, size);
}

}  // namespace

int main(int argc, char** argv) {
    int size = 128, spp = 64, frames = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string s = argv[i];
        if (s == "--size") size = std::stoi(argv[i + 1]);
        else if (s == "--spp") spp = std::stoi(argv[i + 1]);
        else if (s == "--frames") frames = std::max(1, std::stoi(argv[i + 1]));
        else { std::fprintf(stderr, "usage: path [--size N] [--spp N] [--frames N]\n"); return 2; }
    }
    std::printf("path bench: the path tracer's paths/s and the progressive machinery's cost (ratios to one pass)\n");
    const std::string src = VOXRAY_SOURCE_DIR;
    bench_scene("generated (heterogeneous.toml)", src + "/tests/data/path/heterogeneous.toml", size, spp, frames);
    if (std::filesystem::exists(src + "/../shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr"))
        bench_scene("cranium (cranium-path.toml)", src + "/scenes/cranium-path.toml", size, spp, frames);
    else
        std::printf("\ncranium: skipped (needs ../shared/data)\n");
    return 0;
}
