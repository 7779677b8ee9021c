// bench/two_level: the time cost of two-level volume rendering (seed 001) against plain DVR of
// the same volume, measured in one run: scenes/focus-context.toml (three objects by threshold:
// MIP hull, DVR focus, contour brain) at --size^2, its volume rendered once as plain DVR with
// the focus object's transfer function, and once two-level with a single DVR object over the
// whole value range (the segmentation's own overhead). Prints seconds per frame (median of
// --frames), the ratio to DVR, build seconds (segmentation) and object memory.
#include <cstdio>
#include <string>

#include "median_seconds.h"
#include "voxray/core/progress.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

SceneDesc load(int size, const std::vector<std::string>& sets) {
    std::vector<std::string> overrides = {"film.width=" + std::to_string(size), "film.height=" + std::to_string(size)};
    overrides.insert(overrides.end(), sets.begin(), sets.end());
    return load_scene_file(std::string(VOXRAY_SOURCE_DIR) + "/scenes/focus-context.toml", overrides);
}

}  // namespace

int main(int argc, char** argv) {
    int size = 384, frames = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string s = argv[i];
        if (s == "--size") size = std::stoi(argv[i + 1]);
        else if (s == "--frames") frames = std::max(1, std::stoi(argv[i + 1]));
        else { std::fprintf(stderr, "usage: two_level [--size N] [--frames N]\n"); return 2; }
    }
    // Plain DVR: the same volume, the focus object's transfer function as the volume's.
    SceneDesc dvr = load(size, {"render.mode=\"dvr\""});
    dvr.volumes[0].opacity = dvr.volumes[0].objects[1].classifier;
    dvr.volumes[0].material = dvr.volumes[0].objects[1].material;
    dvr.volumes[0].objects.clear();
    SceneDesc single = load(size, {});
    ObjectDesc all = single.volumes[0].objects[1];
    all.range = {0.f, 1000.f};
    all.modulate = ModulationDesc{};
    single.volumes[0].objects = {all};
    single.volumes[0].opacity = all.classifier;
    const SceneDesc two_level = load(size, {});
    const SceneDesc mip_of_mip = load(size, {"render.two_level.global=\"mip\""});

    struct Case { const char* name; const SceneDesc* desc; };
    const Case cases[] = {{"dvr", &dvr}, {"two_level 1 dvr object", &single}, {"focus-context", &two_level},
                          {"focus-context mip-of-mip", &mip_of_mip}};
    std::printf("two_level bench: %dx%d, Shepp-Logan 128^3 u16, median of %d frames\n", size, size, frames);
    std::printf("%-26s %10s %8s %10s %12s\n", "scene", "s/frame", "vs dvr", "build s", "object MiB");
    double dvr_s = 0.0;
    for (const Case& c : cases) {
        const RenderScene scene = build_scene(*c.desc);
        Film film(size, size, AovSet{});
        const double t = bench::median_render_seconds(scene, film, frames);
        if (dvr_s == 0.0) dvr_s = t;
        std::printf("%-26s %10.4f %8.2f %10.3f %12.2f\n", c.name, t, t / dvr_s, scene.stats.build_seconds,
                    double(scene.stats.object_bytes) / double(1 << 20));
        std::printf("{\"bench\":\"two_level\",\"scene\":\"%s\",\"size\":%d,\"frame_s\":%.5f,\"ratio_to_dvr\":%.3f,\"peak_mib\":%.1f}\n",
                    c.name, size, t, t / dvr_s, peak_memory_mib());
    }
    return 0;
}
