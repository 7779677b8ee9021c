// voxray make-phantom KIND -o OUT.nrrd: sample an analytic phantom and write it as NRRD, for
// tests, benchmarks and examples that need a volume with a known truth.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "voxray/app/commands.h"
#include "option_values.h"
#include "voxray/core/error.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/phantom/analytic_fields.h"
#include "voxray/volume/phantom/phantom.h"

namespace voxray::app {

namespace {

struct MakePhantomArgs {
    std::string kind;
    std::string output;
    std::string dims = "64";
    std::string type = "u8";
    std::string spacing = "1";
    PhantomSpec spec;  // numeric options land here directly
    bool no_gzip = false;
};


PhantomSpec spec_from(const MakePhantomArgs& args) {
    PhantomSpec spec = args.spec;
    if (!parse_phantom_kind(args.kind, spec.kind)) {
        std::string known;
        for (const auto& n : phantom_kind_names()) known += (known.empty() ? "" : ", ") + n;
        std::string hint = did_you_mean(args.kind, phantom_kind_names());
        throw Error("unknown phantom '" + args.kind + "' (known: " + known + ")" + (hint.empty() ? "" : "; " + hint));
    }
    if (auto t = parse_voxel_type(args.type)) {
        spec.type = *t;
    } else {
        std::vector<std::string> names;
        for (const char* const* n = voxel_type_names(); *n; ++n) names.emplace_back(*n);
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        std::string hint = did_you_mean(args.type, names);
        throw Error("--type: unknown voxel type '" + args.type + "' (known: " + known + ")" +
                    (hint.empty() ? "" : "; " + hint));
    }
    spec.dims = parse_triple<int>(args.dims, "--dims");
    spec.spacing = parse_triple<double>(args.spacing, "--spacing");
    return spec;
}

nlohmann::json describe(const PhantomSpec& spec_in, const Volume& v, const std::string& path, bool gzip, double seconds) {
    const PhantomSpec spec = resolve_phantom_defaults(spec_in);
    const GridGeometry& g = v.geometry();
    nlohmann::json j;
    j["output"] = path;
    j["kind"] = phantom_kind_name(spec.kind);
    j["dims"] = {g.dims.x, g.dims.y, g.dims.z};
    j["type"] = voxel_type_name(v.type());
    j["spacing_mm"] = {g.spacing.x, g.spacing.y, g.spacing.z};
    j["origin_mm"] = {g.origin.x, g.origin.y, g.origin.z};
    j["background"] = spec.background;
    j["material"] = spec.material;
    j["blur_mm"] = spec.blur_mm;
    j["noise"] = spec.noise;
    j["seed"] = spec.seed;
    if (spec.kind == PhantomKind::sphere) j["radius_mm"] = spec.radius_mm;
    if (spec.kind == PhantomKind::torus) j["radius_mm"] = spec.radius_mm, j["minor_radius_mm"] = spec.minor_radius_mm;
    if (spec.kind == PhantomKind::marschner_lobb) j["frequency"] = spec.ml_frequency, j["alpha"] = spec.ml_alpha;
    if (spec.kind == PhantomKind::shepp_logan) j["contrast"] = spec.shepp_logan_original ? "original" : "modified";
    j["min"] = v.min_value();
    j["max"] = v.max_value();
    j["bytes"] = v.size_bytes();
    j["gzip"] = gzip;
    j["seconds"] = seconds;
    return j;
}

int run_make_phantom(const MakePhantomArgs& args, const GlobalOptions& global) {
    const PhantomSpec spec = spec_from(args);
    const auto t0 = std::chrono::steady_clock::now();
    const Volume volume = make_phantom(spec);
    write_nrrd(volume, args.output, !args.no_gzip);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json j = describe(spec, volume, args.output, !args.no_gzip, seconds);
    if (global.json) {
        std::cout << j.dump(2) << "\n";
    } else if (!global.quiet) {
        const Vec3i d = volume.dims();
        std::fprintf(stderr, "voxray: wrote %s (%s, %dx%dx%d %s, values %g..%g, %.2fs)\n", args.output.c_str(),
                     phantom_kind_name(spec.kind), d.x, d.y, d.z, voxel_type_name(volume.type()), volume.min_value(),
                     volume.max_value(), seconds);
    }
    return 0;
}

}  // namespace

Command add_make_phantom_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<MakePhantomArgs>();
    PhantomSpec& s = args->spec;
    CLI::App* sub = root.add_subcommand("make-phantom", "Write an analytic test volume (NRRD) with a known ground truth");
    sub->add_option("kind", args->kind, "sphere | torus | marschner-lobb | shepp-logan")->required();
    sub->add_option("-o,--output", args->output, "Output volume (.nrrd)")->required();
    sub->add_option("--dims", args->dims, "Samples per axis: N or X,Y,Z")->capture_default_str();
    sub->add_option("--type", args->type, "Voxel type: u8, i8, u16, i16, u32, i32, f32")->capture_default_str();
    sub->add_option("--spacing", args->spacing, "Sample spacing in mm: S or SX,SY,SZ")->capture_default_str();
    sub->add_option("--radius", s.radius_mm, "Sphere radius / torus ring radius, mm (0 = fit the grid)")
        ->capture_default_str();
    sub->add_option("--minor-radius", s.minor_radius_mm, "Torus tube radius, mm (0 = fit the grid)")->capture_default_str();
    sub->add_option("--blur", s.blur_mm, "Partial-volume edge width (Gaussian sigma), mm; 0 = hard edge")
        ->capture_default_str();
    sub->add_option("--noise", s.noise, "Std. dev. of additive Gaussian noise, output units")->capture_default_str();
    sub->add_option("--seed", s.seed, "Noise seed (same seed, same volume, any thread count)")->capture_default_str();
    sub->add_option("--background", s.background, "Value outside the object")->capture_default_str();
    sub->add_option("--material", s.material, "Value inside the object (Shepp-Logan: of density 1)")
        ->capture_default_str();
    sub->add_option("--ml-frequency", s.ml_frequency, "Marschner-Lobb f_M")->capture_default_str();
    sub->add_option("--ml-alpha", s.ml_alpha, "Marschner-Lobb alpha")->capture_default_str();
    sub->add_flag("--original-contrast", s.shepp_logan_original, "Shepp-Logan: original instead of modified contrasts");
    sub->add_flag("--no-gzip", args->no_gzip, "Write raw NRRD data instead of gzip");
    sub->add_flag("--json", global.json, "Print what was written as JSON on stdout");
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [args, &global] { return run_make_phantom(*args, global); }};
}

}  // namespace voxray::app
