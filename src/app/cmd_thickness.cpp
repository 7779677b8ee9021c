// voxray thickness VOLUME|MESH -o REPORT_DIR: local wall thickness by the ray and the sphere
// method, on a closed mesh or on a CT's sub-voxel iso-surface (analysis/thickness/thickness.h),
// with a verdict against --min-wall and a report folder (thickness_report.h). Exit code 0 on
// pass (or without --min-wall), 3 on fail (the report is written either way), 1 on an error.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "command_echo.h"
#include "option_values.h"
#include "voxray/analysis/thickness/thickness.h"
#include "voxray/analysis/thickness/thickness_report.h"
#include "voxray/app/commands.h"
#include "dicom_options.h"
#include "voxray/core/error.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/scene/parse_transform.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

struct ThicknessArgs {
    std::string input, output;
    std::string kind = "auto";       // auto | mesh | volume
    std::string method = "ray";
    double min_wall = std::nan("");  // NaN: not given
    std::string iso = "auto";
    std::string material = "above";
    std::string reconstruction = "trilinear";
    std::string mesh_units = "mm";
    double samples_per_mm2 = 0.0;
    double max_opening = 60.0;
    bool one_method = false;
    uint64_t seed = 1;
    size_t max_regions = 20;
    size_t csv_rows = 10000;
    double max_memory_gib = 16.0;
    DicomArgs dicom;  // --series, --dicom-resample
    std::string render = "ray";
    int spp = 0;
    std::vector<std::string> argv;
};

// Mesh or volume, from the extension (a .gz suffix aside): the mesh formats read_mesh knows.
bool looks_like_mesh(const std::string& path) {
    std::string p = path;
    std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (p.size() > 3 && p.ends_with(".gz")) p.resize(p.size() - 3);
    for (const char* ext : {".stl", ".obj", ".ply", ".3mf"})
        if (p.ends_with(ext)) return true;
    return false;
}

int run_thickness_command(const ThicknessArgs& a, const GlobalOptions& global) {
    const bool talk = !global.quiet && !global.json;
    ThicknessOptions o;
    if (!parse_thickness_method(a.method, o.method)) throw Error("--method: 'ray' or 'sphere', got '" + a.method + "'");
    if (!std::isnan(a.min_wall)) {
        if (!(a.min_wall > 0) || !std::isfinite(a.min_wall))
            throw Error("--min-wall: must be a thickness > 0 mm, got " + std::to_string(a.min_wall));
        o.min_wall_mm = a.min_wall;
    }
    if (a.csv_rows < 1) throw Error("--csv-rows: at least 1");
    if (!(a.samples_per_mm2 >= 0 && a.samples_per_mm2 <= 1e4))
        throw Error("--samples-per-mm2: must be in [0, 10000] (0: the default density)");
    if (!(a.max_opening > 0 && a.max_opening <= 180)) throw Error("--max-opening: must be in (0, 180] degrees");
    if (a.material != "above" && a.material != "below") throw Error("--material: 'above' or 'below', got '" + a.material + "'");
    if (a.kind != "auto" && a.kind != "mesh" && a.kind != "volume")
        throw Error("--input-kind: 'auto', 'mesh' or 'volume', got '" + a.kind + "'");
    o.samples_per_mm2 = a.samples_per_mm2;
    o.max_opening_deg = a.max_opening;
    o.both_methods = !a.one_method;
    o.seed = a.seed;
    o.max_regions = a.max_regions;
    o.material_above = a.material == "above";
    o.sampling = parse_surface_reconstruction(a.reconstruction);
    o.quiet = !talk;
    const bool mesh_input = a.kind == "auto" ? looks_like_mesh(a.input) : a.kind == "mesh";
    if (mesh_input && a.iso != "auto") throw Error("--iso: only for a volume; " + a.input + " is read as a mesh");

    ThicknessReportInputs in;
    in.input_path = a.input;
    for (const std::string& s : a.argv) in.command_line += (in.command_line.empty() ? "" : " ") + s;
    in.csv_rows = a.csv_rows;
    in.quiet = !talk;
    report::parse_report_integrator(a.render, in.render.integrator);
    in.render.spp = a.spp;

    const auto t0 = std::chrono::steady_clock::now();
    ThicknessResult r;
    if (mesh_input) {
        const auto unit = scene::mm_per_unit(a.mesh_units);
        if (!unit) throw Error("--mesh-units: unknown '" + a.mesh_units + "' (known: mm, cm, m, in)");
        MeshFile mf = read_mesh(a.input);
        for (const std::string& w : mf.warnings)
            if (talk) std::fprintf(stderr, "voxray: warning: %s: %s\n", a.input.c_str(), w.c_str());
        for (Vec3f& p : mf.mesh.positions) p *= float(*unit);
        if (mf.mesh.name.empty()) mf.mesh.name = a.input;
        if (talk)
            std::fprintf(stderr, "voxray: read %s (%zu triangles) in %.2fs\n", a.input.c_str(), mf.mesh.triangles.size(),
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        in.options = o;
        r = run_thickness(mf.mesh, o);
    } else {
        VolumeReadOptions ro;
        ro.memory_cap_bytes = uint64_t(a.max_memory_gib * double(uint64_t(1) << 30));
        apply_dicom_options(a.dicom, ro, !talk);
        const Volume volume = read_volume(a.input, ro);
        if (!(volume.value_slope > 0)) throw Error(a.input + ": value scaling slope is not positive");
        if (a.iso != "auto") {
            std::istringstream s(a.iso);
            double v;
            if (!(s >> v) || !(s >> std::ws).eof() || !std::isfinite(v)) throw Error("--iso: a number or 'auto', got '" + a.iso + "'");
            o.iso = (v - volume.value_intercept) / volume.value_slope;  // --iso is in the file's units
        }
        in.value_slope = volume.value_slope;
        in.value_intercept = volume.value_intercept;
        if (talk)
            std::fprintf(stderr, "voxray: read %s (%dx%dx%d) in %.2fs\n", a.input.c_str(), volume.dims().x, volume.dims().y,
                         volume.dims().z, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        in.options = o;
        r = run_thickness(volume, o);
    }
    const ThicknessReportFiles files = write_thickness_report(r, in, a.output);

    if (global.json) {
        std::cout << thickness_json(r, in) << "\n";
    } else if (!global.quiet) {
        const ThicknessStats& s = r.chosen_stats(o.method);
        const char* verdict = r.pass ? (*r.pass ? "PASS" : "FAIL") : "thickness";
        std::fprintf(stderr, "voxray: %s: %s method: min %.4g mm at (%.4g, %.4g, %.4g), mean %.4g, median %.4g, p5 %.4g mm",
                     verdict, thickness_method_name(o.method), r.min_mm, r.min_at.x, r.min_at.y, r.min_at.z, s.mean, s.p50, s.p5);
        if (o.min_wall_mm)
            std::fprintf(stderr, "; %.3g%% of the area thinner than %g mm in %zu region%s", 100 * s.thin_fraction, *o.min_wall_mm,
                         r.total_regions, r.total_regions == 1 ? "" : "s");
        std::fprintf(stderr, "\n");
        for (const std::string& n : r.notes) std::fprintf(stderr, "voxray: note: %s\n", n.c_str());
        const auto& sec = r.seconds;
        std::fprintf(stderr,
                     "voxray: wrote %s/report.html (+ json, csv, ply, png); iso-surface %.2fs, points %.2fs, measure %.2fs, "
                     "renders %.2fs, files %.2fs\n",
                     a.output.c_str(), sec.iso, sec.points, sec.measure, files.render_seconds, files.write_seconds);
    }
    return r.pass && !*r.pass ? 3 : 0;
}

}  // namespace

Command add_thickness_command(CLI::App& root, GlobalOptions& global) {
    auto a = std::make_shared<ThicknessArgs>();
    CLI::App* sub = root.add_subcommand(
        "thickness", "Local wall thickness (ray and sphere methods) of a closed mesh or a CT's iso-surface; write a report");
    sub->add_option("input", a->input, "Mesh (STL, OBJ, PLY, 3MF; closed, outward oriented) or volume (NRRD, MetaImage, NIfTI, TIFF)")
        ->required();
    sub->add_option("-o,--output", a->output, "Report folder (created)")->required();
    sub->add_option("--input-kind", a->kind, "auto (mesh by its extension) | mesh | volume")->capture_default_str();
    sub->add_option("--method", a->method, "ray | sphere: the method the colours, histogram, regions and verdict use (both are measured)")
        ->capture_default_str();
    sub->add_option("--min-wall", a->min_wall, "Minimum wall thickness, mm: thinner regions are marked and the verdict fails");
    sub->add_option("--iso", a->iso, "Volumes: iso value in the file's units, or 'auto' (ISO-50 between histogram peaks)")
        ->capture_default_str();
    sub->add_option("--material", a->material, "Volumes: material is above | below the iso value")->capture_default_str();
    sub->add_option("--reconstruction", a->reconstruction, "Volumes: trilinear | tricubic")->capture_default_str();
    sub->add_option("--mesh-units", a->mesh_units, "Meshes: mm | cm | m | in")->capture_default_str();
    sub->add_option("--samples-per-mm2", a->samples_per_mm2,
                    "Area-uniform points per mm^2 (0: 200000 over a mesh, one per voxel face on a CT)")
        ->capture_default_str();
    sub->add_option("--max-opening", a->max_opening,
                    "Sphere method: a ball limited by a wall meeting the point's at more than this angle (deg) is at an edge and stops")
        ->capture_default_str();
    sub->add_flag("--one-method", a->one_method,
                  "Measure only --method (the sphere method costs 20-50x the ray; without this flag both are measured)");
    sub->add_option("--seed", a->seed, "Seed of the area-uniform points")->capture_default_str();
    sub->add_option("--max-regions", a->max_regions, "Thin regions listed")->capture_default_str();
    sub->add_option("--csv-rows", a->csv_rows, "At most this many points in thickness.csv")->capture_default_str();
    sub->add_option("--render", a->render, "The report views' integrator: ray | path")
        ->check(CLI::IsMember({"ray", "path"}))->capture_default_str();
    sub->add_option("--spp", a->spp, "Samples per pixel of the report views (default: 4 ray, 64 path)")->check(CLI::Range(1, 65536));
    add_dicom_options(sub, a->dicom);
    sub->add_option("--max-memory", a->max_memory_gib, "Refuse volumes larger than this many GiB")->capture_default_str();
    sub->add_flag("--json", global.json, "Print every figure as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [a, &global, sub] {
                       a->argv = {"voxray", "thickness", a->input, "-o", a->output};
                       append_given_options(*sub, a->argv);
                       return run_thickness_command(*a, global);
                   }};
}

}  // namespace voxray::app
