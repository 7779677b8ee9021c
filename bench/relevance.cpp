// bench/relevance: time per frame of the relevance-adaptive modes (seed 000) against plain DVR
// on the same scene, measured in one run: a Shepp-Logan phantom (u16) with the naive
// classification of scenes/adaptive-dvr.toml, shaded, step 0.5 voxel. One row per mode x
// relevance function, then the map's filters (Gaussian, downsample 2 and 4) with the binary
// function. The frame time includes pass 1 (the relevance map), as a frame does; "map s" is
// pass 1 alone.
//   bench/relevance [--size N] [--dims N] [--frames N] [--json]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "median_seconds.h"
#include "voxray/camera/camera.h"
#include "voxray/integrator/relevance.h"
#include "voxray/integrator/render.h"
#include "voxray/volume/phantom/phantom.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

struct Args {
    int size = 256, dims = 128, frames = 3;
    bool json = false;
};

Args parse_args(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        int* value = s == "--size" ? &a.size : s == "--dims" ? &a.dims : s == "--frames" ? &a.frames : nullptr;
        if (s == "--json") a.json = true;
        else if (value && i + 1 < argc) *value = std::stoi(argv[++i]);
        else { std::fprintf(stderr, "usage: relevance [--size N] [--dims N] [--frames N] [--json]\n"); std::exit(2); }
    }
    a.frames = std::max(1, a.frames);
    return a;
}

SceneDesc bench_scene(const Args& a, const Volume& v) {
    SceneDesc d;
    d.path = "<bench/relevance>";
    d.film.width = d.film.height = a.size;
    d.camera.fov_deg = 30.0;  // framed automatically: the phantom's bounds fill the view
    VolumeDesc vd;
    vd.name = "phantom";
    vd.step = 0.5f;
    const float lo = float(v.min_value()), hi = float(v.max_value());
    const float t = lo + 0.12f * (hi - lo);
    vd.opacity = LinearOpacity({{lo, 0.f, 0.f}, {t, 0.f, 0.f}, {t + 0.001f * (hi - lo), 1.f, 0.f}, {hi, 1.f, 0.f}});
    const Material dark{Vec3f(0.85f, 0.4f, 0.35f), 0.f, 0.7f, 0.2f, 10.f}, bright{Vec3f(0.95f, 0.93f, 0.88f), 0.f, 0.7f, 0.2f, 10.f};
    vd.material = LinearMaterial({{lo, dark, 0.f, nullptr}, {hi, bright, 0.f, nullptr}});
    d.volumes.push_back(vd);
    Light head;
    head.headlight = true;
    d.lights.push_back(head);
    return d;
}

// Median seconds per frame, and of pass 1 alone (the relevance map; 0 for plain DVR).
std::pair<double, double> frame_seconds(const Args& a, const SceneDesc& d, const Volume& vol) {
    std::vector<Volume> vols;
    vols.push_back(vol);
    RenderScene scene = build_scene(d, std::move(vols));
    Film film(a.size, a.size, AovSet{});
    const double frame = bench::median_render_seconds(scene, film, a.frames);
    if (d.render.mode == RayMode::dvr) return {frame, 0.0};
    const Camera camera(scene.camera, a.size, a.size);
    std::vector<double> t;
    for (int i = 0; i < a.frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const RelevanceMap map = relevance_map(scene, camera);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return {frame, t[t.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
    const Args a = parse_args(argc, argv);
    PhantomSpec spec;
    spec.kind = PhantomKind::shepp_logan;
    spec.dims = Vec3i(a.dims);
    spec.type = VoxelType::u16;
    spec.background = 0;
    spec.material = 1000;
    Volume vol = make_phantom(spec);
    vol.update_range();
    if (!a.json)
        std::printf("bench/relevance: %d^3 Shepp-Logan (u16), %dx%d, step 0.5 voxel, shaded, median of %d frames (wall time, all cores)\n%-40s %10s %10s %10s\n",
                    a.dims, a.size, a.size, a.frames, "configuration", "s/frame", "map s", "vs dvr");
    struct Config { std::string name; RayMode mode; RelevanceDesc rel; };
    std::vector<Config> configs{{"dvr", RayMode::dvr, {}}};
    for (RayMode mode : {RayMode::adaptive_dvr, RayMode::adaptive_additive})
        for (RelevanceFunction f : {RelevanceFunction::binary, RelevanceFunction::gradient, RelevanceFunction::gradient_threshold,
                                    RelevanceFunction::laplacian, RelevanceFunction::boundary}) {
            RelevanceDesc rel;
            rel.function = f;
            configs.push_back({std::string(mode == RayMode::adaptive_dvr ? "adaptive_dvr " : "adaptive_additive ") + name_of(f), mode, rel});
        }
    RelevanceDesc g;
    g.filter = RelevanceFilter::gaussian;
    configs.push_back({"adaptive_dvr binary gaussian sigma 1", RayMode::adaptive_dvr, g});
    for (int s : {2, 4}) {
        RelevanceDesc d;
        d.downsample = s;
        configs.push_back({"adaptive_dvr binary downsample " + std::to_string(s), RayMode::adaptive_dvr, d});
    }
    double dvr_s = 0.0;
    for (const Config& c : configs) {
        SceneDesc d = bench_scene(a, vol);
        d.render.mode = c.mode;
        d.render.relevance = c.rel;
        const auto [t, map_s] = frame_seconds(a, d, vol);
        if (c.mode == RayMode::dvr) dvr_s = t;
        if (a.json)
            std::printf("{\"bench\":\"relevance\",\"config\":\"%s\",\"dims\":%d,\"size\":%d,\"frame_s\":%.4f,\"map_s\":%.4f,"
                        "\"ratio_to_dvr\":%.3f}\n",
                        c.name.c_str(), a.dims, a.size, t, map_s, t / dvr_s);
        else
            std::printf("%-40s %10.4f %10.4f %10.2f\n", c.name.c_str(), t, map_s, t / dvr_s);
        std::fflush(stdout);
    }
}
