// voxray post IN -o OUT --filter NAME [...]: one post-render enhancement step (seed 002 §3) on
// an image already rendered. The options become a [[post]] table and go through the scene's
// parser (post/parse_post.h), so they are checked, named and suggested exactly as in a scene.
//
// Input: an EXR is scene-linear, premultiplied (OpenEXR's convention), taken as linear Rec.709;
// a PNG/TIFF/JPEG is display-referred, decoded with the sRGB curve and premultiplied by its
// straight alpha. Output goes through film/image_output.h (atomic, colour-managed), as a render.
// An EXR's denoiser features (albedo.R/G/B, normal.X/Y/Z, variance.R/G/B, as the path tracer
// writes them) come along into the film: --filter denoise needs the first two.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/film/image_output.h"
#include "voxray/post/apply_post.h"
#include "voxray/post/parse_post.h"

namespace voxray::app {

namespace {

struct PostArgs {
    std::string input, output, filter;
    std::optional<long long> size;
    std::optional<std::string> space, kernel, method, direction;
    std::optional<double> brightness, contrast, amount;
    std::optional<long long> iterations;
    std::optional<double> sigma_luminance, sigma_normal, sigma_albedo;
    std::optional<bool> demodulate;
    std::string display = "sRGB", view = "Standard";
};

bool is_exr(const std::string& path) {
    return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".exr") == 0 || path.compare(path.size() - 4, 4, ".EXR") == 0);
}

// The channel indices of layer.X/Y/Z (or .R/G/B) in `spec`, or empty if any is missing.
std::vector<int> layer_channels(const OIIO::ImageSpec& spec, const std::string& layer, const char* xyz) {
    std::vector<int> idx;
    for (int c = 0; c < 3; ++c) {
        const int i = spec.channelindex(layer + "." + xyz[c]);
        if (i < 0) return {};
        idx.push_back(i);
    }
    return idx;
}

Film read_film(const std::string& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // PNG/TIFF alpha as stored: straight
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) throw Error(SourceLoc{path}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int nc = spec.nchannels;
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(nc));
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data()))
        throw Error(SourceLoc{path}, "cannot read image: " + in->geterror());
    const bool linear = is_exr(path);
    const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : (nc == 2 || nc >= 4 ? nc - 1 : -1);
    const std::vector<int> albedo = layer_channels(spec, "albedo", "RGB"), normal = layer_channels(spec, "normal", "XYZ"),
                           variance = layer_channels(spec, "variance", "RGB");
    AovSet aovs;
    aovs.albedo = linear && !albedo.empty();
    aovs.feature_normal = linear && !normal.empty();
    aovs.variance = linear && !variance.empty();
    Film film(spec.width, spec.height, aovs);
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const float* p = &px[i * size_t(nc)];
        const float a = alpha >= 0 ? p[alpha] : 1.f;
        Vec4f& c = film.rgba[i];
        for (int ch = 0; ch < 3; ++ch) {
            const float v = p[nc >= 3 ? ch : 0];  // grey images: one channel for R, G and B
            c[ch] = linear ? v : srgb_decode(v) * a;
        }
        c.a = a;
        film.done[i] = 1;
        const auto get = [&](const std::vector<int>& ch) { return Vec3f(p[ch[0]], p[ch[1]], p[ch[2]]); };
        if (aovs.albedo) film.albedo[i] = get(albedo);
        if (aovs.feature_normal) film.feature_normal[i] = get(normal);
        if (aovs.variance) film.variance[i] = get(variance);
    }
    return film;
}

int run_post(const PostArgs& args, const GlobalOptions& global) {
    std::string why;
    if (!is_supported_image_path(args.output, &why)) throw Error(args.output + ": " + why);
    toml::table t;
    t.insert("filter", args.filter);
    if (args.size) t.insert("size", *args.size);
    if (args.space) t.insert("space", *args.space);
    if (args.kernel) t.insert("kernel", *args.kernel);
    if (args.method) t.insert("method", *args.method);
    if (args.direction) t.insert("direction", *args.direction);
    if (args.brightness) t.insert("brightness", *args.brightness);
    if (args.contrast) t.insert("contrast", *args.contrast);
    if (args.amount) t.insert("amount", *args.amount);
    if (args.iterations) t.insert("iterations", *args.iterations);
    if (args.sigma_luminance) t.insert("sigma_luminance", *args.sigma_luminance);
    if (args.sigma_normal) t.insert("sigma_normal", *args.sigma_normal);
    if (args.sigma_albedo) t.insert("sigma_albedo", *args.sigma_albedo);
    if (args.demodulate) t.insert("demodulate", *args.demodulate);
    const PostStep step = parse_post_step(t, "voxray post", "option");
    if (!args.display.empty()) check_display_view(args.display, args.view);

    Film film = read_film(args.input);
    if (step.kind == PostStep::Kind::denoise && (film.albedo.empty() || film.feature_normal.empty()))
        throw Error(SourceLoc{args.input}, std::string("--filter denoise needs the path tracer's features, and this image has no ") +
                                               (film.albedo.empty() ? "albedo.R/G/B" : "normal.X/Y/Z") +
                                               " channels: render an EXR with render.mode = \"path\" (voxray render ... --mode path -o IN.exr)");
    const auto t0 = std::chrono::steady_clock::now();
    apply_post({step}, film);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    OutputOptions o;
    o.display = args.display;
    o.view = args.view;
    const bool denoise = step.kind == PostStep::Kind::denoise;
    o.exr_half = !denoise;  // as a path render's EXR: full float, half would round the low-noise tail
    write_image(film, args.output, o);

    if (global.json) {
        nlohmann::json j{{"input", args.input}, {"output", args.output}, {"filter", post_kind_name(step.kind)},
                         {"size", step.size}, {"space", step.space == PostStep::Space::display ? "display" : "linear"},
                         {"width", film.width()}, {"height", film.height()}, {"seconds", seconds}};
        if (denoise) j["iterations"] = step.denoise.iterations;
        std::cout << j.dump(2) << "\n";
    } else if (!global.quiet && denoise) {
        std::fprintf(stderr, "voxray: wrote %s (%dx%d, denoise, %d iterations, %.1f ms)\n", args.output.c_str(), film.width(),
                     film.height(), step.denoise.iterations, seconds * 1e3);
    } else if (!global.quiet) {
        std::fprintf(stderr, "voxray: wrote %s (%dx%d, %s %dx%d in %s space, %.1f ms)\n", args.output.c_str(),
                     film.width(), film.height(), post_kind_name(step.kind), step.size, step.size,
                     step.space == PostStep::Space::display ? "display" : "linear", seconds * 1e3);
    }
    return 0;
}

}  // namespace

Command add_post_command(CLI::App& root, GlobalOptions& global) {
    auto a = std::make_shared<PostArgs>();
    CLI::App* sub = root.add_subcommand("post", "Post-render enhancement of an image: brightness/contrast, smooth, sharpen, "
                                                "edges, emboss, median; the path tracer's denoiser (docs/scene-format.md, [[post]]; docs/denoising.md)");
    sub->add_option("input", a->input, "Image to filter: .exr (scene-linear) or .png/.tif/.jpg (sRGB)")
        ->required()->check(CLI::ExistingFile);
    sub->add_option("-o,--output", a->output, "Output image: .png/.tif/.jpg (display-referred) or .exr")->required();
    sub->add_option("--filter", a->filter, "brightness_contrast, smooth, sharpen, edges, emboss, median or denoise")->required();
    sub->add_option("--size", a->size, "Window: 3, 5 or 7 (default 3)");
    sub->add_option("--space", a->space, "display (default: sRGB-encoded values) or linear");
    sub->add_option("--brightness", a->brightness, "brightness_contrast: added, in [-1, 1] (default 0)");
    sub->add_option("--contrast", a->contrast, "brightness_contrast: slope about 0.5, in [0, 100] (default 1)");
    sub->add_option("--kernel", a->kernel, "smooth: box (default) or gaussian");
    sub->add_option("--amount", a->amount, "sharpen: out = p + amount (p - blur), in [0, 10] (default 1)");
    sub->add_option("--method", a->method, "edges: sobel (default) or laplacian");
    sub->add_option("--direction", a->direction, "emboss: where the light comes from: n ne e se s sw w nw (default nw)");
    sub->add_option("--iterations", a->iterations, "denoise: a-trous passes, 1-10 (default 5)");
    sub->add_option("--sigma-luminance", a->sigma_luminance, "denoise: luminance edge-stop in noise standard deviations (default 4)");
    sub->add_option("--sigma-normal", a->sigma_normal, "denoise: normal edge-stop (default 0.6)");
    sub->add_option("--sigma-albedo", a->sigma_albedo, "denoise: albedo edge-stop (default 0.3)");
    sub->add_option("--demodulate", a->demodulate, "denoise: filter colour / albedo, then multiply back (default false)");
    sub->add_option("--display", a->display, "OpenColorIO display for .png/.tif/.jpg")->capture_default_str();
    sub->add_option("--view", a->view, "OpenColorIO view of that display")->capture_default_str();
    sub->add_flag("--json", global.json, "Print what was done as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No summary line");
    return Command{sub, [a, &global] { return run_post(*a, global); }};
}

}  // namespace voxray::app
