// voxray porosity VOLUME -o REPORT_DIR: the voids and inclusions of a CT of a part
// (analysis/porosity/porosity.h) with a report folder (porosity_report.h). With --max-porosity,
// exit code 0 on pass and 3 on fail (the report is written either way); without it 0; 1 on an
// error (bad input: nothing is measured).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "voxray/analysis/porosity/porosity.h"
#include "voxray/analysis/porosity/porosity_report.h"
#include "command_echo.h"
#include "voxray/app/commands.h"
#include "dicom_options.h"
#include "voxray/core/error.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

struct PorosityArgs {
    std::string volume, output;
    std::string iso = "auto";
    std::optional<double> inclusion_threshold, min_volume, min_voxels, max_porosity;
    std::string reconstruction = "catmull-rom";
    int subsamples = 8;
    bool no_render = false;
    double max_memory_gib = 16.0;
    DicomArgs dicom;  // --series, --dicom-resample
    std::string render = "ray";
    int spp = 0;
    std::vector<std::string> argv;
};

double number(const std::string& text, const char* what) {
    std::istringstream in(text);
    double v;
    if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v)) throw Error(std::string(what) + ": a number or 'auto', got '" + text + "'");
    return v;
}

int run_porosity_command(const PorosityArgs& a, const GlobalOptions& global) {
    const bool talk = !global.quiet && !global.json;
    PorosityOptions o;
    if (a.iso != "auto") o.iso = number(a.iso, "--iso");
    if (a.min_volume && a.min_voxels) throw Error("--min-volume and --min-voxels: give one of them");
    if (a.min_volume) {
        if (!(*a.min_volume >= 0)) throw Error("--min-volume: must be >= 0 mm^3");
        o.min_volume_mm3 = a.min_volume;
    }
    if (a.min_voxels) {
        if (!(*a.min_voxels >= 0)) throw Error("--min-voxels: must be >= 0");
        o.min_voxels = *a.min_voxels;
    }
    if (a.max_porosity && !(*a.max_porosity >= 0 && *a.max_porosity <= 1))
        throw Error("--max-porosity: a fraction in [0, 1], got " + std::to_string(*a.max_porosity));
    o.max_porosity = a.max_porosity;
    if (a.reconstruction == "trilinear") o.reconstruction = Reconstruction::trilinear;
    else if (a.reconstruction == "catmull-rom") o.reconstruction = Reconstruction::catmull_rom;
    else throw Error("--reconstruction: 'catmull-rom' or 'trilinear', got '" + a.reconstruction + "'");
    o.subsamples = a.subsamples;
    o.quiet = !talk;

    const auto t0 = std::chrono::steady_clock::now();
    VolumeReadOptions ro;
    ro.memory_cap_bytes = uint64_t(a.max_memory_gib * double(uint64_t(1) << 30));
    apply_dicom_options(a.dicom, ro, !talk);
    const Volume volume = read_volume(a.volume, ro);
    // Thresholds are in the file's physical units (e.g. HU); the voxels stay as stored.
    if (!(volume.value_slope > 0)) throw Error(a.volume + ": value scaling slope is not positive");
    const auto stored = [&](double v) { return (v - volume.value_intercept) / volume.value_slope; };
    if (o.iso) o.iso = stored(*o.iso);
    if (a.inclusion_threshold) o.inclusion_threshold = stored(*a.inclusion_threshold);
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (talk)
        std::fprintf(stderr, "voxray: read %s (%dx%dx%d %s) in %.2fs\n", a.volume.c_str(), volume.dims().x, volume.dims().y,
                     volume.dims().z, voxel_type_name(volume.type()), read_s);

    const PorosityResult r = run_porosity(volume, o);
    PorosityReportInputs in;
    in.volume_path = a.volume;
    for (const std::string& s : a.argv) in.command_line += (in.command_line.empty() ? "" : " ") + s;
    in.options = o;
    in.value_slope = volume.value_slope;
    in.value_intercept = volume.value_intercept;
    in.renders = !a.no_render;
    in.quiet = !talk;
    report::parse_report_integrator(a.render, in.render.integrator);
    in.render.spp = a.spp;
    const PorosityReportFiles files = write_porosity_report(r, volume, in, a.output);

    if (global.json) {
        std::cout << porosity_json(r, in) << "\n";
    } else if (!global.quiet) {
        const double phys_iso = r.iso * volume.value_slope + volume.value_intercept;
        std::fprintf(stderr, "voxray: %s%zu pore(s), %.6g mm^3: porosity %.4g %% of the part (%.6g mm^3) at iso %.6g",
                     r.pass ? (*r.pass ? "PASS: " : "FAIL: ") : "", r.pores.size(), r.pore_volume_mm3, 100 * r.porosity,
                     r.part_volume_mm3, phys_iso);
        if (r.inclusion_threshold) std::fprintf(stderr, "; %zu inclusion(s), %.6g mm^3", r.inclusions.size(), r.inclusion_volume_mm3);
        std::fprintf(stderr, "\n");
        if (!r.pores.empty()) {
            const PoreMeasure& p = r.pores.front();
            std::fprintf(stderr, "voxray: largest pore %.6g mm^3 (diameter %.4g mm, sphericity %.3g) at (%.5g, %.5g, %.5g) mm\n",
                         p.volume_mm3, p.equivalent_diameter_mm, p.sphericity, p.centroid.x, p.centroid.y, p.centroid.z);
        }
        for (const std::string& n : r.notes) std::fprintf(stderr, "voxray: note: %s\n", n.c_str());
        const auto& s = r.seconds;
        std::fprintf(stderr, "voxray: wrote %s/report.html (+ json, csv%s); labels %.2fs, volumes %.2fs, surfaces %.2fs, render %.2fs\n",
                     a.output.c_str(), in.renders ? ", nrrd, png" : "", s.labels, s.measures, s.surfaces, files.render_seconds);
    }
    return r.pass && !*r.pass ? 3 : 0;
}

}  // namespace

Command add_porosity_command(CLI::App& root, GlobalOptions& global) {
    auto a = std::make_shared<PorosityArgs>();
    CLI::App* sub = root.add_subcommand("porosity", "Find the voids and inclusions of a CT of a part, with sizes, shapes and positions; write a report");
    sub->add_option("volume", a->volume, "Volume file (NRRD, MetaImage, NIfTI, TIFF)")->required();
    sub->add_option("-o,--output", a->output, "Report folder (created)")->required();
    sub->add_option("--iso", a->iso, "Void | material iso value in the file's units, or 'auto' (ISO-50 between histogram peaks)")
        ->capture_default_str();
    sub->add_option("--inclusion-threshold", a->inclusion_threshold, "Also find inclusions: regions above this value (file's units)");
    sub->add_option("--min-volume", a->min_volume, "Smallest counted pore or inclusion, mm^3");
    sub->add_option("--min-voxels", a->min_voxels, "Smallest counted pore or inclusion, in voxel volumes (default 8)");
    sub->add_option("--max-porosity", a->max_porosity, "Verdict: pass when the porosity (a fraction) is at most this; exit 3 on fail");
    sub->add_option("--reconstruction", a->reconstruction, "catmull-rom | trilinear: the field whose sub-voxel volume is measured")
        ->capture_default_str();
    sub->add_option("--subsamples", a->subsamples, "Points per axis in a boundary cell (1-16)")->check(CLI::Range(1, 16))->capture_default_str();
    sub->add_flag("--no-render", a->no_render, "Skip the report's volume render");
    sub->add_option("--render", a->render, "The report render's integrator: ray | path")->check(CLI::IsMember({"ray", "path"}))->capture_default_str();
    sub->add_option("--spp", a->spp, "Samples per pixel of the render (default: 4 ray, 64 path)")->check(CLI::Range(1, 65536));
    add_dicom_options(sub, a->dicom);
    sub->add_option("--max-memory", a->max_memory_gib, "Refuse volumes larger than this many GiB")->capture_default_str();
    sub->add_flag("--json", global.json, "Print every figure as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [a, &global, sub] {
                       a->argv = {"voxray", "porosity", a->volume, "-o", a->output};
                       append_given_options(*sub, a->argv);
                       return run_porosity_command(*a, global);
                   }};
}

}  // namespace voxray::app
