// One `voxray mill` run, start to finish, as a library call (the CLI, tests and bench/mill use
// it): the stock from [mill.stock] on a grid of the job's voxel size, the program read, the
// part's signed distance on the stock's grid, the simulation, and what it left on the part.
#pragma once

#include <atomic>
#include <memory>

#include "voxray/mill/simulate/mill_job.h"
#include "voxray/mill/simulate/simulate.h"
#include "voxray/mill/verify/cut_by.h"
#include "voxray/mill/verify/verify.h"

namespace voxray::mill {

struct MillRunOptions {
    bool quiet = false;
    const std::atomic<bool>* cancel = nullptr;  // Ctrl-C: the moves simulated so far are verified
};

struct MillRun {
    GcodeProgram program;
    std::unique_ptr<Stock> stock;
    Stock::Sdf initial;   // the stock before any cut
    Volume part;          // the part's signed distance on stock->geometry(), mm, negative inside
    SimulateResult simulation;
    VerifyResult verify;
    CutBy cut_by;         // which tool, operation and line made each face of the part's surface
    // A [[mesh]] part: its own triangles (world mm) and the thickness at their vertices.
    std::shared_ptr<const TriangleMesh> part_mesh;
    std::vector<float> part_mesh_thickness;
    std::vector<std::string> warnings;  // G-code lines skipped, part mesh defects
    double seconds_part = 0.0, seconds_verify = 0.0;
};

// The stock shape's exact signed distance (negative inside).
Stock::Sdf stock_sdf(const StockDesc& stock);

MillRun run_mill(const MillJob& job, const MillRunOptions& options = {});

}  // namespace voxray::mill
