// One mill run: see voxray/mill/simulate/mill_run.h.
#include "voxray/mill/simulate/mill_run.h"

#include <chrono>

#include "voxray/core/seconds_since.h"
#include "voxray/scene/voxelize_object.h"
#include "voxray/volume/sampler.h"

namespace voxray::mill {

Stock::Sdf stock_sdf(const StockDesc& s) {
    if (s.shape == StockShape::object) throw Error("stock_sdf: an object stock's distance comes from voxelizing it (run_mill)");
    if (s.shape == StockShape::box) return [lo = s.lo, hi = s.hi](const Vec3d& p) { return box_sdf(p, lo, hi); };
    return [base = s.base, r = s.radius, h = s.height](const Vec3d& p) { return cylinder_z_sdf(p, base, r, h); };
}

MillRun run_mill(const MillJob& job, const MillRunOptions& options) {
    if (job.tools.tools.empty()) throw Error(SourceLoc{job.path, 1, 1}, "a mill scene needs [[tool]] tables for the program's tools");
    MillRun run;
    GcodeOptions gopts;
    gopts.skip_unsupported = job.skip_unsupported;
    gopts.work_offsets = job.work_offsets;

    const StockDesc& sd = job.stock;
    if (sd.shape == StockShape::object) {
        // A casting or a previous operation's result: the object's signed distance, voxelized
        // at the stock's voxel size, is the stock's initial distance (trilinear; air outside).
        VoxelizeSource src;
        src.object = sd.object;
        src.loc = sd.loc;
        src.options.mode = VoxelizeMode::sdf;
        src.options.spacing = job.voxel;
        src.options.padding = 6;
        src.options.quiet = options.quiet;
        auto volume = std::make_shared<const Volume>(voxelize_scene_object(job.scene, src, run.warnings));
        const Bounds3f b = volume->geometry().world_bounds();
        run.initial = [volume, sampler = Sampler<float>(*volume)](const Vec3d& p) {
            const Vec3d q = volume->geometry().index_from_world(p);
            const Vec3d hi = Vec3d(volume->dims() - 1);
            if (q.x < 0 || q.y < 0 || q.z < 0 || q.x > hi.x || q.y > hi.y || q.z > hi.z) return double(volume->max_value());
            return double(sampler.value(Vec3f(q)));
        };
        run.stock = std::make_unique<Stock>(Stock::grid_around(Vec3d(b.lo), Vec3d(b.hi), job.voxel, 4), run.initial);
    } else {
        run.stock = std::make_unique<Stock>(sd.shape == StockShape::box ? Stock::box(sd.lo, sd.hi, job.voxel)
                                                                        : Stock::cylinder(sd.base, sd.radius, sd.height, job.voxel));
        run.initial = stock_sdf(sd);
    }
    // The program, started 10 mm above the middle of the stock's top unless the job says where.
    const GridGeometry& grid = run.stock->geometry();
    const Vec3d lo = grid.world_from_index(Vec3d(0.0)), hi = grid.world_from_index(Vec3d(grid.dims - 1));
    const Vec3d top = sd.shape == StockShape::object ? hi : sd.bounds_hi();
    gopts.start = job.start.value_or(Vec3d(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), top.z + 10.0));
    run.program = read_gcode_file(job.gcode, gopts);
    run.warnings.insert(run.warnings.begin(), run.program.warnings.begin(), run.program.warnings.end());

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
    run.seconds_part = seconds_since(t_part);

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
    run.cut_by = cut_by(run.verify, run.program, job.tools, job.chords(), job.voxel);
    for (const MeshDesc& m : job.scene.meshes)
        if (m.name == job.part) {
            std::vector<std::string> again;  // its reader warnings were said when it was voxelized
            run.part_mesh = scene_mesh_in_world(m, again);
            run.part_mesh_thickness = thickness_at_vertices(*run.stock, run.initial, run.part, *run.part_mesh);
        }
    run.seconds_verify = seconds_since(t_verify);
    return run;
}

}  // namespace voxray::mill
