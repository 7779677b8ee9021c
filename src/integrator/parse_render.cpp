// [render] -> RenderDesc.
#include "voxray/integrator/render_desc.h"

#include "voxray/scene/toml_reader.h"

namespace voxray {

namespace {

DepthCueDesc parse_depth_cue(const toml::table& table, const std::string& file) {
    scene::TableReader r(table, file, "[render].depth_cue", {"mode", "density", "start", "end"});
    DepthCueDesc cue;
    if (auto v = r.choice("mode", {"none", "exponential", "linear"}))
        cue.mode = *v == "exponential" ? DepthCueMode::exponential : *v == "linear" ? DepthCueMode::linear : DepthCueMode::none;
    if (auto v = r.number("density", 0.0, 1e6)) cue.density = float(*v);
    if (auto v = r.number("start", 0.0)) cue.start = float(*v);
    if (auto v = r.number("end", 0.0)) cue.end = float(*v);
    if (cue.mode == DepthCueMode::linear && !(cue.end > cue.start))
        r.fail("end", "must be greater than start (" + std::to_string(cue.start) + "), got " + std::to_string(cue.end));
    r.finish();
    return cue;
}

// [render.relevance] (seed 000): the relevance function, T_max and the map's filters.
RelevanceDesc parse_relevance(const toml::table& table, const std::string& file) {
    scene::TableReader r(table, file, "[render].relevance",
                         {"function", "t_max", "gradient_threshold", "laplacian_threshold", "filter", "sigma", "downsample",
                          "depth_colouring"});
    RelevanceDesc d;
    if (auto v = r.choice("function", {"binary", "gradient", "gradient_threshold", "laplacian", "boundary"})) {
        const std::string& f = *v;
        d.function = f == "gradient" ? RelevanceFunction::gradient : f == "gradient_threshold" ? RelevanceFunction::gradient_threshold
                   : f == "laplacian" ? RelevanceFunction::laplacian : f == "boundary" ? RelevanceFunction::boundary
                   : RelevanceFunction::binary;
    }
    if (auto v = r.number("t_max", 1e-6, 1.0)) d.t_max = float(*v);
    if (auto v = r.number("gradient_threshold", 0.0, 1.0)) d.gradient_threshold = float(*v);
    if (auto v = r.number("laplacian_threshold", 0.0, 1.0)) d.laplacian_threshold = float(*v);
    if (auto v = r.choice("filter", {"none", "gaussian"})) d.filter = *v == "gaussian" ? RelevanceFilter::gaussian : RelevanceFilter::none;
    if (auto v = r.number("sigma", 0.1, 64.0)) d.sigma = float(*v);
    if (auto v = r.integer("downsample", 1, 64)) d.downsample = int(*v);
    if (auto v = r.number("depth_colouring", 0.0, 1.0)) d.depth_colouring = float(*v);
    r.finish();
    return d;
}

}  // namespace

RenderDesc parse_render_desc(const toml::table& table, const std::string& file) {
    scene::TableReader r(table, file, "[render]",
                         {"mode", "aov_threshold", "colour", "window", "normalisation", "iso", "refinement",
                          "refine_steps", "depth_cue", "shadows", "absorption_length", "relevance", "two_level", "path"});
    RenderDesc render;
    if (auto v = r.choice("mode", {"dvr", "mip", "minip", "sum", "average", "isosurface", "absorption", "adaptive_dvr",
                                     "adaptive_additive", "two_level", "path"})) {
        const std::string& m = *v;
        render.mode = m == "mip" ? RayMode::mip : m == "minip" ? RayMode::minip : m == "sum" ? RayMode::sum
                    : m == "average" ? RayMode::average : m == "isosurface" ? RayMode::isosurface
                    : m == "absorption" ? RayMode::absorption : m == "adaptive_dvr" ? RayMode::adaptive_dvr
                    : m == "adaptive_additive" ? RayMode::adaptive_additive : m == "two_level" ? RayMode::two_level
                    : m == "path" ? RayMode::path : RayMode::dvr;
    }
    render.mode_loc = r.loc("mode");
    if (auto v = r.number("aov_threshold", 1e-6, 1.0)) render.aov_threshold = float(*v);
    if (auto v = r.choice("colour", {"window", "classified"}))
        render.colour = *v == "classified" ? ProjectionColour::classified : ProjectionColour::window;
    if (auto v = r.numbers("window", 2, 2)) {
        if (!((*v)[1] > (*v)[0]))
            r.fail("window", "must be [lo, hi] with hi > lo, got [" + std::to_string((*v)[0]) + ", " +
                                 std::to_string((*v)[1]) + "]");
        render.window_lo = float((*v)[0]);
        render.window_hi = float((*v)[1]);
    }
    if (auto v = r.choice("normalisation", {"none", "length", "max"}))
        render.normalisation = *v == "none" ? SumNormalisation::none : *v == "max" ? SumNormalisation::max : SumNormalisation::length;
    if (auto v = r.number("iso")) { render.iso = float(*v); render.iso_set = true; }
    if (auto v = r.choice("refinement", {"none", "bisection", "secant"}))
        render.refinement = *v == "none" ? Refinement::none : *v == "bisection" ? Refinement::bisection : Refinement::secant;
    if (auto v = r.integer("refine_steps", 0, 64)) render.refine_steps = int(*v);
    if (const toml::table* cue = r.subtable("depth_cue")) render.depth_cue = parse_depth_cue(*cue, file);
    if (auto v = r.boolean("shadows")) render.shadows = *v;
    if (auto v = r.number("absorption_length", 1e-6)) render.absorption_length = float(*v);
    if (const toml::table* rel = r.subtable("relevance")) render.relevance = parse_relevance(*rel, file);
    if (const toml::table* t = r.subtable("two_level")) {
        scene::TableReader tl(*t, file, "[render].two_level", {"global"});
        if (auto v = tl.choice("global", {"dvr", "mip"})) render.two_level_global = *v == "mip" ? TwoLevelGlobal::mip : TwoLevelGlobal::dvr;
        tl.finish();
    }
    if (const toml::table* t = r.subtable("path")) {
        scene::TableReader p(*t, file, "[render].path", {"max_depth", "rr_depth", "max_transparent", "strategy"});
        if (auto v = p.choice("strategy", {"mis", "light", "bsdf"}))
            render.path.strategy = *v == "light" ? LightStrategy::light : *v == "bsdf" ? LightStrategy::bsdf : LightStrategy::mis;
        if (auto v = p.integer("max_depth", 0, 1024)) render.path.max_depth = int(*v);
        if (auto v = p.integer("rr_depth", 0, 1024)) render.path.rr_depth = int(*v);
        if (auto v = p.integer("max_transparent", 0, 1024)) render.path.max_transparent = int(*v);
        p.finish();
    }
    r.finish();
    return render;
}

}  // namespace voxray
