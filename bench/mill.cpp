// bench/mill: the cost of simulating a toolpath on the voxel stock (issue 8 "Performance"):
// --moves linear moves (default 10,000) of a 6 mm ball end mill on a 40 x 40 x 10 mm stock --
// 400 x 400 x 100 voxels at 0.1 mm -- and the same program at half the voxel size. The program
// is a layered raster pocket: layers 0.5 mm apart, rows 0.6 mm apart along x, each row cut in
// 4 mm moves (about what CAM emits for a roughing pass), plus the plunges between rows.
// Prints moves/s, seconds, voxels touched per move, stock memory and peak MiB per voxel size,
// and the ratio between them. Then the ramp rates (issue 18): rows of 4 mm moves descending
// 0.1 mm each (a ramp: certified closed forms for every tool, see swept_volume.h, with the
// general minimiser behind them) against the same rows level, per tool, at the first voxel size: moves/s, swept-distance
// evaluations per move and the ramp's cost over the level moves'.
// usage: mill [--moves N] [--voxels 0.1,0.05] [--ramps N]
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "voxray/core/progress.h"
#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/tool.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

struct Segment {
    Vec3d a, b;
};

// `count` moves of the raster; tip positions in the stock's frame (top at z = 0).
std::vector<Segment> raster(size_t count) {
    std::vector<Segment> moves;
    Vec3d at(3.0, 3.0, 2.0);
    auto go = [&](const Vec3d& to) {
        moves.push_back({at, to});
        at = to;
    };
    for (int layer = 1; moves.size() < count; ++layer) {
        const double z = -0.5 * layer;
        if (z < -9.0) break;
        go(Vec3d(3.0, 3.0, z));  // plunge
        for (int row = 0; row * 0.6 <= 34.0 && moves.size() < count; ++row) {
            const double y = 3.0 + row * 0.6;
            const bool forward = row % 2 == 0;
            go(Vec3d(at.x, y, z));
            for (int k = 1; k <= 9 && moves.size() < count; ++k) go(Vec3d(forward ? 3.0 + 4.0 * k : 37.0 - 4.0 * k, y, z));
        }
        go(Vec3d(at.x, at.y, 2.0));
        go(Vec3d(3.0, 3.0, 2.0));
    }
    moves.resize(std::min(moves.size(), count));
    return moves;
}

// `count` moves in rows along x at y = 3 + 0.6 row, 4 mm each, 8 per row; each row starts at
// z = 0 and descends `dz` per move (0: level, at the rows' mean depth instead).
std::vector<Segment> rows(size_t count, double dz) {
    std::vector<Segment> moves;
    for (int row = 0; moves.size() < count; ++row) {
        const double y = 3.0 + 0.6 * (row % 56);
        double z = dz != 0.0 ? 0.0 : -0.4;
        for (int k = 0; k < 8 && moves.size() < count; ++k) {
            const double x0 = 3.0 + 4.0 * k;
            moves.push_back({Vec3d(x0, y, z), Vec3d(x0 + 4.0, y, z - dz)});
            z -= dz;
        }
    }
    return moves;
}

void ramp_rates(size_t count, double h) {
    std::printf("\nramp rates: %zu moves of 4 mm (ramps descending 0.1 mm each, or level), %.3f mm voxels\n", count, h);
    std::printf("%-22s %12s %12s %14s %14s %8s\n", "tool", "level mv/s", "ramp mv/s", "level evals/mv", "ramp evals/mv", "ramp/level");
    const std::pair<const char*, Tool> tools[] = {{"6 mm flat", flat_end_mill(6.0, 15.0)},
                                                  {"6 mm bull-nose r 1", bull_nose_mill(6.0, 1.0, 15.0)},
                                                  {"6 mm ball", ball_end_mill(6.0, 15.0)}};
    for (const auto& [name, tool] : tools) {
        double seconds[2], evals[2];
        for (int ramp = 0; ramp < 2; ++ramp) {
            Stock stock = Stock::box(Vec3d(0, 0, -10), Vec3d(40, 40, 0), h);
            const std::vector<Segment> moves = rows(count, ramp ? 0.1 : 0.0);
            CutStats total;
            const auto t0 = std::chrono::steady_clock::now();
            for (const Segment& m : moves) total.add(stock.cut(tool, m.a, m.b));
            seconds[ramp] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            evals[ramp] = double(total.voxels_evaluated) / double(moves.size());
        }
        std::printf("%-22s %12.0f %12.0f %14.0f %14.0f %8.2f\n", name, double(count) / seconds[0], double(count) / seconds[1], evals[0],
                    evals[1], seconds[1] / seconds[0]);
        std::printf("{\"bench\":\"mill_ramps\",\"tool\":\"%s\",\"voxel_mm\":%.3f,\"moves\":%zu,\"level_moves_per_s\":%.1f,"
                    "\"ramp_moves_per_s\":%.1f,\"ramp_over_level\":%.3f}\n",
                    name, h, count, double(count) / seconds[0], double(count) / seconds[1], seconds[1] / seconds[0]);
    }
}

}  // namespace

int main(int argc, char** argv) {
    size_t count = 10000, ramps = 2000;
    std::vector<double> voxels = {0.1, 0.05};
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string s = argv[i];
        if (s == "--moves") count = size_t(std::stoul(argv[i + 1]));
        else if (s == "--ramps") ramps = size_t(std::stoul(argv[i + 1]));
        else if (s == "--voxels") {
            voxels.clear();
            std::istringstream in(argv[i + 1]);
            for (std::string v; std::getline(in, v, ',');) voxels.push_back(std::stod(v));
        } else {
            std::fprintf(stderr, "usage: mill [--moves N] [--voxels 0.1,0.05] [--ramps N]\n");
            return 2;
        }
    }
    const Tool tool = ball_end_mill(6.0, 15.0);
    const std::vector<Segment> moves = raster(count);
    double length = 0.0;
    for (const Segment& m : moves) length += glm::length(m.b - m.a);
    std::printf("mill bench: %zu linear moves (%.0f mm of path) of a 6 mm ball end mill, 40 x 40 x 10 mm stock\n",
                moves.size(), length);
    std::printf("%8s %18s %10s %10s %12s %12s %10s %10s\n", "voxel", "grid", "seconds", "moves/s", "voxels/move", "removed mm3",
                "stock MiB", "peak MiB");
    double first = 0.0;
    for (const double h : voxels) {
        Stock stock = Stock::box(Vec3d(0, 0, -10), Vec3d(40, 40, 0), h);
        const Vec3i d = stock.geometry().dims;
        CutStats total;
        const auto t0 = std::chrono::steady_clock::now();
        for (const Segment& m : moves) total.add(stock.cut(tool, m.a, m.b));
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (first == 0.0) first = s;
        char grid[64];
        std::snprintf(grid, sizeof grid, "%dx%dx%d", d.x, d.y, d.z);
        std::printf("%8.3f %18s %10.3f %10.0f %12.0f %12.1f %10.1f %10.1f\n", h, grid, s, double(moves.size()) / s,
                    double(total.voxels_visited) / double(moves.size()), total.removed_mm3,
                    double(stock.memory_bytes()) / (1 << 20), peak_memory_mib());
        std::printf("{\"bench\":\"mill\",\"voxel_mm\":%.3f,\"moves\":%zu,\"seconds\":%.4f,\"moves_per_s\":%.1f,\"ratio_to_first\":%.3f,"
                    "\"stock_mib\":%.1f,\"peak_mib\":%.1f}\n",
                    h, moves.size(), s, double(moves.size()) / s, s / first, double(stock.memory_bytes()) / (1 << 20), peak_memory_mib());
    }
    if (ramps > 0) ramp_rates(ramps, voxels.front());
    return 0;
}
