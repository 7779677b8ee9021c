// voxray render [SCENE|VOLUME|MESH] -o OUT: load, build, render, write; Ctrl-C keeps what was
// rendered. A volume or a mesh gets the automatic scene (scene/auto_scene.h).
#include <atomic>
#include <chrono>
#include <csignal>
#include <sched.h>
#include <unistd.h>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "voxray/app/commands.h"
#include "dicom_options.h"
#include "rank_memory_share.h"
#include "voxray/core/progress.h"
#include "voxray/film/image_output.h"
#include "voxray/core/seconds_since.h"
#include "voxray/integrator/progressive.h"
#include "voxray/integrator/render.h"
#include "voxray/distributed/ranks.h"
#include "voxray/integrator/resume_file.h"
#include "voxray/scene/scene_fingerprint.h"
#include "voxray/post/apply_post.h"
#include "voxray/core/atomic_file.h"
#include "voxray/scene/auto_scene.h"
#include "voxray/scene/classified_extinction.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void on_sigint(int) {
    g_cancel.store(true);
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

// SIGTERM stops a render as Ctrl-C does: it is how mpirun stops the job when a rank dies or its
// own Ctrl-C comes, about a second before it kills what is left (docs/distributed.md).
extern "C" void on_sigterm(int) {
    g_cancel.store(true);
    std::signal(SIGTERM, SIG_DFL);
}

struct RenderArgs {
    std::string scene;
    std::string output = "voxray.png";
    int width = 0, height = 0, spp = 0, threads = 0;
    std::vector<std::string> sets;
    std::string display = "sRGB", view = "Standard";
    bool stats = false;
    double max_memory_gib = 16.0;
    DicomArgs dicom;  // --series, --dicom-resample
    std::string save_scene;  // the automatic scene, as rendered
    std::string mode;        // render.mode; "path" also writes the automatic scene for the path tracer
    double time_budget = 0, noise_target = 0;  // the path tracer's budgets (0: none)
    bool adaptive = false;                      // per-pixel stopping at the noise target
    int min_spp = 16;
    std::string save_volume;  // the classified extinction, as OpenVDB (scene/classified_extinction.h)
    std::string grid;         // OpenVDB input: the grid to read
    std::string resume;       // a path-traced EXR to continue (integrator/resume_file.h)
    double checkpoint_seconds = 0;  // the path tracer: save the state this often
    bool output_given = false;
};

double since(std::chrono::steady_clock::time_point t) { return seconds_since(t); }

// Where a path render keeps its state when interrupted or checkpointed: the .partial EXR of the
// output (out.png -> out.partial.exr, beside the display image).
std::string state_path(const std::string& output) {
    std::filesystem::path p(partial_path(output));
    p.replace_extension(".exr");
    return p.string();
}

bool is_exr(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower((unsigned char)c));
    return ext == ".exr";
}

// A path-traced EXR: the image with the sample counts and the error in its header, and the
// resume state as a second part.
void write_path_exr(const Film& film, const std::string& path, const ProgressiveState& state, const SceneFingerprint& scene,
                    double error, bool complete, OutputOptions options) {
    const ExrDataPart part = resume_part(state, scene);
    options.exr_half = false;
    options.exr_attributes = resume_summary(state, error, complete);
    options.exr_data_part = &part;
    write_image(film, path, options);
}

int run_render(RenderArgs args, const GlobalOptions& global) {
    std::string why;
    if (!is_supported_image_path(args.output, &why)) throw Error(args.output + ": " + why);
    if (!args.resume.empty()) {
        if (!is_exr(args.resume)) throw Error("--resume " + args.resume + ": continues a path-traced .exr (its resume state)");
        // Without -o, the render continues into the file it resumes (a .partial one into its final name).
        if (!args.output_given) {
            std::filesystem::path p(args.resume);
            const std::string stem = p.stem().string();
            if (stem.size() > 8 && stem.ends_with(".partial")) p.replace_filename(stem.substr(0, stem.size() - 8) + ".exr");
            args.output = p.string();
        }
    }

    std::vector<std::string> overrides = args.sets;
    if (args.width) overrides.push_back("film.width=" + std::to_string(args.width));
    if (args.height) overrides.push_back("film.height=" + std::to_string(args.height));
    if (args.spp) overrides.push_back("film.spp=" + std::to_string(args.spp));
    // A time or noise budget alone is not capped by the scene's spp: the passes go on to the
    // most samples --spp allows.
    else if (args.time_budget > 0 || args.noise_target > 0) overrides.push_back("film.spp=65536");
    // First, so that a --set render.mode=... given as well wins.
    if (!args.mode.empty()) overrides.insert(overrides.begin(), "render.mode=\"" + args.mode + "\"");
    const AutoRender integrator = args.mode == "path" ? AutoRender::path : AutoRender::ray_cast;

    // Ctrl-C from here on stops cleanly: before rendering nothing is written, during rendering
    // the finished tiles are saved under a .partial name.
    g_cancel = false;
    std::signal(SIGINT, on_sigint);
    std::signal(SIGTERM, on_sigterm);
    // Under mpirun every rank runs this command; rank 0 alone writes files and talks.
    const Ranks& ranks = Ranks::world();
    // mpirun binds each rank to one core unless told otherwise, and the rank's threads then
    // share that core: say so, since every rank is meant to use its share of the machine.
    if (ranks.root() && std::getenv("OMPI_COMM_WORLD_SIZE") && !global.quiet && !global.json) {
        cpu_set_t mask;
        const long machine = sysconf(_SC_NPROCESSORS_ONLN);
        if (sched_getaffinity(0, sizeof mask, &mask) == 0 && CPU_COUNT(&mask) < machine / std::max(1, ranks.local_size()) &&
            args.threads != 1)
            std::fprintf(stderr,
                         "voxray: warning: mpirun bound rank 0 to %d of this machine's %ld cores; its threads share them. "
                         "Give mpirun --bind-to none (or --map-by node:PE=N) so each rank's threads get their cores\n",
                         CPU_COUNT(&mask), machine);
    }
    const auto t_parse = std::chrono::steady_clock::now();
    VolumeReadOptions read_options;
    read_options.memory_cap_bytes = uint64_t(args.max_memory_gib * double(1ull << 30));
    const RankMemoryShare with_memory_share(ranks, read_options.memory_cap_bytes);
    apply_dicom_options(args.dicom, read_options, global.quiet || global.json);
    read_options.grid = args.grid;
    const InputKind kind = args.scene.empty() ? InputKind::scene : input_kind(args.scene);
    if (!args.save_scene.empty() && kind == InputKind::scene)
        throw Error("--save-scene: only for a volume or a mesh (the automatic scene); " +
                    (args.scene.empty() ? std::string("the default scene is scenes/default.toml") : args.scene + " is a scene already"));
    // A volume is read once: for its histogram (the transfer function) and for the render.
    std::vector<Volume> volumes;
    std::string auto_text;
    if (kind == InputKind::volume) {
        volumes.push_back(with_memory_share([&] { return read_volume(args.scene, read_options); }));
        auto_text = auto_volume_scene(args.scene, volumes.back(), "", integrator);
    } else if (kind == InputKind::mesh) {
        auto_text = auto_mesh_scene(args.scene, "", integrator);
    }
    SceneDesc desc = kind != InputKind::scene ? parse_scene(auto_text, "<automatic scene for " + args.scene + ">", overrides)
                     : args.scene.empty()     ? parse_scene(default_scene_text(), "<default scene>", overrides)
                                              : load_scene_file(args.scene, overrides);
    if (!args.save_scene.empty() && ranks.root()) {
        const std::string dir = std::filesystem::path(args.save_scene).parent_path().string();
        if (!dir.empty()) std::filesystem::create_directories(dir);
        write_text_atomically(args.save_scene, kind == InputKind::volume
                                                   ? auto_volume_scene(args.scene, volumes.back(), dir, integrator)
                                                   : auto_mesh_scene(args.scene, dir, integrator));
    }
    const double parse_s = since(t_parse);
    RenderScene scene = with_memory_share([&] {
        return volumes.empty() ? build_scene(desc, read_options) : build_scene(desc, std::move(volumes), nullptr, read_options);
    });
    // What the scene could only partly build (a broken mesh, an open CSG operand) is said even
    // with --quiet: the picture is not what the scene asked for.
    if (!global.json && ranks.root())
        for (const std::string& w : scene.warnings) std::fprintf(stderr, "voxray: warning: %s\n", w.c_str());
    if (g_cancel) {
        std::fprintf(stderr, "voxray: interrupted before rendering; nothing written\n");
        return 130;
    }
    if (!args.save_volume.empty() && ranks.root()) save_classified_volume(scene, args.save_volume);

    const bool exr = is_exr(args.output);
    const bool path = desc.render.mode == RayMode::path;
    // The path tracer renders in passes that can stop and continue (in RGB or with hero
    // wavelengths; wavelength bins render a fixed sample count, integrator/spectral_render.cpp).
    const bool progressive = renders_progressively(desc);
    AovSet aovs;
    // Display images carry no AOVs; a path render keeps them, and the denoiser's features, for
    // the EXR of its state as well (so that any of its states continues into any output).
    aovs.depth = aovs.normal = aovs.object_id = exr || path;
    const PostStep* denoise = find_denoise(desc.post);
    if (denoise && !path)
        throw Error(denoise->loc, "[[post]] filter = \"denoise\" needs the path tracer's features: render.mode = \"path\" (or --mode path)");
    aovs.albedo = aovs.feature_normal = aovs.variance = path;
    Film film(desc.film.width, desc.film.height, aovs);
    if ((!args.resume.empty() || args.checkpoint_seconds > 0) && !progressive)
        throw Error(std::string(args.resume.empty() ? "--checkpoint" : "--resume") +
                    " continues the path tracer's passes (render.mode = \"path\", or --mode path); this scene is " +
                    (path ? "spectral in wavelength bins (they render a fixed --spp; film.spectral.sampling = \"hero\" renders in passes)" : "ray cast"));
    ProgressiveState state;
    SceneFingerprint fingerprint;
    if (progressive) fingerprint = scene_fingerprint(scene);
    if (!args.resume.empty()) {
        state = read_resume_state(args.resume, fingerprint, film.width(), film.height(), film.aov_words(), aovs.albedo);
        if (!global.quiet && !global.json && ranks.root())
            std::fprintf(stderr, "voxray: continuing %s: %d spp in %d passes, %.1fs so far\n", args.resume.c_str(), state.spp,
                         state.passes, state.seconds);
    }
    const std::string state_file = state_path(args.output);
    bool checkpointed = false;

    RenderOptions ropts;
    ropts.threads = args.threads;
    ropts.quiet = global.quiet || global.json || !ranks.root();
    ropts.cancel = &g_cancel;
    ropts.ranks = &ranks;
    ropts.budget.seconds = args.time_budget;
    ropts.budget.noise = args.noise_target;
    ropts.budget.adaptive = args.adaptive;
    ropts.budget.min_spp = args.min_spp;
    if (progressive) ropts.progressive_state = &state;
    OutputOptions oopts;
    // A path-traced EXR keeps full float precision: it is an estimate (a reference, a sum to
    // continue), and half would round its low-noise tail.
    oopts.exr_half = !path;
    oopts.display = args.display;
    oopts.view = args.view;
    if (args.checkpoint_seconds > 0 && ranks.root()) {
        ropts.checkpoint_seconds = args.checkpoint_seconds;
        ropts.checkpoint = [&](const ProgressiveState& st) {
            Film copy(film.width(), film.height(), film.aovs());
            resolve_state(st, copy);
            apply_post(desc.post, copy);
            write_path_exr(copy, state_file, st, fingerprint, st.halves.relative_error(), false, oopts);
            checkpointed = true;
        };
    }
    if (args.adaptive && !(args.noise_target > 0)) throw Error("--adaptive stops each pixel at the noise target: give --noise too");
    if ((args.time_budget > 0 || args.noise_target > 0) && desc.render.mode != RayMode::path)
        throw Error("--time and --noise budget the path tracer's passes (render.mode = \"path\", or --mode path); this scene is ray cast");
    const RenderStats rs = render(scene, film, ropts);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (!ranks.root()) return rs.cancelled ? 130 : 0;  // the film is rank 0's to write
    // [[post]] is part of the image the scene describes: every output (EXR colour too) gets it;
    // the AOVs are data and stay as rendered.
    apply_post(desc.post, film);

    const std::string out = rs.cancelled ? partial_path(args.output) : args.output;
    // Said before the file is written: mpirun kills what is left of the job about a second
    // after stopping it (docs/distributed.md).
    if (rs.cancelled && ranks.distributed()) {
        std::string who;
        for (const int r : rs.unfinished_ranks) who += (who.empty() ? "" : ", ") + std::to_string(r);
        std::fprintf(stderr, "voxray: the MPI job of %d ranks was stopped (mpirun's Ctrl-C, or a rank that ended)%s; saving what rank 0 has\n",
                     ranks.size(), who.empty() ? "" : ("; rank " + who + " had tiles out that never came back").c_str());
    }
    const auto t_write = std::chrono::steady_clock::now();
    // Interrupted before its first pass ended, a path render has nothing to continue: its
    // finished tiles are saved as an image alone (a state of no samples would not resume).
    const bool resumable = progressive && (!rs.cancelled || state.passes > 0);
    if (resumable && exr) {
        write_path_exr(film, out, state, fingerprint, rs.error_estimate, !rs.cancelled, oopts);
    } else {
        write_image(film, out, oopts);
        // An interrupted path render keeps its state beside the display image.
        if (resumable && rs.cancelled) write_path_exr(film, state_file, state, fingerprint, rs.error_estimate, false, oopts);
    }
    // A checkpoint this run wrote is superseded by the finished output.
    if (checkpointed && !rs.cancelled && state_file != out) std::filesystem::remove(state_file);
    const double write_s = since(t_write);

    if (rs.cancelled && progressive && !resumable)
        std::fprintf(stderr,
                     "voxray: interrupted before the first pass ended: its finished tiles saved to %s; nothing to "
                     "continue (run the render again)\n",
                     out.c_str());
    else if (rs.cancelled && progressive)
        std::fprintf(stderr,
                     "voxray: interrupted after %d whole passes (%d spp), saved to %s%s%s\n"
                     "voxray: continue with: voxray render %s--resume %s -o %s\n",
                     state.passes, state.spp, out.c_str(), out == state_file ? "" : " and its state to ",
                     out == state_file ? "" : state_file.c_str(), args.scene.empty() ? "" : (args.scene + " ").c_str(),
                     state_file.c_str(), args.output.c_str());
    else if (rs.cancelled)
        std::fprintf(stderr, "voxray: interrupted: %d of %d tiles rendered, saved to %s\n", rs.tiles_done,
                     rs.tiles_total, out.c_str());
    else if (!global.quiet && !global.json)
        std::fprintf(stderr, "voxray: wrote %s (%dx%d, %.2fs)\n", out.c_str(), film.width(), film.height(), rs.seconds);

    if (args.stats || global.json) {
        nlohmann::json j;
        j["scene"] = desc.path;
        j["output"] = out;
        j["complete"] = !rs.cancelled;
        if (!args.resume.empty()) j["resumed_from"] = args.resume;
        if (resumable && rs.cancelled) j["state"] = exr ? out : state_file;
        j["width"] = film.width();
        j["height"] = film.height();
        j["spp"] = desc.film.spp;
        j["threads"] = rs.threads;
        j["integrator"] = desc.render.mode == RayMode::path ? "path" : "dvr";
        j["warnings"] = scene.warnings;
        j["seconds"] = {{"parse", parse_s}, {"load", scene.stats.load_seconds}, {"build", scene.stats.build_seconds},
                        {"render", rs.seconds}, {"write", write_s}};
        if (ranks.distributed())
            j["distributed"] = {{"ranks", ranks.size()}, {"ranks_on_this_machine", ranks.local_size()},
                                {"chunks_sent", rs.chunks_sent}, {"serve_seconds", rs.serve_seconds},
                                {"share_seconds", rs.share_seconds},
                                {"serve_seconds_per_chunk", rs.chunks_sent ? rs.serve_seconds / double(rs.chunks_sent) : 0.0}};
        j["rays"] = rs.counters.rays;
        j["volume_samples"] = rs.counters.volume_samples;
        j["shaded_samples"] = rs.counters.shaded_samples;
        j["skipped_macrocells"] = rs.counters.skipped_cells;
        j["rays_per_second"] = rs.seconds > 0 ? double(rs.counters.rays) / rs.seconds : 0.0;
        j["samples_per_second"] = rs.seconds > 0 ? double(rs.counters.volume_samples) / rs.seconds : 0.0;
        j["memory_mib"] = {{"peak", peak_memory_mib()},
                           {"volumes", double(scene.stats.volume_bytes) / (1 << 20)},
                           {"fields", double(scene.stats.field_bytes) / (1 << 20)},
                           {"acceleration", double(scene.stats.acceleration_bytes) / (1 << 20)},
                           {"majorants", double(scene.stats.medium_bytes) / (1 << 20)},
                           {"environment", double(scene.stats.environment_bytes) / (1 << 20)}};
        if (path) {
            nlohmann::json passes = nlohmann::json::array();
            for (const PassReport& p : rs.passes)
                passes.push_back({{"pass", p.pass}, {"spp", p.spp}, {"seconds", p.seconds}, {"active", p.active},
                                  {"error", std::isfinite(p.error) ? nlohmann::json(p.error) : nlohmann::json()}});
            j["spp"] = rs.passes.empty() ? 0 : rs.passes.back().spp;
            j["progressive"] = {{"passes", passes}, {"stopped_by", rs.stopped_by},
                                {"error_estimate", std::isfinite(rs.error_estimate) ? nlohmann::json(rs.error_estimate) : nlohmann::json()}};
            // A path is one camera sample; its events are the scattering vertices.
            j["path"] = {{"paths", rs.counters.rays},
                         {"paths_per_second", j["rays_per_second"]},
                         {"scatter_events", rs.counters.scatter_events},
                         {"shadow_rays", rs.counters.shadow_rays},
                         {"tentative_collisions", rs.counters.volume_samples},
                         {"majorant_violations", rs.counters.majorant_violations},
                         {"max_depth", desc.render.path.max_depth}};
        }
        // Multifield classification: what each field is, its memory and what making it cost.
        j["fields"] = nlohmann::json::array();
        for (const FieldStat& f : scene.stats.fields)
            j["fields"].push_back({{"name", f.name}, {"what", f.what}, {"dims", {f.dims.x, f.dims.y, f.dims.z}},
                                   {"mib", double(f.bytes) / (1 << 20)}, {"seconds", f.seconds}, {"state", f.state}});
        if (global.json) {
            std::cout << j.dump(2) << "\n";
        } else {
            const auto& s = j["seconds"];
            std::fprintf(stderr,
                         "phases   parse %.3fs  load %.3fs  build %.3fs  render %.3fs  write %.3fs\n"
                         "rays     %llu (%.2f M/s)\n"
                         "samples  %llu (%.1f M/s), shaded %llu, skipped as empty %llu (cells walked, or DVR points scanned)\n"
                         "memory   peak %.1f MiB (volumes %.1f MiB, fields %.1f MiB, macrocells %.2f MiB)\n",
                         s["parse"].get<double>(), s["load"].get<double>(), s["build"].get<double>(),
                         s["render"].get<double>(), s["write"].get<double>(),
                         (unsigned long long)rs.counters.rays, j["rays_per_second"].get<double>() * 1e-6,
                         (unsigned long long)rs.counters.volume_samples, j["samples_per_second"].get<double>() * 1e-6,
                         (unsigned long long)rs.counters.shaded_samples, (unsigned long long)rs.counters.skipped_cells,
                         j["memory_mib"]["peak"].get<double>(), j["memory_mib"]["volumes"].get<double>(),
                         j["memory_mib"]["fields"].get<double>(), j["memory_mib"]["acceleration"].get<double>());
            if (path)
                std::fprintf(stderr, "passes   %zu, %d spp, stopped by %s, estimated relative error %.2f %%\n", rs.passes.size(),
                             rs.passes.empty() ? 0 : rs.passes.back().spp, rs.stopped_by.c_str(), 100.0 * rs.error_estimate);
            if (path)
                std::fprintf(stderr,
                             "paths    %llu (%.2f M/s), %.2f scattering events and %.2f shadow rays per path, "
                             "%llu sigma_t lookups (tentative collisions or voxels integrated), %llu above their majorant\n"
                             "         majorant grid %.2f MiB, environment %.2f MiB\n",
                             (unsigned long long)rs.counters.rays, j["rays_per_second"].get<double>() * 1e-6,
                             rs.counters.rays ? double(rs.counters.scatter_events) / double(rs.counters.rays) : 0.0,
                             rs.counters.rays ? double(rs.counters.shadow_rays) / double(rs.counters.rays) : 0.0,
                             (unsigned long long)rs.counters.volume_samples, (unsigned long long)rs.counters.majorant_violations,
                             j["memory_mib"]["majorants"].get<double>(), j["memory_mib"]["environment"].get<double>());
            for (const FieldStat& f : scene.stats.fields)
                std::fprintf(stderr, "field    %s: %s, %dx%dx%d f32, %.1f MiB, %s in %.3fs\n", f.name.c_str(), f.what.c_str(),
                             f.dims.x, f.dims.y, f.dims.z, double(f.bytes) / (1 << 20), f.state.c_str(), f.seconds);
        }
    }
    // The other ranks may wait for messages rank 0 will not send: end the job.
    if (rs.cancelled) Ranks::abort_job(130);
    return rs.cancelled ? 130 : 0;
}

}  // namespace

Command add_render_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* sub = root.add_subcommand("render", "Render a scene (the built-in default scene when none is given)");
    sub->add_option("scene", args->scene,
                    "Scene file (TOML; docs/scene-format.md), or a volume or mesh to look at with an automatic scene "
                    "(also a DICOM folder or DICOMDIR)")
        ->check(CLI::ExistingPath);
    sub->add_option("--mode", args->mode,
                    "Integrator (render.mode): dvr, path, mip, isosurface, ... (docs/scene-format.md); with a volume or "
                    "mesh, path also writes the automatic scene for the path tracer (a medium, a key light and a sky)");
    sub->add_option("--save-scene", args->save_scene, "With a volume or mesh: write the automatic scene as TOML to edit");
    sub->add_option("--save-volume", args->save_volume, "Write the drawn volume's extinction (sigma_t per mm, as classified) as OpenVDB");
    sub->add_option("--grid", args->grid, "OpenVDB input: the grid to read (default: density, else the first float grid)");
    sub->add_option("-o,--output", args->output, "Output image: .png/.tif/.jpg (display-referred) or .exr (linear + AOVs)")
        ->capture_default_str()
        ->each([args](const std::string&) { args->output_given = true; });
    sub->add_option("--resume", args->resume,
                    "Path tracer: continue the render saved in this EXR (interrupted, checkpointed or finished) to the "
                    "budget given; the result equals one run to the same samples. Without -o it continues into that file")
        ->check(CLI::ExistingFile);
    sub->add_option("--checkpoint", args->checkpoint_seconds,
                    "Path tracer: save the image and its resume state (OUT.partial.exr) after a pass once this many "
                    "seconds have passed since the last save")
        ->check(CLI::PositiveNumber);
    sub->add_option("--width", args->width, "Image width in pixels (film.width)")->check(CLI::Range(1, 32768));
    sub->add_option("--height", args->height, "Image height in pixels (film.height)")->check(CLI::Range(1, 32768));
    sub->add_option("--spp", args->spp, "Samples per pixel (film.spp)")->check(CLI::Range(1, 65536));
    sub->add_option("--time", args->time_budget,
                    "Path tracer: stop after the pass that reaches this many seconds (whole passes)")
        ->check(CLI::PositiveNumber);
    sub->add_option("--noise", args->noise_target,
                    "Path tracer: stop once the estimated relative RMSE of the image is at or below this (e.g. 0.02)")
        ->check(CLI::Range(1e-6, 1.0));
    sub->add_flag("--adaptive", args->adaptive,
                  "Path tracer, with --noise: each pixel stops once its 3x3 neighbourhood meets the target");
    sub->add_option("--min-spp", args->min_spp, "With --adaptive: samples every pixel takes before it may stop")
        ->check(CLI::Range(8, 65536))->capture_default_str();
    sub->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 4096));
    sub->add_option("--set", args->sets, "Override a scene key, e.g. --set film.width=1024 --set volume.step=0.25");
    sub->add_option("--display", args->display, "OpenColorIO display for .png/.tif/.jpg")->capture_default_str();
    sub->add_option("--view", args->view, "OpenColorIO view of that display")->capture_default_str();
    add_dicom_options(sub, args->dicom);
    sub->add_option("--max-memory", args->max_memory_gib, "Refuse volumes larger than this many GiB")
        ->check(CLI::PositiveNumber)->capture_default_str();
    sub->add_flag("--stats", args->stats, "Print the time of each phase, rays, samples and peak memory");
    sub->add_flag("--json", global.json, "Print the statistics as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No progress output");
    return Command{sub, [args, &global] { return run_render(*args, global); }};
}

}  // namespace voxray::app
