// voxray sweep SCENE --vary KEY=v1,v2 ... -o DIR: speed against accuracy over stage choices
// (src/analysis/sweep/). Writes DIR/results.csv, DIR/results.json and DIR/pareto.svg. Under
// mpirun every rank runs this; the combinations are shared and rank 0 alone writes and talks.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "voxray/analysis/sweep.h"
#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/distributed/ranks.h"
#include "rank_memory_share.h"

namespace voxray::app {

namespace {

struct SweepArgs {
    std::string scene, out_dir;
    std::vector<std::string> vary, sets;
    std::string reference;
    int reference_spp = 4, repeats = 3, threads = 0;
    double max_memory_gib = 16.0;
};

int run_sweep_command(const SweepArgs& args, const GlobalOptions& global) {
    SweepOptions o;
    o.scene = args.scene;
    o.base_overrides = args.sets;
    for (const std::string& v : args.vary) o.axes.push_back(parse_sweep_axis(v));
    o.reference_exr = args.reference;
    o.reference_spp = args.reference_spp;
    o.repeats = args.repeats;
    o.threads = args.threads;
    o.quiet = global.quiet || global.json;
    o.memory_cap_bytes = uint64_t(args.max_memory_gib * double(uint64_t(1) << 30));
    const Ranks& ranks = Ranks::world();
    o.ranks = &ranks;
    const RankMemoryShare with_memory_share(ranks, o.memory_cap_bytes);
    if (ranks.root()) std::filesystem::create_directories(args.out_dir);
    const SweepRun run = with_memory_share([&] { return run_sweep(o); });
    if (!ranks.root()) return 0;
    const std::filesystem::path dir(args.out_dir);
    write_sweep_csv(run.points, (dir / "results.csv").string());
    write_sweep_json(run.points, run.reference, (dir / "results.json").string());
    write_sweep_svg(run.points, std::filesystem::path(args.scene).filename().string() + ": time vs mean ΔE2000",
                    (dir / "pareto.svg").string());
    if (global.json) {
        std::ifstream f(dir / "results.json");
        std::cout << f.rdbuf();
    } else if (!global.quiet) {
        std::fprintf(stderr, "%-40s %10s %10s %10s %10s\n", "settings", "seconds", "rmse", "max_abs", "dE2000");
        for (const SweepPoint& p : run.points) {
            std::string s;
            for (const std::string& k : p.overrides) s += (s.empty() ? "" : " ") + k;
            std::fprintf(stderr, "%-40s %10.4f %10.5f %10.5f %10.4f%s\n", s.c_str(), p.seconds, p.error.rmse,
                         p.error.max_abs, p.error.mean_de2000, p.pareto ? "  *" : "");
        }
        std::fprintf(stderr, "voxray: wrote %s/{results.csv,results.json,pareto.svg} (* = Pareto front)\n",
                     args.out_dir.c_str());
    }
    return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<SweepArgs>();
    CLI::App* sub = root.add_subcommand("sweep", "Time and error of every combination of scene settings");
    sub->add_option("scene", args->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
    sub->add_option("--vary", args->vary, "KEY=v1,v2,... (any --set key, e.g. volume.step=0.25,0.5); repeatable")
        ->required();
    sub->add_option("--set", args->sets, "Override a scene key for every render, e.g. --set film.width=128");
    auto* ref = sub->add_option("--reference", args->reference, "Reference image (scene-linear EXR)")
                    ->check(CLI::ExistingFile);
    sub->add_option("--reference-spp", args->reference_spp,
                    "Without --reference: render one with each varied *step key at its smallest value / 4 and "
                    "this many samples per pixel")
        ->check(CLI::Range(1, 65536))->excludes(ref)->capture_default_str();
    sub->add_option("--repeats", args->repeats, "Renders per combination; the median time is kept")
        ->check(CLI::Range(1, 1000))->capture_default_str();
    sub->add_option("--threads", args->threads,
                    "Worker threads of each render (0 = all cores; under mpirun give each rank its share)")
        ->check(CLI::Range(0, 4096))->capture_default_str();
    sub->add_option("--max-memory", args->max_memory_gib, "Refuse volumes larger than this many GiB")
        ->check(CLI::PositiveNumber)->capture_default_str();
    sub->add_option("-o,--output", args->out_dir, "Output folder")->required();
    sub->add_flag("--json", global.json, "Print results.json on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No progress output");
    Command c;
    c.sub = sub;
    c.run = [args, &global] { return run_sweep_command(*args, global); };
    return c;
}

}  // namespace voxray::app
