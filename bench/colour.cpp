// bench/colour: the cost of each colour mode (film.colour, docs/colour.md) on the default scene
// (a Shepp-Logan head phantom, shaded DVR, here at 256^3 and 512x512): seconds per frame (median
// of --frames) and the ratio to rgb, measured in one run; and how far each image lies from rgb.
// rgb scenes must not pay for the other modes: rgb's time is the baseline the others are held to.
// usage: colour [--frames N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"
#include "median_seconds.h"

using namespace voxray;


int main(int argc, char** argv) {
    int frames = 5;
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    const std::vector<std::string> overrides = {"film.width=512", "film.height=512", "volume.phantom.dims=256"};
    std::printf("bench/colour: default scene (Shepp-Logan 256^3 u16, shaded DVR), 512x512, median of %d frames\n", frames);
    double rgb_seconds = 0;
    Film rgb_film(512, 512, AovSet{});
    for (const std::string& mode : colour_mode_names()) {
        std::vector<std::string> o = overrides;
        o.push_back("film.colour=" + mode);
        const SceneDesc desc = parse_scene(default_scene_text(), "<default scene>", o);
        const RenderScene scene = build_scene(desc);
        Film film(desc.film.width, desc.film.height, AovSet{});
        const double s = bench::median_render_seconds(scene, film, frames);
        if (mode == "rgb") rgb_seconds = s, rgb_film = film;
        float diff = 0.f;
        for (size_t i = 0; i < film.rgba.size(); ++i)
            for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(film.rgba[i][c] - rgb_film.rgba[i][c]));
        std::printf("  %-4s %7.3f s/frame  %5.2fx rgb  max |difference from rgb| %.3g\n", mode.c_str(), s, s / rgb_seconds, diff);
    }
    return 0;
}
