// bench/surfaces: surface tracing speed against the machine's raw Embree ceiling and against
// POV-Ray, measured in the same run.
//   1. mesh: the ~1M-triangle sphere of ../shared/tools/embree_peak (same tessellation, same
//      orthographic rays, 1024x1024) read from a binary STL and rendered by voxray with shading
//      off (ambient only, no shadows): Mrays/s and the ratio to embree_peak's rtcIntersect16.
//   2. csg-plate: scenes/csg-plate.toml (../shared/tools/csg50.pov: a box minus 49 cylinders,
//      orthographic, one point light with shadows, 1024^2, no anti-aliasing): seconds, and the
//      ratio to `povray +Icsg50.pov +W1024 +H1024 -A +WT2 -D` run here; RMSE between the images.
//   3. hybrid: a 256^3 Shepp-Logan volume with the 1M-triangle mesh inside it, shaded DVR with
//      shadows, 1024x1024: seconds per frame.
// usage: surfaces [--frames N] [--shared DIR] [--json] [--only mesh|csg|hybrid] [--images OUT]
//   (DIR defaults to ../shared; --only runs one part, for profiling; --images writes the three
//   frames to OUT as EXR, to compare two builds' images)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <tbb/task_arena.h>
#include <OpenImageIO/imagebufalgo.h>

#include "voxray/core/progress.h"
#include "voxray/film/image_output.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;
namespace fs = std::filesystem;

namespace {

struct Args {
    int frames = 5;
    std::string shared = std::string(VOXRAY_SOURCE_DIR) + "/../shared";
    bool json = false;
    std::string only;    // "mesh", "csg" or "hybrid": that part alone (for profiling)
    std::string images;  // a folder for the frames as EXR (linear float), to compare two builds
};

// embree_peak's sphere: 2 n^2 triangles over a (theta, phi) grid, unit radius.
void write_sphere_stl(const std::string& path, int n) {
    std::vector<Vec3f> v;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const float th = float(kPi) * float(i) / float(n), ph = 2.f * float(kPi) * float(j) / float(n);
            v.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        }
    std::ofstream out(path, std::ios::binary);
    char header[80] = "bench/surfaces sphere";
    out.write(header, 80);
    const uint32_t count = uint32_t(2 * n * n);
    out.write(reinterpret_cast<const char*>(&count), 4);
    auto facet = [&](unsigned a, unsigned b, unsigned c) {
        float rec[12] = {0, 0, 0, v[a].x, v[a].y, v[a].z, v[b].x, v[b].y, v[b].z, v[c].x, v[c].y, v[c].z};
        out.write(reinterpret_cast<const char*>(rec), 48);
        const uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const unsigned a = unsigned(i * (n + 1) + j), b = a + 1, c = a + unsigned(n) + 1, d = c + 1;
            facet(a, c, b);
            facet(b, c, d);
        }
}

double best_of(int frames, const RenderScene& scene, Film& film) {
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);  // warm-up
    double best = 1e30;
    for (int i = 0; i < frames; ++i) best = std::min(best, render(scene, film, o).seconds);
    return best;
}

// The Mrays/s figures embree_peak prints ("rtcIntersect16: ... 123.4 Mrays/s").
double peak_mrays(const std::string& tool, const char* which) {
    if (!fs::exists(tool)) return 0.0;
    FILE* p = popen(tool.c_str(), "r");
    if (!p) return 0.0;
    char line[512];
    double mrays = 0.0;
    while (std::fgets(line, sizeof line, p)) {
        if (std::strncmp(line, which, std::strlen(which)) != 0) continue;
        const char* m = std::strstr(line, "Mrays/s");
        if (!m) continue;
        const char* s = m;
        while (s > line && (s[-1] == ' ' || s[-1] == '.' || (s[-1] >= '0' && s[-1] <= '9'))) --s;
        mrays = std::atof(s);
    }
    pclose(p);
    return mrays;
}

double seconds_of(const std::string& command) {
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(command.c_str());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rc == 0 ? s : 0.0;
}

std::string mesh_scene(const std::string& stl) {
    return R"([film]
width = 1024
height = 1024
[camera]
projection = "orthographic"
position = [0, 0, -3]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 2.4
[render]
shadows = false
[[light]]
type = "ambient"
[[mesh]]
file = ")" + stl + R"("
[mesh.material]
ambient = 1
)";
}

}  // namespace

int main(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--frames" && i + 1 < argc) a.frames = std::max(1, std::atoi(argv[++i]));
        else if (s == "--shared" && i + 1 < argc) a.shared = argv[++i];
        else if (s == "--json") a.json = true;
        else if (s == "--only" && i + 1 < argc) a.only = argv[++i];
        else if (s == "--images" && i + 1 < argc) a.images = argv[++i];
        else {
            std::fprintf(stderr, "usage: surfaces [--frames N] [--shared DIR] [--json] [--only mesh|csg|hybrid] [--images DIR]\n");
            return 2;
        }
    }
    const fs::path tmp = fs::temp_directory_path() / ("voxray-bench-surfaces-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    const std::string stl = (tmp / "sphere.stl").string();
    write_sphere_stl(stl, 700);

    auto part = [&](const char* name) { return a.only.empty() || a.only == name; };
    if (!a.images.empty()) fs::create_directories(a.images);
    auto keep = [&](const Film& film, const char* name) {
        OutputOptions full;
        full.exr_half = false;
        if (!a.images.empty()) write_image(film, (fs::path(a.images) / (std::string(name) + ".exr")).string(), full);
    };

    // 1. mesh primary rays
    const std::string tool = a.shared + "/tools/embree_peak";
    double peak16 = 0.0, peak1 = 0.0, build_s = 0.0, mesh_s = 0.0, mrays = 0.0;
    if (part("mesh")) {
        peak16 = peak_mrays(tool, "rtcIntersect16"), peak1 = peak_mrays(tool, "rtcIntersect1:");
        SceneDesc md = parse_scene(mesh_scene(stl), "<bench/surfaces mesh>");
        const auto tb = std::chrono::steady_clock::now();
        RenderScene ms = build_scene(md);
        build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
        Film mf(1024, 1024, AovSet{});
        mesh_s = best_of(a.frames, ms, mf);
        mrays = 1024.0 * 1024.0 / mesh_s / 1e6;
        keep(mf, "mesh");
    }

    // 2. CSG plate vs POV-Ray
    const std::string pov = a.shared + "/tools/csg50.pov";
    double plate_s = 0.0, pov_s = 0.0, rmse = -1.0;
    if (part("csg")) {
        SceneDesc pd = load_scene_file(std::string(VOXRAY_SOURCE_DIR) + "/scenes/csg-plate.toml", {"film.width=1024", "film.height=1024"});
        RenderScene ps = build_scene(pd);
        Film pf(1024, 1024, AovSet{});
        plate_s = best_of(a.frames, ps, pf);
        const std::string ours = (tmp / "plate.png").string(), theirs = (tmp / "pov.png").string();
        write_image(pf, ours, OutputOptions{});
        keep(pf, "plate");
        if (a.only.empty() && fs::exists(pov) && std::system("command -v povray >/dev/null 2>&1") == 0) {
            const std::string cmd = "povray +I" + pov + " +W1024 +H1024 -A +WT2 -D +O" + theirs + " >/dev/null 2>&1";
            seconds_of(cmd);  // warm-up (file cache)
            pov_s = 1e30;
            for (int i = 0; i < std::min(a.frames, 3); ++i) pov_s = std::min(pov_s, seconds_of(cmd));
            OIIO::ImageBuf x(ours), y(theirs);
            const auto cmp = OIIO::ImageBufAlgo::compare(OIIO::ImageBufAlgo::channels(x, 3, {}), y, 2.0f / 255.0f, 1.0f);
            rmse = cmp.rms_error * 255.0;
        }
    }

    // 3. hybrid: the sphere (scaled to 60 mm radius) inside a 256^3 phantom
    double hybrid_s = 0.0;
    if (part("hybrid")) {
        std::string hybrid = R"([film]
width = 1024
height = 1024
[[volume]]
[volume.phantom]
kind = "shepp-logan"
dims = 256
spacing = 0.8
[[clip]]
normal = [0, -1, 0]
[[mesh]]
file = ")" + stl + R"("
scale = 45
[mesh.material]
color = [0.9, 0.4, 0.2]
[[light]]
type = "directional"
direction = [-0.4, 0.6, -1]
[[light]]
type = "ambient"
intensity = 0.3
)";
        SceneDesc hd = parse_scene(hybrid, "<bench/surfaces hybrid>");
        RenderScene hs = build_scene(hd);
        Film hf(1024, 1024, AovSet{});
        hybrid_s = best_of(std::min(a.frames, 3), hs, hf);
        write_image(hf, (tmp / "hybrid.png").string(), OutputOptions{});
        keep(hf, "hybrid");
    }

    if (a.json) {
        std::printf("{\"bench\":\"surfaces\",\"mesh_triangles\":980000,\"mesh_mrays\":%.2f,\"embree_peak16_mrays\":%.2f,"
                    "\"embree_peak1_mrays\":%.2f,\"ratio_to_peak16\":%.3f,\"build_s\":%.3f,\"plate_s\":%.4f,\"povray_s\":%.4f,"
                    "\"povray_ratio\":%.2f,\"plate_rmse_8bit\":%.3f,\"hybrid_s\":%.3f,\"peak_mib\":%.1f}\n",
                    mrays, peak16, peak1, peak16 > 0 ? mrays / peak16 : 0.0, build_s, plate_s, pov_s,
                    pov_s > 0 ? pov_s / plate_s : 0.0, rmse, hybrid_s, peak_memory_mib());
    } else {
        std::printf("bench/surfaces (%d threads, best of %d)\n", tbb::this_task_arena::max_concurrency(), a.frames);
        std::printf("mesh      980000 triangles, 1024x1024 primary rays, shading off: %.1f Mrays/s (%.3f s, build+load %.2f s)\n",
                    mrays, mesh_s, build_s);
        if (peak16 > 0)
            std::printf("          embree_peak: rtcIntersect16 %.1f, rtcIntersect1 %.1f Mrays/s -> ratio %.2f (to 16), %.2f (to 1)\n",
                        peak16, peak1, mrays / peak16, mrays / peak1);
        else
            std::printf("          embree_peak not found at %s\n", tool.c_str());
        std::printf("csg-plate box - 49 cylinders, 1024x1024, point light + shadows: %.3f s", plate_s);
        if (pov_s > 0) std::printf("; POV-Ray %.3f s (wall, incl. parse) -> %.1fx faster; image RMSE %.2f/255\n", pov_s, pov_s / plate_s, rmse);
        else std::printf("; POV-Ray not run (apt-get install povray; needs %s)\n", pov.c_str());
        std::printf("hybrid    256^3 volume + 980000-triangle mesh, shaded DVR + shadows, 1024x1024: %.2f s/frame\n", hybrid_s);
        std::printf("peak memory %.0f MiB; images in %s\n", peak_memory_mib(), tmp.c_str());
    }
    return 0;
}
