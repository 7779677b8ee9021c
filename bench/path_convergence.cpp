// bench/path_convergence: RMSE against time for the path tracer, uniform against adaptive
// sampling, on one scene (default the cranium peer scene, scenes/cranium-path.toml, which needs
// ../shared/data). A reference is rendered first with another seed (its samples must not be the
// ones it judges: a render sharing them looks closer than it is) -- --reference-spp, or read
// from --reference EXR if it exists, written there otherwise; then uniform renders at 4..256 spp
// and adaptive ones at noise targets 20 %..5 %, each timed and compared with the reference
// (RMSE over pixels and RGB). Prints the table and JSON lines and writes the chart (SVG, log-log).
//   bench/path_convergence [--scene S.toml] [--size N] [--reference-spp N] [--reference R.exr]
//                          [--svg docs/images/path-convergence.svg]
#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "voxray/film/image_output.h"
#include "voxray/integrator/render.h"
#include "voxray/report/svg_charts.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

struct Point {
    double seconds, rmse, mean_spp, estimate;
};

double rmse(const Film& a, const std::vector<float>& ref) {
    double s = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.rgba[i][c]) - double(ref[i * 4 + size_t(c)]);
            s += d * d;
        }
    return std::sqrt(s / double(a.rgba.size() * 3));
}

std::vector<float> read_rgba(const std::string& path, int size) {
    auto in = OIIO::ImageInput::open(path);
    if (!in || in->spec().width != size || in->spec().height != size) return {};
    std::vector<float> px(size_t(size) * size_t(size) * 4);
    if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data())) return {};
    return px;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string src = VOXRAY_SOURCE_DIR;
    std::string scene_file = src + "/scenes/cranium-path.toml", ref_path, svg = src + "/docs/images/path-convergence.svg";
    int size = 128, ref_spp = 4096;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string s = argv[i];
        if (s == "--scene") scene_file = argv[i + 1];
        else if (s == "--size") size = std::stoi(argv[i + 1]);
        else if (s == "--reference-spp") ref_spp = std::stoi(argv[i + 1]);
        else if (s == "--reference") ref_path = argv[i + 1];
        else if (s == "--svg") svg = argv[i + 1];
        else {
            std::fprintf(stderr, "usage: path_convergence [--scene S] [--size N] [--reference-spp N] [--reference R.exr] [--svg OUT]\n");
            return 2;
        }
    }
    if (ref_path.empty()) ref_path = (std::filesystem::temp_directory_path() / ("voxray-convergence-ref-" + std::to_string(size) + ".exr")).string();
    auto load = [&](int spp, int seed = 0) {
        std::vector<std::string> sets = {"film.width=" + std::to_string(size), "film.height=" + std::to_string(size),
                                         "film.spp=" + std::to_string(spp), "render.mode=\"path\""};
        if (seed) sets.push_back("film.seed=" + std::to_string(seed));
        return build_scene(load_scene_file(scene_file, sets));
    };
    std::printf("path_convergence: %s, %dx%d, reference %d spp (%s), 2 threads\n", scene_file.c_str(), size, size, ref_spp,
                ref_path.c_str());
    std::vector<float> ref = read_rgba(ref_path, size);
    if (ref.empty()) {
        const RenderScene scene = load(ref_spp, 7919);
        Film film(size, size, AovSet{});
        RenderOptions o;
        o.quiet = true;
        const RenderStats s = render(scene, film, o);
        OutputOptions out;
        out.exr_half = false;
        write_image(film, ref_path, out);
        ref = read_rgba(ref_path, size);
        std::printf("reference rendered in %.1f s, estimated relative error %.4f\n", s.seconds, s.error_estimate);
    }
    auto run = [&](int spp, RenderBudget budget) {
        const RenderScene scene = load(spp);
        Film film(size, size, AovSet{});
        RenderOptions o;
        o.quiet = true;
        o.threads = 2;
        o.budget = budget;
        const RenderStats s = render(scene, film, o);
        const double mean_spp = double(s.counters.rays) / double(size * size);
        return Point{s.seconds, rmse(film, ref), mean_spp, s.error_estimate};
    };
    std::printf("%-10s %-10s %10s %10s %10s %10s\n", "sampling", "setting", "seconds", "mean spp", "RMSE", "estimate");
    report::ScatterSeries uniform{"uniform", "#1f77b4", {}, true, false}, adaptive{"adaptive (3x3 rule)", "#d62728", {}, true, false};
    auto print = [&](const char* kind, const std::string& setting, const Point& p) {
        std::printf("%-10s %-10s %10.3f %10.1f %10.5f %10.4f\n", kind, setting.c_str(), p.seconds, p.mean_spp, p.rmse, p.estimate);
        std::printf("{\"bench\":\"path_convergence\",\"sampling\":\"%s\",\"setting\":\"%s\",\"seconds\":%.4f,\"mean_spp\":%.2f,"
                    "\"rmse\":%.6f,\"estimate\":%.5f}\n",
                    kind, setting.c_str(), p.seconds, p.mean_spp, p.rmse, p.estimate);
    };
    for (int spp : {4, 8, 16, 32, 64, 128, 256}) {
        const Point p = run(spp, RenderBudget{});
        print("uniform", std::to_string(spp) + " spp", p);
        uniform.points.push_back({p.seconds, p.rmse, std::to_string(spp) + " spp"});
    }
    for (double target : {0.2, 0.14, 0.1, 0.07, 0.05}) {
        RenderBudget b;
        b.adaptive = true;
        b.noise = target;
        const Point p = run(65536, b);
        char label[32];
        std::snprintf(label, sizeof label, "%.1f %%", 100 * target);
        print("adaptive", label, p);
        adaptive.points.push_back({p.seconds, p.rmse, label});
    }
    report::ScatterChart chart;
    chart.title = "Path tracer convergence: " + std::filesystem::path(scene_file).filename().string() + ", " +
                  std::to_string(size) + "x" + std::to_string(size);
    chart.x = {"render time (s, 2 threads)", report::AxisScale::log};
    chart.y = {"RMSE against " + std::to_string(ref_spp) + " spp", report::AxisScale::log};
    chart.series = {uniform, adaptive};
    std::ofstream(svg) << report::svg_scatter(chart);
    std::printf("wrote %s\n", svg.c_str());
    return 0;
}
