// Rendering a sweep: each combination as --set overrides of the scene, timed as the median of
// `repeats` renders (render time only: loading and building are not what the stages cost per
// frame), compared with a reference read from EXR or rendered at the finest settings.
#include <algorithm>
#include <cstdio>

#include <OpenImageIO/imageio.h>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

namespace {

struct Rendered {
    Film film;
    double seconds = 0;
};

// One cache for the whole sweep: a field the varied keys leave alone is made once.
Rendered render_with(const SweepOptions& options, const std::vector<std::string>& extra, int repeats, FieldCache& fields) {
    std::vector<std::string> overrides = options.base_overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    const SceneDesc desc = load_scene_file(options.scene, overrides);
    const RenderScene scene = build_scene(desc, VolumeReadOptions{}, &fields);
    Rendered out;
    std::vector<double> times;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        out.film = Film(desc.film.width, desc.film.height, AovSet{});
        RenderOptions ro;
        ro.quiet = true;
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
    Film reference;
    if (!options.reference_exr.empty()) {
        reference = read_exr_film(options.reference_exr);
        run.reference = options.reference_exr;
    } else {
        const std::vector<std::string> ref = sweep_reference_overrides(options);
        if (!options.quiet) std::fprintf(stderr, "sweep: reference %s\n", join(ref).c_str());
        reference = render_with(options, ref, 1, fields).film;
        run.reference = "rendered: " + join(ref);
    }
    const auto combos = sweep_combinations(options.axes);
    for (size_t i = 0; i < combos.size(); ++i) {
        if (!options.quiet) std::fprintf(stderr, "sweep: %zu/%zu %s\n", i + 1, combos.size(), join(combos[i]).c_str());
        const Rendered r = render_with(options, combos[i], options.repeats, fields);
        SweepPoint p;
        p.overrides = combos[i];
        p.seconds = r.seconds;
        p.error = compare_images(r.film, reference);
        run.points.push_back(p);
    }
    std::vector<double> t, e;
    for (const SweepPoint& p : run.points) { t.push_back(p.seconds); e.push_back(p.error.mean_de2000); }
    const std::vector<bool> front = pareto_front(t, e);
    for (size_t i = 0; i < run.points.size(); ++i) run.points[i].pareto = front[i];
    return run;
}

}  // namespace voxray
