// Rendering a sweep: each combination as --set overrides of the scene, timed as the median of
// `repeats` renders (render time only: loading and building are not what the stages cost per
// frame), compared with a reference read from EXR or rendered at the finest settings. Under
// mpirun the combinations, or the frames' tiles, are shared over the ranks (docs/distributed.md).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>

#include <OpenImageIO/imageio.h>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"
#include "voxray/distributed/ranks.h"
#include "voxray/distributed/shared_pass.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

namespace {

struct Rendered {
    Film film;
    double seconds = 0;
};

// One cache for the whole sweep: a field the varied keys leave alone is made once. `ranks`:
// the MPI job's ranks share each frame by tiles (every one of them calls this), or null; the
// film is then rank 0's, or every rank's with `everywhere`.
Rendered render_with(const SweepOptions& options, const std::vector<std::string>& extra, int repeats, FieldCache& fields,
                     const Ranks* ranks, bool everywhere = false) {
    std::vector<std::string> overrides = options.base_overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    const SceneDesc desc = load_scene_file(options.scene, overrides);
    VolumeReadOptions read_options;
    read_options.memory_cap_bytes = options.memory_cap_bytes;
    const RenderScene scene = build_scene(desc, read_options, &fields);
    Rendered out;
    std::vector<double> times;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        out.film = Film(desc.film.width, desc.film.height, AovSet{});
        RenderOptions ro;
        ro.quiet = true;
        ro.threads = options.threads;
        ro.ranks = ranks;
        ro.film_on_every_rank = everywhere;
        times.push_back(render(scene, out.film, ro).seconds);
    }
    std::sort(times.begin(), times.end());
    out.seconds = times[times.size() / 2];
    return out;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
    return s;
}

// A point's figures on their way to rank 0: seconds, RMSE, max abs and mean ΔE2000, as doubles.
constexpr size_t kPointWords = 8;
void pack_point(const SweepPoint& p, std::vector<uint32_t>& out) {
    const double v[] = {p.seconds, p.error.rmse, p.error.max_abs, p.error.mean_de2000};
    static_assert(sizeof v == kPointWords * 4);
    out.resize(out.size() + kPointWords);
    std::memcpy(out.data() + out.size() - kPointWords, v, sizeof v);
}
void unpack_point(const uint32_t* words, SweepPoint& p) {
    double v[4];
    std::memcpy(v, words, sizeof v);
    p.seconds = v[0], p.error.rmse = v[1], p.error.max_abs = v[2], p.error.mean_de2000 = v[3];
}

}  // namespace

Film read_exr_film(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": cannot open reference: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) throw Error(path + ": reference needs R, G, B channels, has " + std::to_string(spec.nchannels));
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()))
        throw Error(path + ": cannot read reference: " + in->geterror());
    Film film(spec.width, spec.height, AovSet{});
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const float* p = &px[i * size_t(spec.nchannels)];
        film.rgba[i] = Vec4f(p[0], p[1], p[2], spec.nchannels > 3 ? p[3] : 1.f);
    }
    return film;
}

SweepRun run_sweep(const SweepOptions& options) {
    SweepRun run;
    FieldCache fields;
    const Ranks* ranks = options.ranks && options.ranks->distributed() ? options.ranks : nullptr;
    const bool talk = !options.quiet && (!ranks || ranks->root());
    Film reference;
    if (!options.reference_exr.empty()) {
        reference = read_exr_film(options.reference_exr);  // every rank reads it (a shared file system)
        run.reference = options.reference_exr;
    } else {
        const std::vector<std::string> ref = sweep_reference_overrides(options);
        if (talk) std::fprintf(stderr, "sweep: reference %s\n", join(ref).c_str());
        // Shared by tiles: the one frame every rank needs (each compares its own renders with it).
        reference = render_with(options, ref, 1, fields, ranks, true).film;
        run.reference = "rendered: " + join(ref);
    }
    const auto combos = sweep_combinations(options.axes);
    run.points.resize(combos.size());
    for (size_t i = 0; i < combos.size(); ++i) run.points[i].overrides = combos[i];
    auto measure = [&](size_t i, const Ranks* sharing) {
        const Rendered r = render_with(options, combos[i], options.repeats, fields, sharing);
        run.points[i].seconds = r.seconds;
        if (!sharing || sharing->root()) run.points[i].error = compare_images(r.film, reference);  // the film is rank 0's
    };
    if (!ranks || combos.size() < size_t(ranks->size())) {
        // One process, or fewer combinations than ranks: each frame shared by all of them.
        for (size_t i = 0; i < combos.size(); ++i) {
            if (talk) std::fprintf(stderr, "sweep: %zu/%zu %s\n", i + 1, combos.size(), join(combos[i]).c_str());
            measure(i, ranks);
        }
    } else {
        // A combination per rank at a time, handed out by rank 0 as the ranks finish, each
        // rendered and timed by one rank with all its threads (rank 0 renders too).
        std::atomic<size_t> finished{0};
        auto done = [&](size_t i, int rank) {
            const size_t n = finished.fetch_add(1) + 1;
            if (talk) std::fprintf(stderr, "sweep: %zu/%zu %s (rank %d)\n", n, combos.size(), join(combos[i]).c_str(), rank);
        };
        SharedPassWork work;
        work.items = combos.size();
        work.chunk = 1;
        work.requests_ahead = 1;  // a combination takes far longer than asking for the next
        work.render = [&](size_t first, size_t last) {
            for (size_t i = first; i < last; ++i) {
                measure(i, nullptr);
                if (ranks->root()) done(i, 0);
            }
        };
        work.pack = [&](size_t first, size_t last, std::vector<uint32_t>& out) {
            for (size_t i = first; i < last; ++i) pack_point(run.points[i], out);
        };
        work.unpack = [&](size_t first, size_t last, const uint32_t* in, size_t count, int from) {
            if (count != (last - first) * kPointWords)
                throw Error("distributed sweep: " + std::to_string(count) + " words for " + std::to_string(last - first) +
                            " combinations (do all ranks run the same sweep?)");
            for (size_t i = first; i < last; ++i, in += kPointWords) unpack_point(in, run.points[i]);
        };
        work.finished = [&](size_t first, size_t last, int from) {
            for (size_t i = first; i < last; ++i) done(i, from);
        };
        run_shared_pass(*ranks, work, nullptr);
        if (!ranks->root()) {
            run.points.clear();  // rank 0 has them
            return run;
        }
    }
    std::vector<double> t, e;
    for (const SweepPoint& p : run.points) { t.push_back(p.seconds); e.push_back(p.error.mean_de2000); }
    const std::vector<bool> front = pareto_front(t, e);
    for (size_t i = 0; i < run.points.size(); ++i) run.points[i].pareto = front[i];
    return run;
}

}  // namespace voxray
