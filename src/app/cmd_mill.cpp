// voxray mill SCENE -o DIR, or voxray mill --stock ... --part ... --gcode ... --tools ... -o DIR:
// simulate a G-code program on a voxel stock and report the residue and gouges on the part
// (mill/simulate/mill_run.h, mill/report/mill_report.h). Exit code 0 when the part is on size
// with no collision, 3 when a gouge, a collision or a rapid cut was found (the report is written
// either way), 130 when interrupted (what was simulated is verified and written), 1 on an error.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>

#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/mill/report/mill_report.h"

namespace voxray::app {

namespace {

std::atomic<bool> g_cancel{false};
extern "C" void on_mill_sigint(int) {
    g_cancel.store(true);
    std::signal(SIGINT, SIG_DFL);
}

struct MillArgs {
    std::string scene, output;
    std::string gcode, part, tools, stock;
    double voxel = 0.0, allowance = -1.0, tolerance = 0.0;
    std::vector<std::string> sets;
    bool no_renders = false;
    std::string render = "ray";  // the report renders' integrator: ray | path
    int spp = 0;
    std::vector<std::string> argv;
};

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
}

// --stock box:x0,y0,z0,x1,y1,z1 | cylinder:x,y,z,radius,height as a [mill.stock] table.
std::string stock_table(const std::string& spec) {
    const size_t colon = spec.find(':');
    const std::string kind = spec.substr(0, colon);
    std::vector<double> v;
    std::istringstream in(colon == std::string::npos ? "" : spec.substr(colon + 1));
    for (std::string item; std::getline(in, item, ',');) {
        try {
            size_t used = 0;
            v.push_back(std::stod(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw Error("--stock: '" + item + "' is not a number");
        }
    }
    std::ostringstream s;
    s.precision(17);
    if (kind == "box" && v.size() == 6)
        s << "box = { min = [" << v[0] << ", " << v[1] << ", " << v[2] << "], max = [" << v[3] << ", " << v[4] << ", " << v[5] << "] }\n";
    else if (kind == "cylinder" && v.size() == 5)
        s << "cylinder = { base = [" << v[0] << ", " << v[1] << ", " << v[2] << "], radius = " << v[3] << ", height = " << v[4] << " }\n";
    else
        throw Error("--stock: give box:x0,y0,z0,x1,y1,z1 or cylinder:x,y,z,radius,height (mm), got '" + spec + "'");
    return s.str();
}

// The flags as a mill scene (the tool table's [[tool]]s are read from its own file).
mill::MillJob job_from_flags(const MillArgs& a) {
    if (a.gcode.empty() || a.part.empty() || a.tools.empty() || a.stock.empty())
        throw Error("voxray mill: give a SCENE, or all of --gcode, --part, --tools and --stock");
    std::ostringstream s;
    s << "[mill]\ngcode = " << quoted(a.gcode) << "\npart = \"part\"\n[mill.stock]\n" << stock_table(a.stock)
      << "[[mesh]]\nname = \"part\"\nfile = " << quoted(a.part) << "\n";
    // Read on its own, so its errors cite its own lines.
    const mill::ToolTable table = mill::read_tool_table_file(a.tools);
    mill::MillJob job = mill::parse_mill_job(s.str(), "<command line>", a.sets);
    job.tools = table;
    return job;
}

int run_mill_command(const MillArgs& a, const GlobalOptions& global) {
    if (a.output.empty()) throw Error("voxray mill: -o DIR is required");
    std::vector<std::string> sets = a.sets;
    if (a.voxel > 0) sets.push_back("mill.voxel=" + std::to_string(a.voxel));
    if (a.allowance >= 0) sets.push_back("mill.allowance=" + std::to_string(a.allowance));
    if (a.tolerance > 0) sets.push_back("mill.tolerance=" + std::to_string(a.tolerance));
    MillArgs with = a;
    with.sets = sets;
    const mill::MillJob job = a.scene.empty() ? job_from_flags(with) : mill::load_mill_job(a.scene, sets);

    g_cancel = false;
    std::signal(SIGINT, on_mill_sigint);
    mill::MillRunOptions ro;
    ro.quiet = global.quiet || global.json;
    ro.cancel = &g_cancel;
    const mill::MillRun run = mill::run_mill(job, ro);
    std::signal(SIGINT, SIG_DFL);
    if (!global.json)
        for (const std::string& w : run.warnings) std::fprintf(stderr, "voxray: warning: %s\n", w.c_str());

    mill::MillReportOptions rep;
    rep.quiet = ro.quiet;
    rep.renders = !a.no_renders;
    report::parse_report_integrator(a.render, rep.render.integrator);
    rep.render.spp = a.spp;
    for (const std::string& s : a.argv) rep.command_line += (rep.command_line.empty() ? "" : " ") + s;
    mill::write_mill_outputs(job, run, a.output, rep);

    const mill::SimulateResult& sim = run.simulation;
    if (global.json) {
        std::cout << mill::mill_json(job, run).dump(2) << "\n";
    } else if (!global.quiet) {
        for (const mill::MillEvent& e : sim.events)
            std::fprintf(stderr, "%s:%d: %s (T%d, %.3g mm^3)\n", job.gcode.c_str(), e.line, mill::to_string(e.kind), e.tool, e.volume_mm3);
        std::fprintf(stderr,
                     "voxray: %s: %zu moves in %.2fs (%.0f moves/s); residue %.4g mm^3 (max %.3f mm), %zu gouge region(s) (max "
                     "depth %.3f mm); wrote %s/report.html\n",
                     mill_passes(run) ? "PASS" : "FAIL", sim.moves_done, sim.seconds,
                     sim.seconds > 0 ? double(sim.moves_done) / sim.seconds : 0.0, run.verify.residue_volume_mm3,
                     run.verify.max_thickness, run.verify.gouge_regions, run.verify.max_gouge_depth, a.output.c_str());
    }
    if (sim.cancelled) {
        std::fprintf(stderr, "voxray: interrupted after line %d: the report shows the stock simulated so far\n", sim.last_line);
        return 130;
    }
    return mill::mill_passes(run) ? 0 : 3;
}

}  // namespace

Command add_mill_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<MillArgs>();
    CLI::App* sub = root.add_subcommand("mill", "Simulate a G-code program on a voxel stock; report residue and gouges on the part");
    sub->add_option("scene", args->scene, "Mill scene (TOML with [mill], [[tool]] and the part); docs/mill.md")->check(CLI::ExistingFile);
    sub->add_option("-o,--output", args->output, "Output folder: residue.nrrd, thickness.nrrd, labels.nrrd, report.html, report.json")
        ->required();
    sub->add_option("--gcode", args->gcode, "Without a scene: the program")->check(CLI::ExistingFile);
    sub->add_option("--part", args->part, "Without a scene: the nominal part, a mesh file (STL/OBJ/PLY/3MF)")->check(CLI::ExistingFile);
    sub->add_option("--tools", args->tools, "Without a scene: a TOML file of [[tool]] tables")->check(CLI::ExistingFile);
    sub->add_option("--stock", args->stock, "Without a scene: box:x0,y0,z0,x1,y1,z1 or cylinder:x,y,z,radius,height (mm)");
    sub->add_option("--voxel", args->voxel, "Voxel size, mm (mill.voxel)")->check(CLI::PositiveNumber);
    sub->add_option("--allowance", args->allowance, "Stock to leave, mm (mill.allowance)")->check(CLI::NonNegativeNumber);
    sub->add_option("--tolerance", args->tolerance, "Tolerance band, mm (mill.tolerance)")->check(CLI::PositiveNumber);
    sub->add_option("--set", args->sets, "Override a scene key, e.g. --set mill.voxel=0.1");
    sub->add_flag("--no-renders", args->no_renders, "report.html without the renders (faster)");
    sub->add_option("--render", args->render, "The report renders' integrator: ray (the ray caster, quick) | path (the path tracer)")
        ->check(CLI::IsMember({"ray", "path"}))->capture_default_str();
    sub->add_option("--spp", args->spp, "Samples per pixel of the report renders (default: 2 ray, 64 path)")->check(CLI::Range(1, 65536));
    sub->add_flag("--json", global.json, "Print the report's figures as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No progress output");
    return Command{sub, [args, &global] {
                       MillArgs& a = *args;
                       a.argv = {"voxray", "mill"};
                       if (!a.scene.empty()) a.argv.push_back(a.scene);
                       for (const auto& [flag, value] : {std::pair{"--gcode", a.gcode}, {"--part", a.part}, {"--tools", a.tools},
                                                         {"--stock", a.stock}})
                           if (!value.empty()) a.argv.insert(a.argv.end(), {flag, value});
                       for (const std::string& s : a.sets) a.argv.insert(a.argv.end(), {"--set", s});
                       a.argv.insert(a.argv.end(), {"-o", a.output});
                       return run_mill_command(a, global);
                   }};
}

}  // namespace voxray::app
