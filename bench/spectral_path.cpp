// bench/spectral_path: the cost of spectral paths (film.colour = "spectral", render.mode =
// "path", docs/spectral-paths.md) against rgb paths on one generated scene -- a 48^3 sphere
// phantom as a scattering medium, a Lambertian box and a glass sphere, under a sun and a
// uniform sky -- in paths/s (camera samples per second), the median of N frames, for 1 and 2
// threads. Rows: rgb; spectral hero paths with a plain-index glass; the same glass dispersive
// (Cauchy), smooth and rough (their three-lobe evaluation and companion termination).
// usage: spectral_path [--frames N] [--spp N] [--size WxH]
#include <cstdio>
#include <cstring>
#include <string>

#include "median_seconds.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

std::string scene_text(int w, int h, int spp, const std::string& colour, const std::string& glass) {
    return "[film]\nwidth = " + std::to_string(w) + "\nheight = " + std::to_string(h) + "\nspp = " + std::to_string(spp) +
           "\nbackground = 0.2\ncolour = \"" + colour + "\"\n"
           "[camera]\nposition = [60, -70, 50]\nlook_at = [0, 0, 0]\n"
           "[render]\nmode = \"path\"\n"
           "[[volume]]\nphantom = { kind = \"sphere\", dims = 48, blur = 1.5 }\n"
           "[volume.opacity]\npoints = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]\n"
           "[volume.material]\npoints = [{ value = 0, color = [0.9, 0.5, 0.3] }, { value = 255, color = [0.5, 0.6, 0.9] }]\n"
           "[[csg]]\nname = \"box\"\nmaterial = { model = \"lambertian\", color = [0.7, 0.6, 0.4] }\n"
           "tree = { primitive = \"box\", min = [-40, -40, -30], max = [40, 40, -26] }\n"
           "[[csg]]\nname = \"glass\"\nmaterial = { model = \"dielectric\", " + glass + " }\n"
           "tree = { primitive = \"sphere\", center = [18, -18, 0], radius = 10 }\n"
           "[[light]]\ntype = \"directional\"\ndirection = [0.3, 0.6, -0.7]\nintensity = 2\n"
           "[[light]]\ntype = \"environment\"\nintensity = 0.3\n";
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 3, spp = 16, w = 128, h = 96;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--spp") && i + 1 < argc) spp = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--size") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &w, &h);
        else {
            std::fprintf(stderr, "usage: spectral_path [--frames N] [--spp N] [--size WxH]\n");
            return 2;
        }
    }
    struct Row { const char* name; const char* colour; const char* glass; };
    const Row rows[] = {
        {"rgb", "rgb", "roughness = 0.3, ior = 1.5"},
        {"spectral, plain glass", "spectral", "roughness = 0.3, ior = 1.5"},
        {"spectral, dispersive rough", "spectral", "roughness = 0.3, ior = { glass = \"BK7\" }"},
        {"spectral, dispersive smooth", "spectral", "roughness = 0, ior = { glass = \"BK7\" }"},
    };
    std::printf("spectral_path: %dx%d, %d spp, median of %d frames; scene: 48^3 scattering sphere phantom, "
                "Lambertian box, glass sphere, sun + sky\n", w, h, spp, frames);
    std::printf("%-30s %8s %12s %10s\n", "configuration", "threads", "paths/s", "vs rgb");
    for (int threads : {1, 2}) {
        double rgb_rate = 0.0;
        for (const Row& r : rows) {
            const SceneDesc desc = parse_scene(scene_text(w, h, spp, r.colour, r.glass), "spectral-path-bench.toml");
            const RenderScene scene = build_scene(desc);
            Film film(w, h, AovSet{});
            const double s = bench::median_render_seconds(scene, film, frames, threads);
            const double rate = double(w) * h * spp / s;
            if (rgb_rate == 0.0) rgb_rate = rate;
            std::printf("%-30s %8d %12.0f %9.2fx\n", r.name, threads, rate, rate / rgb_rate);
        }
    }
    return 0;
}
