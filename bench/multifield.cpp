// bench/multifield: the time cost of multifield classification (seed 004), measured in one run
// on scenes/multifield.toml (torus 128^3 u16, temperature field 56^3 f32 on its own grid) at
// --size^2:
//   - frames: plain DVR (the material reads the volume itself), colour from the registered
//     field, opacity from a registered field (the torus again, on a 96^3 grid of other spacing),
//     and both; seconds per frame (median of --frames) and the ratio to plain DVR;
//   - derived fields on the 128^3 volume: seconds (median of 3) and MiB for each operator;
//   - the field cache: the build of a scene whose colour field is a chain (Gaussian, then
//     gradient magnitude), first with an empty cache and then with the cache of the first.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "median_seconds.h"
#include "voxray/core/progress.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/fields/derive_field.h"
#include "voxray/volume/phantom/phantom.h"

using namespace voxray;

namespace {

SceneDesc load(int size) {
    return load_scene_file(std::string(VOXRAY_SOURCE_DIR) + "/scenes/multifield.toml",
                           {"film.width=" + std::to_string(size), "film.height=" + std::to_string(size), "film.spp=1"});
}

// The torus of the scene once more, on a 96^3 grid covering the same box: a second scan.
FieldDesc second_scan(const SceneDesc& desc) {
    FieldDesc f;
    f.name = "rescan";
    f.source.name = f.name;
    PhantomSpec spec = *desc.volumes[0].phantom;
    spec.dims = Vec3i(96);
    spec.spacing = Vec3d(127.0 / 95.0);
    f.source.phantom = spec;
    f.source.data_key = "bench:rescan";
    return f;
}

double seconds_of(const std::function<void()>& f, int runs) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    int size = 384, frames = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string s = argv[i];
        if (s == "--size") size = std::stoi(argv[i + 1]);
        else if (s == "--frames") frames = std::max(1, std::stoi(argv[i + 1]));
        else { std::fprintf(stderr, "usage: multifield [--size N] [--frames N]\n"); return 2; }
    }
    SceneDesc own = load(size);
    own.volumes[0].material_field.clear();
    const SceneDesc colour = load(size);
    SceneDesc opacity = own;
    opacity.fields.push_back(second_scan(opacity));
    opacity.volumes[0].opacity_field = "rescan";
    SceneDesc both = colour;
    both.fields.push_back(second_scan(both));
    both.volumes[0].opacity_field = "rescan";

    struct Case { const char* name; const SceneDesc* desc; };
    const Case cases[] = {{"dvr (own values)", &own}, {"colour from field", &colour}, {"opacity from field", &opacity},
                          {"opacity + colour from fields", &both}};
    std::printf("multifield bench: %dx%d, torus 128^3 u16, temperature 56^3 f32, rescan 96^3 f32, median of %d frames\n",
                size, size, frames);
    std::printf("%-30s %10s %8s %10s %10s %10s\n", "scene", "s/frame", "vs dvr", "Msamples", "build s", "field MiB");
    double dvr_s = 0.0;
    for (const Case& c : cases) {
        const RenderScene scene = build_scene(*c.desc);
        Film film(size, size, AovSet{});
        const double t = bench::median_render_seconds(scene, film, frames);
        RenderOptions quiet;
        quiet.quiet = true;
        const double samples = double(render(scene, film, quiet).counters.volume_samples) * 1e-6;
        if (dvr_s == 0.0) dvr_s = t;
        std::printf("%-30s %10.4f %8.2f %10.2f %10.3f %10.2f\n", c.name, t, t / dvr_s, samples, scene.stats.build_seconds,
                    double(scene.stats.field_bytes) / double(1 << 20));
        std::printf("{\"bench\":\"multifield\",\"scene\":\"%s\",\"size\":%d,\"frame_s\":%.5f,\"ratio_to_dvr\":%.3f,\"peak_mib\":%.1f}\n",
                    c.name, size, t, t / dvr_s, peak_memory_mib());
    }

    const Volume torus = make_phantom(*own.volumes[0].phantom);
    std::printf("\nderived fields of the 128^3 u16 volume (f32 result, %.1f MiB each), median of 3:\n",
                double(torus.voxel_count() * 4) / double(1 << 20));
    std::printf("%-22s %10s %12s\n", "derive", "seconds", "Mvoxel/s");
    struct Op { const char* label; DeriveOp op; DeriveParams p; };
    DeriveParams g1, g2, m1, m2, dist;
    g1.sigma = 1.0;
    g2.sigma = 2.0;
    m1.radius = 1;
    m2.radius = 2;
    dist.lo = 500;
    dist.hi = 1000;
    const Op ops[] = {{"gradient_magnitude", DeriveOp::gradient_magnitude, {}}, {"laplacian", DeriveOp::laplacian, {}},
                      {"gaussian sigma 1", DeriveOp::gaussian, g1}, {"gaussian sigma 2", DeriveOp::gaussian, g2},
                      {"median radius 1", DeriveOp::median, m1}, {"median radius 2", DeriveOp::median, m2},
                      {"distance", DeriveOp::distance, dist}};
    for (const Op& o : ops) {
        const double s = seconds_of([&] { (void)derive_field(torus, o.op, o.p); }, 3);
        std::printf("%-22s %10.4f %12.1f\n", o.label, s, double(torus.voxel_count()) / s * 1e-6);
        std::printf("{\"bench\":\"multifield_derive\",\"op\":\"%s\",\"seconds\":%.5f}\n", o.label, s);
    }

    // The cache: colour from |grad| of the Gaussian of the volume.
    SceneDesc chain = colour;
    chain.fields.clear();
    FieldDesc smooth;
    smooth.name = "smooth";
    smooth.derive = DeriveOp::gaussian;
    smooth.from = chain.volumes[0].name;
    smooth.params.sigma = 2.0;
    FieldDesc edge;
    edge.name = "edge";
    edge.derive = DeriveOp::gradient_magnitude;
    edge.from = "smooth";
    chain.fields = {smooth, edge};
    chain.volumes[0].material_field = "edge";
    chain.volumes[0].material.reset();
    FieldCache cache;
    const double cold = seconds_of([&] { FieldCache empty; (void)build_scene(chain, VolumeReadOptions{}, &empty); }, 3);
    (void)build_scene(chain, VolumeReadOptions{}, &cache);
    const double warm = seconds_of([&] { (void)build_scene(chain, VolumeReadOptions{}, &cache); }, 3);
    std::printf("\nbuild (load + classify) with colour = gradient_magnitude of gaussian sigma 2: empty cache %.3f s, "
                "cached %.3f s (%.1fx)\n", cold, warm, cold / warm);
    std::printf("{\"bench\":\"multifield_cache\",\"cold_s\":%.4f,\"warm_s\":%.4f}\n", cold, warm);
    return 0;
}
