#include "voxray/integrator/render.h"

#include "render_pass.h"
#include "spectral_render.h"

#include <chrono>
#include <cmath>
#include <new>
#include <optional>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "voxray/camera/camera.h"
#include "voxray/core/progress.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/core/error.h"
#include "voxray/core/sobol.h"
#include "voxray/distributed/shared_film_pass.h"
#include "voxray/integrator/progressive.h"

namespace voxray {

namespace {

// The camera ray of pixel (x, y), sample `sample`, drawing the sub-pixel offset from `rng`.
// The ray caster stratifies over the pixel by the sample count; the path tracer draws each
// sample's offset alone (a box filter of one pixel, as Cycles' peer scene uses), so sample N
// does not depend on how many samples the render takes -- a render can be continued.
Ray camera_ray(const FilmDesc& film, const Camera& camera, int x, int y, int sample, Rng& rng, bool progressive) {
    float jx = 0.5f, jy = 0.5f;
    if (progressive) {
        // Stratified over the pixel's samples (core/sobol.h: dimension pair 0 of the pixel).
        const Vec2f j = sobol_2d(rng.pixel_key(), rng.sample_index(), 0);
        jx = j.x;
        jy = j.y;
    } else if (film.spp > 1) {
        // Stratified over a sqrt(spp) grid (the last strata wrap when spp is not square).
        const int n = std::max(1, int(std::sqrt(float(film.spp))));
        const int sx = sample % n, sy = (sample / n) % n;
        jx = (float(sx) + rng.uniform()) / float(n);
        jy = (float(sy) + rng.uniform()) / float(n);
    }
    return camera.generate(float(x) + jx, float(y) + jy);
}

Rng pixel_rng(const FilmDesc& film, int x, int y, int sample) {
    return Rng(film.seed, uint64_t(y) * uint64_t(film.width) + uint64_t(x), uint64_t(sample));
}

}  // namespace

PixelSample render_pixel_sample(const RenderScene& scene, const Camera& camera, const Integrator& integrator,
                                int x, int y, int sample, SampleCounters& counters) {
    const FilmDesc& film = scene.desc.film;
    Rng rng = pixel_rng(film, x, y, sample);
    const Ray ray = camera_ray(film, camera, x, y, sample, rng, scene.desc.render.mode == RayMode::path);
    return integrator.trace(ray, rng, counters);
}

namespace {

RenderStats render_on_this_rank(const RenderScene& scene, Film& film, const RenderOptions& options) {
    if (renders_progressively(scene.desc)) return render_progressive(scene, film, options);
    if (scene.desc.film.colour == ColourMode::spectral) return render_spectral(scene, film, options);
    Progress progress("render", uint64_t(tile_count(film, options)), "tiles", options.quiet);
    RenderStats stats = render_pass(scene, scene_palette(scene), film, options, SampleRange{0, scene.desc.film.spp}, progress);
    progress.finish();
    return stats;
}

}  // namespace

RenderStats render(const RenderScene& scene, Film& film, const RenderOptions& options) {
    film.space = scene.desc.film.working_space;
    RenderStats stats = render_on_this_rank(scene, film, options);
    // A distributed render ends with the whole film on rank 0; the others get it when asked.
    if (options.film_on_every_rank && options.ranks && options.ranks->distributed() && !stats.cancelled) {
        const auto t0 = std::chrono::steady_clock::now();
        if (!share_film(*options.ranks, film, options.cancel)) stats.cancelled = true;
        stats.share_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return stats;
}

bool renders_progressively(const SceneDesc& desc) {
    const SpectralSamplingDesc& sp = desc.film.spectral;
    const bool hero = sp.method == WavelengthSampling::hero || !sp.method_given;
    return desc.render.mode == RayMode::path && (desc.film.colour != ColourMode::spectral || hero);
}

int tile_count(const Film& film, const RenderOptions& options) {
    const int ts = options.tile_size;
    return ((film.width() + ts - 1) / ts) * ((film.height() + ts - 1) / ts);
}

RenderStats render_pass(const RenderScene& scene, const ScenePalette& palette, Film& film, const RenderOptions& options,
                        SampleRange samples, Progress& progress, const PassPixels* pixels, const Integrator* prebuilt) {
    const auto t0 = std::chrono::steady_clock::now();
    const FilmDesc& fd = scene.desc.film;
    const Camera camera(scene.camera, film.width(), film.height());
    std::unique_ptr<Integrator> built;
    if (!prebuilt) built = make_integrator(scene, camera, palette);
    const Integrator* integrator = prebuilt ? prebuilt : built.get();
    const bool progressive = scene.desc.render.mode == RayMode::path;
    // The path tracer shows the environment (or the background) where camera rays escape itself.
    const bool composite_background = !fd.transparent && !integrator->includes_background();

    const int ts = options.tile_size;
    const int tiles_x = (film.width() + ts - 1) / ts, tiles_y = (film.height() + ts - 1) / ts;
    RenderStats stats;
    stats.tiles_total = tiles_x * tiles_y;
    tbb::enumerable_thread_specific<SampleCounters> counters;
    const double inv_spp = 1.0 / double(samples.end - samples.begin);
    // The denoiser's features are averaged over the samples like colour (anti-aliased, as
    // denoisers expect them); the other AOVs are the first sample's.
    const bool features = !film.albedo.empty() || !film.feature_normal.empty();
    std::optional<glm::mat3> to_working;
    if (fd.colour == ColourMode::xyz) to_working = working_from_film(fd.colour, fd.working_space);

    // One 4x4 block of a tile: one packet per sample (of the active pixels only, in an adaptive
    // pass). Blocks are laid out from each tile's corner, so a pass renders the same packets
    // however its work is split.
    auto render_block = [&](int bx, int by, int x1, int y1, SampleCounters& local) {
        const int bw = std::min(4, x1 - bx), bh = std::min(4, y1 - by);
        int px[RayPacket::kSize], py[RayPacket::kSize], first_sample[RayPacket::kSize];
        int n = 0;
        for (int i = 0; i < bw * bh; ++i) {
            const int x = bx + i % bw, y = by + i / bw;
            const size_t idx = film.pixel_index(x, y);
            if (pixels && !(*pixels->active)[idx]) continue;
            px[n] = x, py[n] = y;
            first_sample[n] = pixels ? (*pixels->first_sample)[idx] : samples.begin;
            ++n;
        }
        glm::dvec4 sum[RayPacket::kSize];  // double: thousands of path samples per pixel
        Vec3f albedo_sum[RayPacket::kSize], normal_sum[RayPacket::kSize];
        PixelSample first[RayPacket::kSize], out[RayPacket::kSize];
        for (int i = 0; i < n; ++i) sum[i] = glm::dvec4(0.0), albedo_sum[i] = normal_sum[i] = Vec3f(0.f);
        for (int s = 0; n > 0 && s < samples.end - samples.begin; ++s) {
            RayPacket packet;
            alignas(Rng) unsigned char rng_storage[RayPacket::kSize * sizeof(Rng)];
            Rng* rngs = reinterpret_cast<Rng*>(rng_storage);
            packet.count = n;
            for (int i = 0; i < n; ++i) {
                const int sample = first_sample[i] + s;
                Rng* rng = new (&rngs[i]) Rng(pixel_rng(fd, px[i], py[i], sample));
                packet.rays[i] = camera_ray(fd, camera, px[i], py[i], sample, *rng, progressive);
                packet.rngs[i] = rng;
            }
            integrator->trace_packet(packet, out, local);
            for (int i = 0; i < n; ++i) {
                sum[i] += glm::dvec4(out[i].rgba);
                if (features) albedo_sum[i] += out[i].albedo, normal_sum[i] += out[i].feature_normal;
                if (s == 0) first[i] = out[i];  // AOVs come from the first sample: no averaged ids
            }
        }
        for (int i = 0; i < n; ++i) {
            const int x = px[i], y = py[i];
            Vec4f c = Vec4f(sum[i] * inv_spp);
            if (composite_background) c = Vec4f(Vec3f(c) + (1.f - c.a) * palette.background, 1.f);
            else if (!fd.transparent) c.a = 1.f;
            // The film holds the working space whatever space colour was computed in.
            if (to_working) c = Vec4f(*to_working * Vec3f(c), c.a);
            const size_t idx = film.pixel_index(x, y);
            film.rgba[idx] = c;
            if (!film.depth.empty()) film.depth[idx] = first[i].depth;
            if (!film.normal.empty()) film.normal[idx] = first[i].normal;
            if (!film.object_id.empty()) film.object_id[idx] = first[i].object_id;
            if (!film.albedo.empty()) film.albedo[idx] = albedo_sum[i] * float(inv_spp);
            if (!film.feature_normal.empty()) film.feature_normal[idx] = normal_sum[i] * float(inv_spp);
            film.done[idx] = 1;
        }
    };

    // The pass's work items, rectangles of the film each rendered by one task. The ray caster's
    // are its tiles. A path tracer's pass takes its 4x4 blocks (in an adaptive pass those with an
    // active pixel) one by one, so that a pass's end waits for one block rather than one tile (a
    // pass lasts tens of ms) and the last pixels an adaptive render has left (often a few tiles'
    // worth) still spread over the threads. Blocks are laid out from each tile's corner either way.
    std::vector<FilmRect> items;
    for (int tile = 0; tile < stats.tiles_total; ++tile) {
        const int x0 = (tile % tiles_x) * ts, y0 = (tile / tiles_x) * ts;
        const int x1 = std::min(x0 + ts, film.width()), y1 = std::min(y0 + ts, film.height());
        if (!progressive) {
            items.push_back({x0, y0, x1, y1});
            continue;
        }
        for (int by = y0; by < y1; by += 4)
            for (int bx = x0; bx < x1; bx += 4) {
                const int bx1 = std::min(bx + 4, x1), by1 = std::min(by + 4, y1);
                bool any = false;
                for (int y = by; y < by1 && !any; ++y)
                    for (int x = bx; x < bx1 && !any; ++x) any = !pixels || (*pixels->active)[film.pixel_index(x, y)] != 0;
                if (any) items.push_back({bx, by, bx1, by1});
            }
    }
    std::atomic<size_t> items_done{0};
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    stats.threads = arena.max_concurrency();
    // Items [first, last) on this process's threads; a cancel stops taking new ones.
    auto render_items = [&](size_t first, size_t last) {
        arena.execute([&] {
            tbb::parallel_for(first, last, [&](size_t k) {
                if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return;
                const FilmRect& r = items[k];
                SampleCounters& local = counters.local();
                for (int by = r.y0; by < r.y1; by += 4)
                    for (int bx = r.x0; bx < r.x1; bx += 4) render_block(bx, by, r.x1, r.y1, local);
                items_done.fetch_add(1, std::memory_order_relaxed);
                if (!progressive) progress.advance();
            });
        });
    };
    if (options.ranks && options.ranks->distributed()) {
        SharedFilmPass pass;
        pass.render = render_items;
        // This rank's counts so far (the threads' own, summed), for rank 0's totals.
        pass.tally = [&](uint64_t* t) {
            SampleCounters mine;
            for (const SampleCounters& c : counters) mine.add(c);
            static_assert(SampleCounters::kWords <= kPassTallies);
            mine.to_words(t);
        };
        pass.received = [&](size_t count) {
            items_done.fetch_add(count, std::memory_order_relaxed);
            if (!progressive) progress.advance(count);
        };
        const SharedFilmPassOutcome outcome = run_shared_film_pass(*options.ranks, film, items, pass, options.cancel);
        stats.chunks_sent = outcome.chunks_sent;
        stats.serve_seconds = outcome.serve_seconds;
        if (outcome.complete) {
            items_done = items.size();
            counters.clear();
            counters.local() = SampleCounters::from_words(outcome.totals);
        } else {
            stats.unfinished_ranks = outcome.unfinished;
            // What reached rank 0: the items whose pixels are all there; cancelled, never the whole pass.
            items_done = std::min(outcome.whole_items, items.size() - 1);
        }
    } else {
        render_items(0, items.size());
    }
    const size_t done = items_done.load();
    // Progress and the stats count tiles; a pass of blocks counts the share of its blocks done.
    stats.tiles_done = !progressive ? int(done)
                       : done == items.size() ? stats.tiles_total
                                              : int(double(done) / double(items.size()) * stats.tiles_total);
    if (progressive) progress.advance(uint64_t(stats.tiles_done));
    stats.cancelled = stats.tiles_done < stats.tiles_total;
    for (const SampleCounters& c : counters) stats.counters.add(c);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

}  // namespace voxray
