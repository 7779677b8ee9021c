// voxray compare VOLUME MESH -o REPORT_DIR: how far a mesh lies from the sub-voxel iso-surface
// of the volume it was reconstructed from (analysis/compare/compare.h), with a verdict against
// a tolerance and a report folder (compare_report.h). Exit code 0 on pass, 3 on fail (the
// report is written either way), 1 on an error (bad input: nothing is measured).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "command_echo.h"
#include "option_values.h"
#include "voxray/analysis/compare/compare.h"
#include "voxray/analysis/compare/compare_report.h"
#include "voxray/analysis/compare/transform_file.h"
#include "voxray/app/commands.h"
#include "dicom_options.h"
#include "voxray/core/error.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/scene/parse_transform.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

struct CompareArgs {
    std::string volume, mesh, output;
    std::string iso = "auto";
    double tolerance = 0.1;
    std::string align = "none";
    bool icp_scale = false;
    double icp_trim = 1.0;
    std::string material = "auto";
    std::string initial_transform, save_transform;
    bool samples_csv = false;
    std::string mesh_units = "mm", mesh_space = "lps";
    std::string mesh_scale = "1";  // per-axis factors, e.g. 1,-1,1 for InVesalius's negated y
    std::string reconstruction = "trilinear";
    double samples_per_mm2 = 0.0;
    double pass_fraction = 0.95;
    double search_mm = 0.0;
    bool no_overlap = false;
    double max_memory_gib = 16.0;
    DicomArgs dicom;  // --series, --dicom-resample
    std::string render = "ray";  // the report views' integrator: ray | path
    int spp = 0;                 // their samples per pixel (0: the integrator's default)
    std::vector<std::string> argv;
};

double mesh_units(const std::string& units) {
    if (auto mm = scene::mm_per_unit(units)) return *mm;
    const std::string hint = did_you_mean(units, scene::unit_names());
    throw Error("--mesh-units: unknown '" + units + "' (known: mm, cm, m, in)" + (hint.empty() ? "" : "; " + hint));
}

int run_compare_command(const CompareArgs& a, const GlobalOptions& global) {
    const bool talk = !global.quiet && !global.json;
    CompareOptions o;
    if (a.iso != "auto") {
        std::istringstream in(a.iso);
        double v;
        if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v)) throw Error("--iso: a number or 'auto', got '" + a.iso + "'");
        o.iso = v;
    }
    if (!(a.tolerance > 0)) throw Error("--tolerance: must be > 0 mm");
    if (!(a.samples_per_mm2 >= 0 && a.samples_per_mm2 <= 1e4)) throw Error("--samples-per-mm2: must be in [0, 10000] (0: one per voxel face)");
    if (!(a.pass_fraction >= 0 && a.pass_fraction <= 1)) throw Error("--pass-fraction: must be in [0, 1]");
    if (a.align != "none" && a.align != "icp" && a.align != "global")
        throw Error("--align: 'none', 'icp' or 'global', got '" + a.align + "'");
    if (a.material != "auto" && a.material != "above" && a.material != "below")
        throw Error("--material: 'auto', 'above' or 'below', got '" + a.material + "'");
    if (!(a.icp_trim > 0 && a.icp_trim <= 1)) throw Error("--icp-trim: must be in (0, 1]");
    if (a.icp_scale && a.align == "none") throw Error("--icp-scale needs --align icp or --align global");
    if (a.mesh_space != "lps" && a.mesh_space != "ras") throw Error("--mesh-space: 'lps' or 'ras', got '" + a.mesh_space + "'");
    const double unit = mesh_units(a.mesh_units);
    o.tolerance_mm = a.tolerance;
    o.sampling = parse_surface_reconstruction(a.reconstruction);
    o.samples_per_mm2 = a.samples_per_mm2;
    o.pass_fraction = a.pass_fraction;
    o.search_mm = a.search_mm;
    o.align = a.align == "icp" ? Alignment::icp : a.align == "global" ? Alignment::global : Alignment::none;
    o.icp_scale = a.icp_scale;
    o.icp_trim = a.icp_trim;
    o.material = a.material == "above" ? MaterialSide::above : a.material == "below" ? MaterialSide::below : MaterialSide::detect;
    if (!a.initial_transform.empty()) o.initial_transform = read_transform_file(a.initial_transform);
    o.overlap = !a.no_overlap;
    o.quiet = !talk;

    const auto t0 = std::chrono::steady_clock::now();
    VolumeReadOptions ro;
    ro.memory_cap_bytes = uint64_t(a.max_memory_gib * double(uint64_t(1) << 30));
    apply_dicom_options(a.dicom, ro, !talk);
    Volume volume = read_volume(a.volume, ro);
    // --iso is in the file's physical units (e.g. HU); the voxels stay as stored.
    if (!(volume.value_slope > 0)) throw Error(a.volume + ": value scaling slope is not positive");
    if (o.iso) o.iso = (*o.iso - volume.value_intercept) / volume.value_slope;
    MeshFile mf = read_mesh(a.mesh);
    for (const std::string& w : mf.warnings)
        if (talk) std::fprintf(stderr, "voxray: warning: %s: %s\n", a.mesh.c_str(), w.c_str());
    // Into the volume's world: millimetres, and LPS (RAS meshes have x and y the other way;
    // mirroring two axes keeps the triangles' orientation).
    const Vec3f axes = (a.mesh_space == "ras" ? Vec3f(-1.f, -1.f, 1.f) : Vec3f(1.f)) *
                       Vec3f(parse_triple<double>(a.mesh_scale, "--mesh-scale"));
    if (axes.x == 0 || axes.y == 0 || axes.z == 0 || !std::isfinite(axes.x + axes.y + axes.z))
        throw Error("--mesh-scale: every factor must be a non-zero number, got '" + a.mesh_scale + "'");
    for (Vec3f& p : mf.mesh.positions) p = float(unit) * axes * p;
    // A mirror (an odd number of negative factors, e.g. InVesalius's 1,-1,1) turns the winding
    // inside out; turn it back so the normals still point out of the part (polarity reads them).
    if (axes.x * axes.y * axes.z < 0)
        for (Triangle& t : mf.mesh.triangles) std::swap(t.y, t.z);
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (talk)
        std::fprintf(stderr, "voxray: read %s (%dx%dx%d) and %s (%zu triangles) in %.2fs\n", a.volume.c_str(), volume.dims().x,
                     volume.dims().y, volume.dims().z, a.mesh.c_str(), mf.mesh.triangles.size(), read_s);

    const CompareResult r = run_compare(volume, mf.mesh, o);
    CompareReportInputs in;
    in.volume_path = a.volume;
    in.mesh_path = a.mesh;
    for (const std::string& s : a.argv) in.command_line += (in.command_line.empty() ? "" : " ") + s;
    in.options = o;
    in.mesh_units = a.mesh_units;
    in.mesh_space = a.mesh_space;
    in.quiet = !talk;
    report::parse_report_integrator(a.render, in.render.integrator);
    in.render.spp = a.spp;
    in.samples_csv = a.samples_csv;
    in.save_transform = a.save_transform;
    if (!a.save_transform.empty())
        write_transform_file(a.save_transform, r.alignment,
                             "voxray compare " + a.volume + " " + a.mesh + (r.alignment_text.empty() ? "" : ": " + r.alignment_text));
    const CompareReportFiles files = write_compare_report(r, std::move(volume), in, a.output);

    if (global.json) {
        std::cout << compare_json(r, in) << "\n";
    } else if (!global.quiet) {
        const DeviationStats& m = r.mesh_stats;
        std::fprintf(stderr,
                     "voxray: %s: %.1f%% of the mesh within +-%g mm (mesh -> iso-surface mean %+.4g, RMS %.4g, max |d| %.4g mm; "
                     "symmetric Hausdorff %.4g mm) at iso %.6g\n",
                     r.pass ? "PASS" : "FAIL", 100 * m.within_tolerance, a.tolerance, m.mean, m.rms, m.hausdorff, r.hausdorff_mm,
                     r.iso * volume.value_slope + volume.value_intercept);
        if (!r.alignment_text.empty()) std::fprintf(stderr, "voxray: alignment: %s\n", r.alignment_text.c_str());
        for (const std::string& n : r.notes) std::fprintf(stderr, "voxray: note: %s\n", n.c_str());
        const auto& s = r.seconds;
        std::fprintf(stderr,
                     "voxray: wrote %s/report.html (+ json, ply, png%s); iso-surface %.2fs, samples %.2fs, mesh->iso %.2fs, "
                     "iso->mesh %.2fs, overlap %.2fs, renders %.2fs, files %.2fs\n",
                     a.output.c_str(), a.samples_csv ? ", samples.csv.gz" : "", s.iso, s.sampling, s.mesh_to_iso, s.iso_to_mesh, s.overlap, files.render_seconds,
                     files.write_seconds);
    }
    return r.pass ? 0 : 3;
}

}  // namespace

Command add_compare_command(CLI::App& root, GlobalOptions& global) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* sub = root.add_subcommand(
        "compare", "Measure a mesh against the sub-voxel iso-surface of the volume it came from; write a report");
    sub->add_option("volume", a->volume, "Volume file (NRRD, MetaImage, NIfTI, TIFF)")->required();
    sub->add_option("mesh", a->mesh, "Mesh file (STL, OBJ, PLY, 3MF, optionally .gz)")->required();
    sub->add_option("-o,--output", a->output, "Report folder (created)")->required();
    sub->add_option("--iso", a->iso, "Iso value in the file's units, or 'auto' (ISO-50 between histogram peaks)")
        ->capture_default_str();
    sub->add_option("--tolerance", a->tolerance, "Tolerance, mm")->capture_default_str();
    sub->add_option("--pass-fraction", a->pass_fraction, "Area fraction that must lie within tolerance, both directions")
        ->capture_default_str();
    sub->add_option("--align", a->align,
                    "none | icp (point-to-plane best fit from the given pose) | global (principal-axes pre-alignment for an "
                    "unknown pose, then ICP)")
        ->capture_default_str();
    sub->add_flag("--icp-scale", a->icp_scale, "With --align: also fit a uniform scale (bounded; global estimates it first)");
    sub->add_option("--icp-trim", a->icp_trim,
                    "Trimmed ICP: fit only this fraction of the closest pairs (a mesh that is part of the object, a scan with holes)")
        ->capture_default_str();
    sub->add_option("--material", a->material,
                    "auto | above | below: which side of the iso value the material lies on (below: a signed distance "
                    "negative inside, an inverted scan, a mould)")
        ->capture_default_str();
    sub->add_option("--initial-transform", a->initial_transform,
                    "Move the mesh by this first: a 4x4 matrix as text, or an ITK/Slicer .tfm/.txt affine");
    sub->add_option("--save-transform", a->save_transform, "Write the mesh's total motion (initial + alignment): .tfm for ITK, else 4x4 text");
    sub->add_flag("--samples-csv", a->samples_csv, "Also write samples.csv.gz (every sample, up to 1e6 per direction)");
    sub->add_option("--mesh-units", a->mesh_units, "mm | cm | m | in")->capture_default_str();
    sub->add_option("--mesh-space", a->mesh_space, "lps (the volume's world) | ras (x and y negated)")->capture_default_str();
    sub->add_option("--mesh-scale", a->mesh_scale, "Per-axis factors applied to the mesh, N or X,Y,Z (e.g. 1,-1,1)")
        ->capture_default_str();
    sub->add_option("--reconstruction", a->reconstruction, "trilinear | tricubic")->capture_default_str();
    sub->add_option("--samples-per-mm2", a->samples_per_mm2, "Face samples per mm^2 on each surface, plus every vertex (0: one per voxel face)")
        ->capture_default_str();
    sub->add_option("--search", a->search_mm, "Farther than this (mm) from a surface is no data (0: 10 voxels)")
        ->capture_default_str();
    sub->add_flag("--no-overlap", a->no_overlap, "Skip the volume overlap (Dice, Jaccard)");
    sub->add_option("--render", a->render, "The report views' integrator: ray (the ray caster, quick) | path (the path tracer)")
        ->check(CLI::IsMember({"ray", "path"}))->capture_default_str();
    sub->add_option("--spp", a->spp, "Samples per pixel of the report views (default: 4 ray, 64 path)")->check(CLI::Range(1, 65536));
    add_dicom_options(sub, a->dicom);
    sub->add_option("--max-memory", a->max_memory_gib, "Refuse volumes larger than this many GiB")->capture_default_str();
    sub->add_flag("--json", global.json, "Print every figure as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [a, &global, sub] {
                       a->argv = {"voxray", "compare", a->volume, a->mesh, "-o", a->output};
                       append_given_options(*sub, a->argv);
                       return run_compare_command(*a, global);
                   }};
}

}  // namespace voxray::app
