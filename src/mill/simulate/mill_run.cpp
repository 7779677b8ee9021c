// One mill run: see voxray/mill/simulate/mill_run.h.
#include "voxray/mill/simulate/mill_run.h"

#include <chrono>

#include "voxray/scene/voxelize_object.h"

namespace voxray::mill {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Stock::Sdf stock_sdf(const StockDesc& s) {
    if (s.shape == StockShape::box) return [lo = s.lo, hi = s.hi](const Vec3d& p) { return box_sdf(p, lo, hi); };
    return [base = s.base, r = s.radius, h = s.height](const Vec3d& p) { return cylinder_z_sdf(p, base, r, h); };
}

MillRun run_mill(const MillJob& job, const MillRunOptions& options) {
    if (job.tools.tools.empty()) throw Error(SourceLoc{job.path, 1, 1}, "a mill scene needs [[tool]] tables for the program's tools");
    MillRun run;
    GcodeOptions gopts;
    gopts.skip_unsupported = job.skip_unsupported;
    gopts.work_offsets = job.work_offsets;
    const Vec3d lo = job.stock.bounds_lo(), hi = job.stock.bounds_hi();
    gopts.start = job.start.value_or(Vec3d(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), hi.z + 10.0));
    run.program = read_gcode_file(job.gcode, gopts);
    run.warnings = run.program.warnings;

    const StockDesc& sd = job.stock;
    run.stock = std::make_unique<Stock>(sd.shape == StockShape::box
                                            ? Stock::box(sd.lo, sd.hi, job.voxel)
                                            : Stock::cylinder(sd.base, sd.radius, sd.height, job.voxel));
    run.initial = stock_sdf(sd);

    // The part on the stock's grid, its distance searched a little beyond the allowance so
    // residue up to it (and gouges as deep) are measured sub-voxel; beyond, distance transforms.
    const auto t_part = std::chrono::steady_clock::now();
    VoxelizeSource part;
    part.object = job.part;
    part.loc = job.part_loc;
    part.options.mode = VoxelizeMode::sdf;
    part.options.grid = run.stock->geometry();
    part.options.sdf_band = float(std::max(4.0 * job.voxel, job.allowance + 6.0 * job.tolerance));
    part.options.quiet = options.quiet;
    run.part = voxelize_scene_object(job.scene, part, run.warnings);
    run.seconds_part = since(t_part);

    SimulateOptions sopts;
    sopts.chord_tolerance = job.chords();
    sopts.quiet = options.quiet;
    sopts.cancel = options.cancel;
    run.simulation = simulate(run.program, job.tools, *run.stock, sopts);

    const auto t_verify = std::chrono::steady_clock::now();
    VerifyOptions vopts;
    vopts.allowance = job.allowance;
    vopts.tolerance = job.tolerance;
    run.verify = verify_part(*run.stock, run.initial, run.part, vopts);
    attribute_gouges(run.verify.regions, run.program, job.tools, job.chords());
    run.seconds_verify = since(t_verify);
    return run;
}

}  // namespace voxray::mill
