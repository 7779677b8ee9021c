// voxray voxelize MESH|SCENE.toml -o OUT.nrrd --spacing S: a mesh file (any format read_mesh
// reads) or a scene's CSG solid ([[csg]]) to a binary, anti-aliased or signed-distance volume
// on the solid's own world coordinates (voxelize/voxelize.h), written atomically as NRRD, or as
// OpenVDB when OUT ends in .vdb (a level set for --mode sdf, a fog volume otherwise).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../scene/build_surfaces.h"
#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/csg/csg_solid.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/io/write_vdb.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray::app {

namespace {

struct VoxelizeArgs {
    std::string input;
    std::string output;
    std::string mode = "binary";
    std::string solid;  // scene: which [[csg]] (by name); empty = the only one / the first
    double max_memory_mib = 4096.0;
    bool no_gzip = false;
    VoxelizeOptions options;
};

bool is_scene(const std::string& path) {
    return path.size() > 5 && path.compare(path.size() - 5, 5, ".toml") == 0;
}

Volume voxelize_scene_solid(const VoxelizeArgs& args, std::vector<std::string>& warnings, std::string& what,
                            VoxelizeStats& stats) {
    SceneDesc desc = load_scene_file(args.input);
    if (desc.solids.empty()) throw Error(SourceLoc{args.input}, "the scene has no [[csg]] solid to voxelize");
    size_t pick = 0;
    if (!args.solid.empty()) {
        std::vector<std::string> names;
        for (const CsgDesc& c : desc.solids) names.push_back(c.name);
        auto it = std::find(names.begin(), names.end(), args.solid);
        if (it == names.end()) {
            const std::string hint = did_you_mean(args.solid, names);
            throw Error(SourceLoc{args.input}, "--solid: no [[csg]] named '" + args.solid + "'" +
                                                   (hint.empty() ? "" : "; " + hint));
        }
        pick = size_t(it - names.begin());
    } else if (desc.solids.size() > 1) {
        warnings.push_back("the scene has " + std::to_string(desc.solids.size()) + " [[csg]] solids; voxelizing the first ('" +
                           desc.solids[0].name + "'), choose with --solid NAME");
    }
    // Only the chosen solid (and its mesh operands) is loaded: no volumes, no [[mesh]] entries.
    SceneDesc only;
    only.path = desc.path;
    only.solids.push_back(desc.solids[pick]);
    const SurfaceScene surfaces = build_surfaces(only, 0, warnings);
    what = "CSG solid '" + desc.solids[pick].name + "' of " + args.input;
    Volume v = voxelize_csg(*surfaces.objects().at(0).solid, args.options, &stats);
    v.name = what;
    return v;
}

int run_voxelize(VoxelizeArgs& args, const GlobalOptions& global) {
    if (!parse_voxelize_mode(args.mode, args.options.mode))
        throw Error("--mode: unknown mode '" + args.mode + "' (known: binary, antialiased, sdf)" +
                    [&] {
                        const std::string h = did_you_mean(args.mode, {"binary", "antialiased", "sdf"});
                        return h.empty() ? std::string() : "; " + h;
                    }());
    if (!(args.max_memory_mib > 0)) throw Error("--max-memory: must be > 0 MiB");
    args.options.max_memory_bytes = uint64_t(args.max_memory_mib * 1024.0 * 1024.0);
    args.options.quiet = global.quiet || global.json;

    std::vector<std::string> warnings;
    std::string what = args.input;
    VoxelizeStats stats;
    Volume volume;
    if (is_scene(args.input)) {
        volume = voxelize_scene_solid(args, warnings, what, stats);
    } else {
        MeshReadOptions ro;
        ro.max_memory_bytes = args.options.max_memory_bytes;
        MeshFile file = read_mesh(args.input, ro);
        for (const std::string& w : file.warnings) warnings.push_back(args.input + ": " + w);
        if (file.mesh.name.empty()) file.mesh.name = args.input;
        const MeshBvh bvh(std::make_shared<TriangleMesh>(std::move(file.mesh)));
        volume = voxelize_mesh(bvh, args.options, &stats);
    }
    if (args.output.size() > 4 && args.output.compare(args.output.size() - 4, 4, ".vdb") == 0) {
        // A level set's background is its narrow band: the SDF is clamped to +-band, so the
        // writer's default (the largest |distance|) is that band.
        VdbWriteOptions vo;
        vo.grid_class = args.options.mode == VoxelizeMode::sdf ? VdbGridClass::level_set : VdbGridClass::fog_volume;
        vo.grid_name = args.options.mode == VoxelizeMode::sdf ? "surface" : "density";
        write_vdb(volume, args.output, vo);
    } else {
        write_nrrd(volume, args.output, !args.no_gzip);
    }

    if (global.json) {
        nlohmann::json j;
        j["input"] = args.input;
        j["output"] = args.output;
        j["mode"] = voxelize_mode_name(args.options.mode);
        j["spacing_mm"] = args.options.spacing;
        j["directions"] = args.options.directions;
        j["dims"] = {stats.dims.x, stats.dims.y, stats.dims.z};
        const GridGeometry& g = volume.geometry();
        j["origin_mm"] = {g.origin.x, g.origin.y, g.origin.z};
        j["type"] = voxel_type_name(volume.type());
        j["voxels"] = stats.voxels;
        j["inside_voxels"] = stats.inside_voxels;
        j["inside_volume_mm3"] = stats.inside_volume_mm3;
        j["disputed_voxels"] = stats.disputed_voxels;
        j["rays"] = stats.rays;
        j["seconds"] = stats.seconds;
        j["content"] = volume.metadata["content"];
        j["warnings"] = warnings;
        std::cout << j.dump(2) << "\n";
    } else if (!global.quiet) {
        for (const std::string& w : warnings) std::fprintf(stderr, "voxray: warning: %s\n", w.c_str());
        const Vec3i d = stats.dims;
        std::fprintf(stderr,
                     "voxray: wrote %s (%s, %dx%dx%d %s = %llu voxels at %g mm; inside %llu voxels, %.6g mm^3; "
                     "%.2fs)\n",
                     args.output.c_str(), voxelize_mode_name(args.options.mode), d.x, d.y, d.z,
                     voxel_type_name(volume.type()), (unsigned long long)stats.voxels, args.options.spacing,
                     (unsigned long long)stats.inside_voxels, stats.inside_volume_mm3, stats.seconds);
    }
    return 0;
}

}  // namespace

Command add_voxelize_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<VoxelizeArgs>();
    VoxelizeOptions& o = args->options;
    CLI::App* sub = root.add_subcommand("voxelize", "Voxelize a mesh or a scene's CSG solid into a volume (NRRD)");
    sub->add_option("input", args->input, "Mesh file (STL, OBJ, PLY, 3MF) or SCENE.toml with a [[csg]] solid")
        ->required();
    sub->add_option("-o,--output", args->output, "Output volume (.nrrd, or .vdb: OpenVDB level set for sdf, fog volume otherwise)")->required();
    sub->add_option("--spacing", o.spacing, "Voxel spacing, mm")->required();
    sub->add_option("--mode", args->mode, "binary | antialiased | sdf (signed distance, negative inside)")->capture_default_str();
    sub->add_option("--directions", o.directions, "Ray directions voted over (odd, 1..7)")->capture_default_str();
    sub->add_option("--supersample", o.supersample, "Antialiased: sub-rows per voxel per axis")->capture_default_str();
    sub->add_flag("--u8", o.coverage_u8, "Antialiased: store coverage as u8 0..255 instead of f32");
    sub->add_option("--sdf-band", o.sdf_band, "SDF: clamp distances beyond this, mm (0 = 4 voxels)")
        ->capture_default_str();
    sub->add_option("--padding", o.padding, "Voxels of margin around the solid")->capture_default_str();
    sub->add_option("--max-memory", args->max_memory_mib, "Refuse grids needing more than this, MiB")
        ->capture_default_str();
    sub->add_option("--solid", args->solid, "Scene input: the [[csg]] solid to voxelize, by name");
    sub->add_flag("--no-gzip", args->no_gzip, "Write raw NRRD data instead of gzip");
    sub->add_flag("--json", global.json, "Print what was written as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [args, &global] { return run_voxelize(*args, global); }};
}

}  // namespace voxray::app
