// voxray mesh VOLUME --iso VALUE -o OUT.stl|ply: the iso-surface of any volume voxray reads
// (analysis/isosurface.h), closed at the grid boundary, vertices on the reconstructed field,
// written atomically; a one-line summary, or every figure as JSON.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "voxray/analysis/isosurface.h"
#include "option_values.h"
#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

struct MeshArgs {
    std::string input;
    std::string output;
    double iso = std::nan("");
    std::string reconstruction = "trilinear";
    bool no_project = false;
    bool open = false;
    double max_memory_gib = 16.0;
};

bool ends_with(const std::string& s, const std::string& tail) {
    if (s.size() < tail.size()) return false;
    for (size_t i = 0; i < tail.size(); ++i)
        if (std::tolower((unsigned char)s[s.size() - tail.size() + i]) != tail[i]) return false;
    return true;
}

std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

int run_mesh(const MeshArgs& args, const GlobalOptions& global) {
    if (!ends_with(args.output, ".stl") && !ends_with(args.output, ".ply"))
        throw Error("-o " + args.output + ": the mesh format comes from the extension; use .stl or .ply");
    if (!std::isfinite(args.iso)) throw Error("--iso: must be a finite number");
    if (!(args.max_memory_gib > 0)) throw Error("--max-memory: must be > 0 GiB");
    IsosurfaceOptions o;
    o.sampling = parse_surface_reconstruction(args.reconstruction);
    o.project = !args.no_project;
    o.close_at_grid_boundary = !args.open;
    o.quiet = global.quiet || global.json;

    const auto t0 = std::chrono::steady_clock::now();
    VolumeReadOptions ro;
    ro.memory_cap_bytes = uint64_t(args.max_memory_gib * double(uint64_t(1) << 30));
    const Volume volume = read_volume(args.input, ro);
    const double seconds_read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // --iso is in the file's physical units (e.g. HU); voxels stay as stored.
    if (!(volume.value_slope > 0))
        throw Error(args.input + ": value scaling slope " + std::to_string(volume.value_slope) +
                    " is not positive; an iso value cannot be mapped to stored voxels");
    const double stored_iso = (args.iso - volume.value_intercept) / volume.value_slope;
    const double lo = volume.min_value() * volume.value_slope + volume.value_intercept;
    const double hi = volume.max_value() * volume.value_slope + volume.value_intercept;
    if (!(args.iso >= lo && args.iso < hi))
        throw Error("--iso " + number_text(args.iso) + ": outside the values of " + args.input + " [" +
                    number_text(lo) + ", " + number_text(hi) +
                    "], so there is no surface (material is where value > iso)");
    o.iso = float(stored_iso);

    IsosurfaceStats stats;
    const TriangleMesh mesh = extract_isosurface(volume, o, &stats);
    const auto t1 = std::chrono::steady_clock::now();
    const MeshDiagnostics d = diagnose_mesh(mesh);
    const double seconds_diagnose = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const auto t2 = std::chrono::steady_clock::now();
    write_mesh(mesh, args.output);
    const double seconds_write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();

    if (global.json) {
        nlohmann::json j;
        j["input"] = args.input;
        j["output"] = args.output;
        j["iso"] = args.iso;
        j["iso_stored"] = stored_iso;
        j["reconstruction"] = args.reconstruction;
        j["projected_onto_field"] = o.project;
        j["closed_at_grid_boundary"] = o.close_at_grid_boundary;
        j["dims"] = {volume.dims().x, volume.dims().y, volume.dims().z};
        j["type"] = voxel_type_name(volume.type());
        j["triangles"] = stats.triangles;
        j["vertices"] = stats.vertices;
        j["projected_vertices"] = stats.projected;
        j["unprojected_vertices"] = stats.unprojected;
        j["cap_vertices"] = stats.cap_vertices;
        j["max_residual"] = stats.max_residual;
        j["closed"] = d.closed;
        j["boundary_edges"] = d.boundary_edges;
        j["non_manifold_edges"] = d.non_manifold_edges;
        j["misoriented_edges"] = d.misoriented_edges;
        j["components"] = d.components;
        j["volume_mm3"] = d.signed_volume_mm3;
        j["area_mm2"] = d.area_mm2;
        j["seconds"] = {{"read", seconds_read},
                        {"extract", stats.seconds_extract},
                        {"project", stats.seconds_project},
                        {"diagnose", seconds_diagnose},
                        {"write", seconds_write}};
        std::cout << j.dump(2) << "\n";
    } else if (!global.quiet) {
        std::fprintf(stderr, "voxray: wrote %s (%zu triangles, %zu vertices, %s, %zu component%s, %.6g mm^3; extract %.2fs, project %.2fs)\n",
                     args.output.c_str(), stats.triangles, stats.vertices,
                     d.closed ? "closed" : "open", d.components, d.components == 1 ? "" : "s", d.signed_volume_mm3, stats.seconds_extract,
                     stats.seconds_project);
        if (mesh.triangles.empty()) std::fprintf(stderr, "voxray: warning: the surface is empty\n");
    }
    return 0;
}

}  // namespace

Command add_mesh_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<MeshArgs>();
    CLI::App* sub = root.add_subcommand("mesh", "Extract an iso-surface of a volume as a mesh (STL or PLY)");
    sub->add_option("input", args->input, "Volume file (NRRD, MetaImage, NIfTI, TIFF)")->required();
    sub->add_option("--iso", args->iso, "Iso value, in the file's physical units; material is where value > iso")
        ->required();
    sub->add_option("-o,--output", args->output, "Output mesh (.stl or .ply)")->required();
    sub->add_option("--reconstruction", args->reconstruction, "trilinear | tricubic (interpolating B-spline)")
        ->capture_default_str();
    sub->add_flag("--no-project", args->no_project, "Keep the edge-interpolated vertices (no Newton onto the field)");
    sub->add_flag("--open", args->open, "Leave the surface open where it leaves the grid (default: capped, closed)");
    sub->add_option("--max-memory", args->max_memory_gib, "Refuse volumes larger than this many GiB")->capture_default_str();
    sub->add_flag("--json", global.json, "Print every figure as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [args, &global] { return run_mesh(*args, global); }};
}

}  // namespace voxray::app
