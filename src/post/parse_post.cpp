// [[post]] table -> PostStep: the filter name first, then the keys that filter understands.
#include "voxray/post/parse_post.h"

#include "voxray/scene/toml_reader.h"

namespace voxray {

namespace {

const std::vector<std::string> kSpaces{"display", "linear"};
const std::vector<std::string> kDirections{"n", "ne", "e", "se", "s", "sw", "w", "nw"};

// The keys each filter's table may hold: `filter`, `space` (but for the denoiser, which works
// on linear values only) and its own.
std::vector<std::string> keys_of(PostStep::Kind kind) {
    std::vector<std::string> keys{"filter"};
    if (kind != PostStep::Kind::denoise) keys.push_back("space");
    switch (kind) {
        case PostStep::Kind::brightness_contrast: keys.insert(keys.end(), {"brightness", "contrast"}); break;
        case PostStep::Kind::smooth: keys.insert(keys.end(), {"size", "kernel"}); break;
        case PostStep::Kind::sharpen: keys.insert(keys.end(), {"size", "amount"}); break;
        case PostStep::Kind::edges: keys.insert(keys.end(), {"size", "method"}); break;
        case PostStep::Kind::emboss: keys.insert(keys.end(), {"size", "direction"}); break;
        case PostStep::Kind::median: keys.push_back("size"); break;
        case PostStep::Kind::denoise:
            keys.insert(keys.end(), {"iterations", "sigma_luminance", "sigma_normal", "sigma_albedo", "demodulate"});
            break;
    }
    return keys;
}

DenoiseParams read_denoise(scene::TableReader& r) {
    DenoiseParams d;
    d.iterations = int(r.integer("iterations", 1, 10).value_or(d.iterations));
    d.sigma_luminance = r.number("sigma_luminance", 1e-3, 1e3).value_or(d.sigma_luminance);
    d.sigma_normal = r.number("sigma_normal", 1e-3, 1e3).value_or(d.sigma_normal);
    d.sigma_albedo = r.number("sigma_albedo", 1e-3, 1e3).value_or(d.sigma_albedo);
    d.demodulate = r.boolean("demodulate").value_or(d.demodulate);
    return d;
}

int read_size(scene::TableReader& r) {
    const auto size = r.integer("size", 3, 7);
    if (!size) return 3;
    if (*size % 2 == 0) r.fail("size", "must be 3, 5 or 7 (an odd window), got " + std::to_string(*size));
    return int(*size);
}

}  // namespace

const std::vector<std::string>& post_filter_names() {
    static const std::vector<std::string> names{"brightness_contrast", "smooth", "sharpen", "edges", "emboss", "median", "denoise"};
    return names;
}

const char* post_kind_name(PostStep::Kind kind) {
    return post_filter_names()[size_t(kind)].c_str();
}

PostStep parse_post_step(const toml::table& table, const std::string& file, const std::string& where) {
    const auto name = scene::TableReader(table, file, where, {}).choice("filter", post_filter_names());
    if (!name)
        throw Error(scene::loc_of(table, file), where + ": filter is required: one of brightness_contrast, smooth, "
                                                        "sharpen, edges, emboss, median, denoise");
    PostStep step;
    step.loc = scene::loc_of(table, file);
    for (size_t i = 0; i < post_filter_names().size(); ++i)
        if (post_filter_names()[i] == *name) step.kind = PostStep::Kind(i);

    scene::TableReader r(table, file, where + " (" + *name + ")", keys_of(step.kind));
    if (auto s = r.choice("space", kSpaces)) step.space = *s == "linear" ? PostStep::Space::linear : PostStep::Space::display;
    switch (step.kind) {
        case PostStep::Kind::brightness_contrast:
            step.brightness = r.number("brightness", -1.0, 1.0).value_or(0.0);
            step.contrast = r.number("contrast", 0.0, 100.0).value_or(1.0);
            break;
        case PostStep::Kind::smooth:
            step.size = read_size(r);
            if (auto k = r.choice("kernel", {"box", "gaussian"}))
                step.smooth = *k == "gaussian" ? PostStep::SmoothKernel::binomial : PostStep::SmoothKernel::box;
            break;
        case PostStep::Kind::sharpen:
            step.size = read_size(r);
            step.amount = r.number("amount", 0.0, 10.0).value_or(1.0);
            break;
        case PostStep::Kind::edges:
            step.size = read_size(r);
            if (auto m = r.choice("method", {"sobel", "laplacian"}))
                step.edges = *m == "laplacian" ? PostStep::EdgeMethod::laplacian : PostStep::EdgeMethod::sobel;
            break;
        case PostStep::Kind::emboss:
            step.size = read_size(r);
            if (auto d = r.choice("direction", kDirections))
                for (size_t i = 0; i < kDirections.size(); ++i)
                    if (kDirections[i] == *d) step.direction = PostStep::Direction(i);
            break;
        case PostStep::Kind::median: step.size = read_size(r); break;
        case PostStep::Kind::denoise:
            step.space = PostStep::Space::linear;
            step.denoise = read_denoise(r);
            break;
    }
    r.finish();
    return step;
}

}  // namespace voxray
