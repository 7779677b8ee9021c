// bench/dvr: DVR ray casting speed on a 256^3 CT-like phantom (u8 and u16), and on a real scan
// with --volume (the cranium CT of ../shared in bench/dvr_vs_vtk.sh), at 512x512,
// composite + Blinn-Phong shading and unshaded, step 0.5 voxel. Prints seconds per frame
// (median of --frames), samples/s, rays/s and peak memory, as a table and as JSON lines; then
// one row per ray-processing mode (mip, minip, sum, average, isosurface) as a ratio to DVR.
// bench/dvr_vs_vtk.sh runs VTK's CPU ray caster on the very same volumes (--write-raw) and
// reports the time ratio measured in one run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "voxray/core/progress.h"
#include "voxray/film/image_output.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"

using namespace voxray;

namespace {

struct Args {
    int size = 512, dims = 256, frames = 5, threads = 0;
    std::string write_raw;  // folder: write the phantoms as raw files for the VTK peer
    std::string only;       // u8, u16 or ct: that volume alone (for profiling); implies --dvr-only
    std::string images;     // folder: save the last frame of each configuration as PNG
    std::string volume;     // a scan to bench after the phantoms (e.g. the cranium CT of ../shared)
    bool dvr_only = false;  // skip the ray-mode and stage tables
    bool layout = false;    // the memory-layout table alone (see bench_layout)
    bool json = false;
};

Args parse_args(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        std::string s = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) { std::fprintf(stderr, "dvr: %s needs a value\n", s.c_str()); std::exit(2); }
            return argv[++i];
        };
        if (s == "--size") a.size = std::stoi(next());
        else if (s == "--dims") a.dims = std::stoi(next());
        else if (s == "--frames") a.frames = std::max(1, std::stoi(next()));
        else if (s == "--threads") a.threads = std::stoi(next());
        else if (s == "--write-raw") a.write_raw = next();
        else if (s == "--images") a.images = next();
        else if (s == "--json") a.json = true;
        else if (s == "--volume") a.volume = next();
        else if (s == "--dvr-only") a.dvr_only = true;
        else if (s == "--only") a.only = next();
        else if (s == "--layout") a.layout = true;
        else { std::fprintf(stderr, "usage: dvr [--size N] [--dims N] [--frames N] [--threads N] [--write-raw DIR] [--images DIR] [--volume SCAN] [--dvr-only] [--only u8|u16|ct] [--layout] [--json]\n"); std::exit(2); }
    }
    return a;
}

// The same classification as ../shared/tools/vtk_dvr.py's defaults: opacity 0 up to 30% of
// the range, then a ramp to 0.6; a grey colour ramp 0.2 -> 1; VTK's default Phong coefficients.
SceneDesc bench_scene(const Args& a, const Volume& v) {
    SceneDesc d;
    d.path = "<bench/dvr>";
    d.film.width = d.film.height = a.size;
    // VTK's camera in vtk_dvr.py: ResetCamera (the bounding sphere of the whole grid fills the
    // 30 degree view: distance r / sin 15 deg) from +z with +y up, then Azimuth(30), Elevation(20).
    const Bounds3f b = v.geometry().world_bounds();
    const double r = 0.5 * double(glm::length(b.extent()));
    const Vec3d to_eye(std::sin(kPi / 6) * std::cos(kPi / 9), std::sin(kPi / 9), std::cos(kPi / 6) * std::cos(kPi / 9));
    d.camera.fov_deg = 30.0;
    d.camera.look_at = Vec3d(b.center());
    d.camera.position = d.camera.look_at + to_eye * (r / std::sin(kPi / 12));
    d.camera.up = Vec3d(0, 1, 0);
    d.camera_auto = false;
    VolumeDesc vd;
    vd.name = "phantom";
    vd.step = 0.5f;
    const float lo = float(v.min_value()), hi = float(v.max_value());
    vd.opacity = default_opacity(lo, hi);
    const Material dark{Vec3f(0.2f), 0.f, 0.7f, 0.2f, 10.f}, bright{Vec3f(1.f), 0.f, 0.7f, 0.2f, 10.f};
    vd.material = LinearMaterial({{lo, dark, 0.f}, {hi, bright, 0.f}});
    d.volumes.push_back(vd);
    Light head;
    head.headlight = true;
    d.lights.push_back(head);
    return d;
}

// Median seconds per frame over a.frames frames after one warm-up frame.
double median_frame_seconds(const RenderScene& scene, const Args& a, Film& film, RenderStats& last) {
    RenderOptions o;
    o.quiet = true;
    o.threads = a.threads;
    std::vector<double> times;
    for (int f = 0; f < a.frames + 1; ++f) {
        last = render(scene, film, o);
        if (f > 0) times.push_back(last.seconds);  // the first frame warms caches
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

// One row per ray-processing mode on the u8 phantom, as a ratio to DVR measured in the same
// run. The isosurface sits at the classifier's half-opacity value (40% of the range).
void bench_modes(const Args& a, const Volume& vol) {
    const std::pair<const char*, RayMode> modes[] = {{"dvr", RayMode::dvr}, {"mip", RayMode::mip},
                                                     {"minip", RayMode::minip}, {"sum", RayMode::sum},
                                                     {"average", RayMode::average}, {"isosurface", RayMode::isosurface}};
    if (!a.json) std::printf("\nray modes (u8, shaded where the mode shades)\n%-11s %10s %10s %12s\n", "mode", "s/frame", "vs dvr", "Msamples/s");
    double dvr_s = 0;
    for (const auto& [name, mode] : modes) {
        SceneDesc d = bench_scene(a, vol);
        d.render.mode = mode;
        d.render.iso = float(vol.min_value() + 0.4 * (vol.max_value() - vol.min_value()));
        d.render.iso_set = true;
        std::vector<Volume> vols;
        vols.push_back(vol);
        RenderScene scene = build_scene(d, std::move(vols));
        Film film(a.size, a.size, AovSet{});
        RenderStats last;
        const double t = median_frame_seconds(scene, a, film, last);
        if (mode == RayMode::dvr) dvr_s = t;
        const double msps = double(last.counters.volume_samples) / t * 1e-6;
        if (a.json)
            std::printf("{\"bench\":\"dvr_modes\",\"mode\":\"%s\",\"dims\":%d,\"size\":%d,\"frame_s\":%.4f,"
                        "\"ratio_to_dvr\":%.3f,\"samples_per_s\":%.0f}\n",
                        name, a.dims, a.size, t, t / dvr_s, msps * 1e6);
        else
            std::printf("%-11s %10.4f %10.2f %12.1f\n", name, t, t / dvr_s, msps);
        std::fflush(stdout);
    }
}

// One row per reconstruction filter and per gradient estimator (shaded DVR on the u8 phantom),
// as a ratio to trilinear + central differences measured in the same run (issue 3).
void bench_stages(const Args& a, const Volume& vol) {
    struct Stage { const char* name; SamplingDesc sampling; };
    std::vector<Stage> stages;
    for (Reconstruction r : {Reconstruction::trilinear, Reconstruction::nearest, Reconstruction::tricubic_bspline,
                             Reconstruction::catmull_rom}) {
        SamplingDesc s;
        s.reconstruction = r;
        stages.push_back({name_of(r), s});
    }
    SamplingDesc pre;
    pre.reconstruction = Reconstruction::tricubic_bspline;
    pre.prefilter = true;
    stages.push_back({"tricubic-bspline+prefilter", pre});
    for (GradientEstimator g : {GradientEstimator::intermediate, GradientEstimator::sobel, GradientEstimator::filter_derivative}) {
        SamplingDesc s;
        s.gradient = g;
        stages.push_back({name_of(g), s});
    }
    SamplingDesc sobel_cache;
    sobel_cache.gradient = GradientEstimator::sobel;
    sobel_cache.gradient_cache = true;
    stages.push_back({"sobel+cache", sobel_cache});
    if (!a.json) std::printf("\nstages (u8, shaded DVR)\n%-27s %10s %16s\n", "stage", "s/frame", "vs trilinear+central");
    double base_s = 0.0;
    for (const Stage& st : stages) {
        SceneDesc d = bench_scene(a, vol);
        d.volumes[0].sampling = st.sampling;
        std::vector<Volume> vols;
        vols.push_back(vol);
        RenderScene scene = build_scene(d, std::move(vols));
        RenderStats last;
        Film film(a.size, a.size, AovSet{});
        const double t = median_frame_seconds(scene, a, film, last);
        if (base_s == 0.0) base_s = t;
        if (a.json)
            std::printf("{\"bench\":\"dvr_stages\",\"stage\":\"%s\",\"frame_s\":%.4f,\"ratio\":%.3f}\n", st.name, t,
                        t / base_s);
        else
            std::printf("%-27s %10.4f %16.2f\n", st.name, t, t / base_s);
        std::fflush(stdout);
    }
}

// The shaded and unshaded DVR rows of one volume (`label`: u8, u16 or ct), its raw voxels
// written first for the VTK peer when asked.
bool bench_volume(const Args& a, const Volume& vol, const std::string& label) {
    if (!a.write_raw.empty()) {
        const std::string path = a.write_raw + "/" + (label == "ct" ? std::string("ct") : "phantom_" + label) + ".raw";
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(vol.bytes().data()), std::streamsize(vol.size_bytes()));
        if (!out) { std::fprintf(stderr, "dvr: cannot write %s\n", path.c_str()); return false; }
    }
    const Vec3i n = vol.dims();
    const Vec3d sp = vol.geometry().spacing;
    for (bool shading : {true, false}) {
        SceneDesc d = bench_scene(a, vol);
        d.volumes[0].shading = shading;
        std::vector<Volume> vols;
        vols.push_back(vol);
        RenderScene scene = build_scene(d, std::move(vols));
        RenderStats last;
        Film film(a.size, a.size, AovSet{});
        const double t = median_frame_seconds(scene, a, film, last);
        if (!a.images.empty()) write_image(film, a.images + "/voxray_" + label + (shading ? "_shaded" : "") + ".png", {});
        const double sps = double(last.counters.volume_samples) / t;
        const double rps = double(last.counters.rays) / t;
        const double per_ray = double(last.counters.volume_samples) / double(std::max<uint64_t>(1, last.counters.rays));
        const double visible = 100.0 * double(last.counters.shaded_samples) / double(std::max<uint64_t>(1, last.counters.volume_samples));
        if (a.json)
            std::printf("{\"bench\":\"dvr\",\"type\":\"%s\",\"voxel_type\":\"%s\",\"shading\":%s,\"dims\":[%d,%d,%d],"
                        "\"spacing\":[%.7g,%.7g,%.7g],\"size\":%d,\"step_voxels\":0.5,\"threads\":%d,\"frame_s\":%.4f,"
                        "\"samples_per_s\":%.0f,\"samples_per_s_per_core\":%.0f,\"rays_per_s\":%.0f,\"samples\":%llu,"
                        "\"shaded_samples\":%llu,\"skipped_cells\":%llu,\"peak_mib\":%.1f}\n",
                        label.c_str(), voxel_type_name(vol.type()), shading ? "true" : "false", n.x, n.y, n.z, sp.x, sp.y,
                        sp.z, a.size, last.threads, t, sps, sps / double(std::max(1, last.threads)), rps,
                        (unsigned long long)last.counters.volume_samples, (unsigned long long)last.counters.shaded_samples,
                        (unsigned long long)last.counters.skipped_cells, peak_memory_mib());
        else
            std::printf("%-5s %-8s %10.4f %12.1f %12.1f %12.2f %10.1f %10.1f %10.1f\n", label.c_str(), shading ? "on" : "off",
                        t, sps * 1e-6, sps * 1e-6 / double(std::max(1, last.threads)), rps * 1e-6, per_ray,
                        shading ? visible : 0.0, peak_memory_mib());
        std::fflush(stdout);
    }
    return true;
}


// The cost of a sample as the volume outgrows the caches, apart from how much of the data a
// scene skips or terminates early (which the phantom rows mix in: at 512^3 its rays stop after
// fewer samples than at 128^3, so their per-ray work is smaller and samples/s says little about
// memory). A volume of hashed noise where every voxel is translucent, no early termination,
// orthographic rays along x, y, z and one oblique direction, one ray per 2x2 voxel columns at
// every N: each ray takes 2N samples, all shaded, and only the size and the direction change.
void bench_layout(const Args& a) {
    if (!a.json)
        std::printf("\nlayout: translucent noise, every sample shaded, orthographic, one ray per 2x2 voxels, step 0.5\n"
                    "%-5s %-4s %-9s %10s %12s %12s %14s\n", "dims", "type", "rays", "s/frame", "Msamples/s", "ns/sample",
                    "vs 128^3 rate");
    for (VoxelType type : {VoxelType::u8, VoxelType::u16}) {
        if (!a.only.empty() && a.only != voxel_type_name(type)) continue;
        double base_rate[4] = {0, 0, 0, 0};
        for (int n : {128, 256, 512}) {
            Volume vol(GridGeometry{Vec3i(n), Vec3d(1.0), Vec3d(0.0)}, type);
            const int hi = type == VoxelType::u8 ? 255 : 4000;
            uint32_t h = 2463534242u;
            for (uint64_t v = 0; v < vol.voxel_count(); ++v) {
                h ^= h << 13, h ^= h >> 17, h ^= h << 5;  // xorshift32: any values in the upper half do
                const uint32_t value = uint32_t(hi / 2) + h % uint32_t(hi / 2);
                if (type == VoxelType::u8) vol.data<uint8_t>()[v] = uint8_t(value);
                else vol.data<uint16_t>()[v] = uint16_t(value);
            }
            vol.update_range();
            const char* dirs[] = {"x", "y", "z", "oblique"};
            const Vec3d to_eye[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, glm::normalize(Vec3d(0.5, 0.6, 0.62))};
            for (int d = 0; d < 4; ++d) {
                Args sized = a;
                sized.size = n / 2;
                SceneDesc desc = bench_scene(sized, vol);
                desc.camera.projection = Projection::orthographic;
                desc.camera.view_height = double(n) * (d == 3 ? 0.7 : 1.0);  // the oblique view: inside the data
                desc.camera.position = desc.camera.look_at + to_eye[d] * double(2 * n);
                desc.camera.up = d == 1 ? Vec3d(0, 0, 1) : Vec3d(0, 1, 0);
                desc.volumes[0].opacity = LinearOpacity({{0.f, 0.002f, 0.f}, {float(hi), 0.002f, 0.f}});
                desc.volumes[0].termination = 1.0f;
                std::vector<Volume> vols;
                vols.push_back(vol);
                RenderScene scene = build_scene(desc, std::move(vols));
                Film film(sized.size, sized.size, AovSet{});
                RenderStats last;
                Args timed = a;
                timed.frames = std::max(1, a.frames * 256 / n);  // about as many seconds at every size
                const double t = median_frame_seconds(scene, timed, film, last);
                const double rate = double(last.counters.volume_samples) / t;
                if (n == 128) base_rate[d] = rate;
                const double threads = double(std::max(1, last.threads));
                if (a.json)
                    std::printf("{\"bench\":\"dvr_layout\",\"voxel_type\":\"%s\",\"dims\":%d,\"rays\":\"%s\",\"frame_s\":%.4f,"
                                "\"samples_per_s\":%.0f,\"ns_per_sample_per_core\":%.2f,\"rate_vs_128\":%.3f}\n",
                                voxel_type_name(type), n, dirs[d], t, rate, 1e9 * threads / rate, rate / base_rate[d]);
                else
                    std::printf("%-5d %-4s %-9s %10.4f %12.1f %12.2f %14.2f\n", n, voxel_type_name(type), dirs[d], t,
                                rate * 1e-6, 1e9 * threads / rate, rate / base_rate[d]);
                std::fflush(stdout);
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    const Args a = parse_args(argc, argv);
    if (!a.json)
        std::printf("bench/dvr: %d^3 Shepp-Logan phantom%s, %dx%d, step 0.5 voxel, median of %d frames\n", a.dims,
                    a.volume.empty() ? "" : (" and " + a.volume).c_str(), a.size, a.size, a.frames);
    if (!a.json)
        std::printf("%-5s %-8s %10s %12s %12s %12s %10s %10s %10s\n", "type", "shading", "s/frame", "Msamples/s",
                    "Msamp/s/core", "Mrays/s", "samp/ray", "visible %", "peak MiB");
    if (a.layout) {
        bench_layout(a);
        return 0;
    }
    Volume modes_volume;
    for (VoxelType type : {VoxelType::u8, VoxelType::u16}) {
        PhantomSpec spec;
        if (!a.only.empty() && a.only != voxel_type_name(type)) continue;
        spec.kind = PhantomKind::shepp_logan;
        spec.dims = Vec3i(a.dims);
        spec.type = type;
        spec.background = 0;
        spec.material = type == VoxelType::u8 ? 255 : 4000;
        Volume vol = make_phantom(spec);
        vol.update_range();
        if (!bench_volume(a, vol, voxel_type_name(type))) return 1;
        if (type == VoxelType::u8) modes_volume = vol;
    }
    if (!a.volume.empty() && (a.only.empty() || a.only == "ct")) {
        try {
            Volume ct = read_volume(a.volume);
            ct.update_range();
            if (!bench_volume(a, ct, "ct")) return 1;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "dvr: %s\n", e.what());
            return 1;
        }
    }
    if (a.dvr_only || !a.only.empty()) return 0;
    bench_modes(a, modes_volume);
    bench_stages(a, modes_volume);
    return 0;
}
