// bench/thickness: `voxray thickness` on a 512^3 CT end to end, phase by phase, with peak memory.
// The CT: a u16 shell 0.1 mm voxels, outer sphere 20 mm about the origin, inner sphere 15 mm
// about (2, 0, 0) mm (so the wall runs from 3 to 7 mm), partial-volume edges two voxels wide,
// written to NRRD and read back so loading counts; iso 500, one face point per voxel face plus
// every vertex, --min-wall 3.5, and the report (renders, PLY, CSV, JSON, HTML): once with the ray
// method alone, once with both methods (the default).
//   usage: thickness [--dims N] [--no-report]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include "voxray/analysis/thickness/thickness.h"
#include "voxray/analysis/thickness/thickness_report.h"
#include "voxray/core/progress.h"
#include "voxray/volume/io/read_volume.h"

using namespace voxray;
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Volume shell(int n, double h) {
    GridGeometry g;
    g.dims = Vec3i(n);
    g.spacing = Vec3d(h);
    g.origin = Vec3d(-0.5 * (n - 1) * h);
    Volume v(g, VoxelType::u16);
    uint16_t* d = v.data<uint16_t>();
    const Vec3d inner_centre(2.0, 0.0, 0.0);
    tbb::parallel_for(0, n, [&](int k) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                const double sd = std::min(20.0 - glm::length(p), glm::length(p - inner_centre) - 15.0);
                d[v.index(i, j, k)] = uint16_t(std::lround(1000.0 * std::clamp(0.5 + sd / (2.0 * h), 0.0, 1.0)));
            }
    });
    v.update_range();
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    int n = 512;
    bool report = true;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--dims") && i + 1 < argc) n = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--no-report")) report = false;
    }
    const double h = 51.2 / n;  // the same part at every resolution
    const fs::path tmp = fs::temp_directory_path() / ("voxray-bench-thickness-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    std::printf("bench/thickness: %d^3 u16 shell (outer r 20 mm, inner r 15 mm off by 2 mm: wall 3..7 mm), voxel %.4f mm, "
                "iso 500, trilinear, one face point per voxel face + every vertex, min wall 3.5 mm; %d threads\n",
                n, h, tbb::info::default_concurrency());
    const std::string path = (tmp / "shell.nrrd").string();
    write_nrrd(shell(n, h), path, false);  // raw: loading is I/O, not gunzip
    // Two runs on the same file: the ray method alone (--one-method), then both methods (the
    // default), each from loading to the report.
    for (const bool both : {false, true}) {
        const auto t_all = std::chrono::steady_clock::now();
        auto t0 = std::chrono::steady_clock::now();
        const Volume volume = read_volume(path);
        const double load = since(t0);
        ThicknessOptions o;
        o.iso = 500.0;
        o.min_wall_mm = 3.5;
        o.both_methods = both;
        t0 = std::chrono::steady_clock::now();
        const ThicknessResult r = run_thickness(volume, o);
        const double analysis = since(t0);
        double report_s = 0;
        if (report) {
            t0 = std::chrono::steady_clock::now();
            ThicknessReportInputs in;
            in.input_path = path;
            in.options = o;
            write_thickness_report(r, in, (tmp / "report").string());
            report_s = since(t0);
        }
        const double total = since(t_all);
        size_t vertices = 0;
        for (const ThicknessPoint& p : r.points) vertices += p.vertex >= 0;
        std::printf("%d^3, %s: %.2f s total, peak %.0f MiB so far (%zu iso-surface triangles, %zu vertices + %zu face points)\n",
                    n, both ? "both methods" : "ray method only (--one-method)", total, peak_memory_mib(),
                    r.surface.triangles.size(), vertices, r.points.size() - vertices);
        const auto& s = r.seconds;
        const std::pair<const char*, double> phases[] = {{"load", load},         {"iso-surface", s.iso},    {"BVH", s.bvh},
                                                         {"points", s.points},   {"measure", s.measure},    {"statistics", s.statistics},
                                                         {"regions", s.regions}, {"report", report_s}};
        double sum = 0;
        for (const auto& [phase, sec] : phases) {
            std::printf("    %-12s %6.2f s  %5.1f %%\n", phase, sec, 100.0 * sec / total);
            sum += sec;
        }
        std::printf("    %-12s %6.2f s  %5.1f %%\n", "other", total - sum, 100.0 * (total - sum) / total);
        std::printf("    analysis (iso-surface to regions) %.2f s; %.3f M points/s measured", analysis,
                    1e-6 * double(r.points.size()) / std::max(1e-9, s.measure));
        if (both) std::printf(" (%.2f shrinks per ball)", r.mean_shrinks);
        std::printf("\n    ray: min %.3f mm, max %.3f (closed form 3.000 .. 7.000)", r.ray_stats.min, r.ray_stats.max);
        if (both) std::printf("; sphere: min %.3f mm, median %.3f, max %.3f", r.sphere_stats.min, r.sphere_stats.p50, r.sphere_stats.max);
        std::printf("; verdict %s, %.1f %% thinner than 3.5 mm in %zu regions\n", r.pass && *r.pass ? "pass" : "fail",
                    100 * r.ray_stats.thin_fraction, r.total_regions);
        std::fflush(stdout);
    }
    fs::remove_all(tmp);
    return 0;
}
