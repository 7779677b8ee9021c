// bench/voxelize: the cost of a signed distance band (issue 18 "Signed distances and the mill"):
// a 20 x 20 x 2 mm plate -- the part of a mill job -- voxelized as a CSG box and as a 12-triangle
// mesh at 0.05 mm voxels (448 x 448 x 88 with the mill's padding), its signed distance in bands
// of 0.3, 0.6 and 1.2 mm: what the mill asks for at tolerances 0.05, 0.1 and 0.2 (band =
// allowance + 6 x tolerance). Prints seconds, voxels/s over the grid and over the band (voxels
// with |sdf| below it) and the ratio to the narrowest band, so the scaling with the band shows.
// usage: voxelize [--spacing 0.05] [--bands 0.3,0.6,1.2] [--json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "voxray/core/progress.h"
#include "voxray/csg/csg_solid.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/voxelize/voxelize.h"

using namespace voxray;

namespace {

std::shared_ptr<TriangleMesh> box_mesh(const Vec3f& lo, const Vec3f& hi) {
    auto m = std::make_shared<TriangleMesh>();
    m->name = "plate";
    for (int i = 0; i < 8; ++i) m->positions.push_back(Vec3f(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z));
    // Outward-wound faces as quads of corner indices (bit 0: x, bit 1: y, bit 2: z).
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m->triangles.push_back(Triangle(uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])));
        m->triangles.push_back(Triangle(uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])));
    }
    return m;
}

std::vector<double> parse_list(const char* text) {
    std::vector<double> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    double spacing = 0.05;
    std::vector<double> bands = {0.3, 0.6, 1.2};
    bool json = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--spacing") && i + 1 < argc) spacing = std::stod(argv[++i]);
        else if (!std::strcmp(argv[i], "--bands") && i + 1 < argc) bands = parse_list(argv[++i]);
        else if (!std::strcmp(argv[i], "--json")) json = true;
        else {
            std::fprintf(stderr, "usage: voxelize [--spacing MM] [--bands B1,B2,...] [--json]\n");
            return 2;
        }
    }
    const Vec3f lo(0.f, 0.f, -2.f), hi(20.f, 20.f, 0.f);
    CsgNode root;
    root.primitive = CsgBox{lo, hi};
    const CsgSolid csg(root);
    const MeshBvh mesh(box_mesh(lo, hi), BvhQuality::medium);
    std::printf("voxelize sdf: 20 x 20 x 2 mm plate, %.3g mm voxels, %u threads\n", spacing,
                unsigned(tbb::this_task_arena::max_concurrency()));
    std::printf("%-5s %8s %14s %9s %12s %14s %10s %9s\n", "solid", "band mm", "grid", "seconds", "voxels/s", "band voxels/s",
                "vs first", "peak MiB");
    for (const char* kind : {"csg", "mesh"}) {
        double first = 0.0;
        for (double band : bands) {
            VoxelizeOptions o;
            o.spacing = spacing;
            o.mode = VoxelizeMode::sdf;
            o.sdf_band = float(band);
            // The mill's padding: the band on every side (mill_run.cpp voxelizes onto the stock's grid).
            o.padding = int(std::ceil(band / spacing)) + 2;
            o.quiet = true;
            VoxelizeStats stats;
            const auto t0 = std::chrono::steady_clock::now();
            const Volume v = std::strcmp(kind, "csg") == 0 ? voxelize_csg(csg, o, &stats) : voxelize_mesh(mesh, o, &stats);
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            uint64_t in_band = 0;
            const float* d = v.data<float>();
            for (uint64_t i = 0; i < stats.voxels; ++i) in_band += std::abs(d[i]) < float(band);
            if (first == 0.0) first = s;
            char grid[32];
            std::snprintf(grid, sizeof grid, "%dx%dx%d", stats.dims.x, stats.dims.y, stats.dims.z);
            if (json)
                std::printf("{\"solid\":\"%s\",\"band_mm\":%g,\"spacing_mm\":%g,\"voxels\":%llu,\"band_voxels\":%llu,"
                            "\"seconds\":%.4f,\"voxels_per_s\":%.4g,\"band_voxels_per_s\":%.4g,\"peak_mib\":%.1f}\n",
                            kind, band, spacing, (unsigned long long)stats.voxels, (unsigned long long)in_band, s,
                            double(stats.voxels) / s, double(in_band) / s, peak_memory_mib());
            else
                std::printf("%-5s %8.2f %14s %9.3f %12.4g %14.4g %10.2f %9.1f\n", kind, band, grid, s, double(stats.voxels) / s,
                            double(in_band) / s, s / first, peak_memory_mib());
        }
    }
    return 0;
}
