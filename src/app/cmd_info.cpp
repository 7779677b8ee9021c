// voxray info FILE: what a volume file holds -- format, grid, index<->world geometry, space,
// value statistics and memory -- as text or JSON. Raw files need their layout on the command
// line. Meshes go to info_mesh(), a hook the mesh-diagnostics work replaces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "voxray/analysis/compare/space_hints.h"
#include "voxray/app/commands.h"
#include "dicom_options.h"
#include "option_values.h"
#include "voxray/core/error.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/volume/io/dicom.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

// Mesh files (.stl .obj .ply .3mf, also gzipped): format and every diagnostic. A readable mesh
// with defects exits 0 -- the diagnostics are the answer; an unreadable file throws (exit 1).
int info_mesh(const std::string& path, double weld_tolerance_mm, const GlobalOptions& global) {
    const MeshFile file = read_mesh(path);
    const MeshDiagnostics d = diagnose_mesh(file.mesh, float(weld_tolerance_mm));
    const Bounds3f& b = d.bounds;
    const bool has_bounds = !b.empty();
    nlohmann::json j;
    j["file"] = path;
    j["format"] = mesh_format_name(file.format);
    j["triangles"] = d.triangles;
    j["input_vertices"] = d.input_vertices;
    j["welded_vertices"] = d.welded_vertices;
    j["unused_vertices"] = d.unused_vertices;
    j["non_finite_vertices"] = d.non_finite_vertices;
    j["weld_tolerance_mm"] = d.weld_tolerance_mm;
    j["weld_tolerance_default"] = d.weld_tolerance_default;
    j["bounds_mm"] = has_bounds ? nlohmann::json{{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}} : nlohmann::json();
    j["index_degenerate_triangles"] = d.index_degenerate_triangles;
    j["zero_area_triangles"] = d.zero_area_triangles;
    j["zero_area_rule"] = "area <= 0.5 x longest edge x weld tolerance";
    j["duplicate_triangles"] = d.duplicate_triangles;
    j["edges"] = d.edges;
    j["boundary_edges"] = d.boundary_edges;
    j["holes"] = d.holes;
    j["non_manifold_edges"] = d.non_manifold_edges;
    j["misoriented_edges"] = d.misoriented_edges;
    j["components"] = d.components;
    j["closed"] = d.closed;
    j["signed_volume_mm3"] = d.signed_volume_mm3;
    j["volume_meaningful"] = d.closed && d.misoriented_edges == 0;
    j["area_mm2"] = d.area_mm2;
    j["bytes"] = file.mesh.size_bytes();
    j["problems"] = d.problems;
    j["warnings"] = file.warnings;
    std::vector<std::string> hints;
    for (const SpaceHint& h : mesh_size_hints(b)) hints.push_back(h.message);
    j["hints"] = hints;
    if (global.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("file:        %s\n", path.c_str());
    std::printf("format:      %s\n", mesh_format_name(file.format));
    std::printf("triangles:   %zu\n", d.triangles);
    std::printf("vertices:    %zu in the file (bit-identical points merged), %zu after welding at %.3g mm%s\n",
                d.input_vertices, d.welded_vertices, double(d.weld_tolerance_mm),
                d.weld_tolerance_default ? " (default: 1e-5 x bounding-box diagonal)" : "");
    if (d.unused_vertices) std::printf("unused:      %zu vertices no triangle uses\n", d.unused_vertices);
    if (has_bounds)
        std::printf("bounds:      (%.6g, %.6g, %.6g) .. (%.6g, %.6g, %.6g) mm\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z);
    std::printf("degenerate:  %zu with two corners welded together, %zu zero-area (area <= 0.5 x longest edge x %.3g mm)\n",
                d.index_degenerate_triangles, d.zero_area_triangles, double(d.weld_tolerance_mm));
    std::printf("duplicates:  %zu triangles\n", d.duplicate_triangles);
    std::printf("edges:       %zu: %zu boundary (%zu holes), %zu non-manifold, %zu misoriented\n", d.edges,
                d.boundary_edges, d.holes, d.non_manifold_edges, d.misoriented_edges);
    std::printf("components:  %zu\n", d.components);
    std::printf("closed:      %s\n", d.closed ? "yes" : "no");
    std::printf("volume:      %.9g mm^3%s\n", d.signed_volume_mm3,
                d.closed && d.misoriented_edges == 0 ? "" : " (not meaningful: the mesh is not a closed, consistently oriented surface)");
    std::printf("area:        %.9g mm^2\n", d.area_mm2);
    std::printf("memory:      %.2f MiB\n", double(file.mesh.size_bytes()) / (1024.0 * 1024.0));
    for (const std::string& w : file.warnings) std::printf("warning:     %s\n", w.c_str());
    for (const std::string& h : hints) std::printf("hint:        %s\n", h.c_str());
    if (d.problems.empty())
        std::printf("problems:    none\n");
    else
        for (const std::string& p : d.problems) std::printf("problem:     %s\n", p.c_str());
    return 0;
}

namespace {

struct InfoArgs {
    std::string file;
    std::string dims, type, spacing = "1", origin = "0";
    bool big_endian = false;
    uint64_t header_bytes = 0;
    double max_memory_gib = 16.0;
    double weld_tolerance_mm = 0;  // meshes: 0 = 1e-5 x bounding-box diagonal
    DicomArgs dicom;
    std::string grid;              // OpenVDB: the grid to describe
};


const char* format_name(VolumeFormat f) {
    switch (f) {
        case VolumeFormat::raw: return "raw";
        case VolumeFormat::nrrd: return "NRRD";
        case VolumeFormat::metaimage: return "MetaImage";
        case VolumeFormat::nifti: return "NIfTI-1";
        case VolumeFormat::tiff: return "TIFF stack";
        case VolumeFormat::dicom: return "DICOM";
        case VolumeFormat::vdb: return "OpenVDB";
    }
    return "?";
}

// Value statistics from one pass: a 16-bin histogram for display and a fine one (65536 bins over
// [min, max]) for percentiles -- exact for integer volumes whose range is under 65536 values.
struct Stats {
    std::vector<uint64_t> coarse = std::vector<uint64_t>(16);
    double p01 = 0, p50 = 0, p99 = 0;
    uint64_t counted = 0;
};

Stats compute_stats(const Volume& v) {
    Stats s;
    const double lo = v.min_value(), hi = v.max_value();
    const bool integral = v.type() != VoxelType::f32;
    const size_t nfine = integral && hi - lo < 65536 ? size_t(hi - lo) + 1 : 65536;
    const double fine_w = integral && nfine == size_t(hi - lo) + 1 ? 1.0 : std::max((hi - lo) / double(nfine), 1e-300);
    std::vector<uint64_t> fine(nfine);
    visit_voxel_type(v.type(), [&](auto t) {
        using T = decltype(t);
        const T* p = v.data<T>();
        for (uint64_t i = 0, n = v.voxel_count(); i < n; ++i) {
            double x = double(p[i]);
            if (std::isnan(x)) continue;
            size_t f = std::min(nfine - 1, size_t((x - lo) / fine_w));
            ++fine[f];
            size_t c = hi > lo ? std::min<size_t>(15, size_t((x - lo) / (hi - lo) * 16.0)) : 0;
            ++s.coarse[c];
            ++s.counted;
        }
    });
    auto pct = [&](double q) {
        uint64_t target = uint64_t(std::ceil(q * double(s.counted)));
        uint64_t acc = 0;
        for (size_t b = 0; b < nfine; ++b) {
            acc += fine[b];
            if (acc >= std::max<uint64_t>(target, 1)) return integral && fine_w == 1.0 ? lo + double(b) : lo + (b + 0.5) * fine_w;
        }
        return hi;
    };
    s.p01 = pct(0.01), s.p50 = pct(0.50), s.p99 = pct(0.99);
    return s;
}

nlohmann::json describe(const Volume& v, const std::string& path, VolumeFormat format, const Stats& s) {
    const GridGeometry& g = v.geometry();
    nlohmann::json j;
    j["file"] = path;
    j["format"] = format_name(format);
    j["dims"] = {g.dims.x, g.dims.y, g.dims.z};
    j["voxels"] = v.voxel_count();
    j["type"] = voxel_type_name(v.type());
    j["spacing_mm"] = {g.spacing.x, g.spacing.y, g.spacing.z};
    j["origin_mm"] = {g.origin.x, g.origin.y, g.origin.z};
    j["direction_columns"] = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) j["direction_columns"].push_back({g.direction[c].x, g.direction[c].y, g.direction[c].z});
    j["space"] = v.space;
    Bounds3f b = g.world_bounds();
    j["world_bounds_mm"] = {{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
    j["min"] = v.min_value();
    if (!v.value_unit.empty()) j["value_unit"] = v.value_unit;
    j["max"] = v.max_value();
    j["nan_count"] = v.nan_count();
    j["percentiles"] = {{"p1", s.p01}, {"p50", s.p50}, {"p99", s.p99}};
    j["histogram16"] = s.coarse;
    j["value_slope"] = v.value_slope;
    j["value_intercept"] = v.value_intercept;
    j["bytes"] = v.size_bytes();
    j["metadata"] = v.metadata;
    return j;
}

void print_text(const nlohmann::json& j, const Volume& v, const Stats& s) {
    const GridGeometry& g = v.geometry();
    std::printf("file:        %s\n", j["file"].get<std::string>().c_str());
    std::printf("format:      %s\n", j["format"].get<std::string>().c_str());
    std::printf("dimensions:  %d x %d x %d (%llu voxels)\n", g.dims.x, g.dims.y, g.dims.z,
                (unsigned long long)v.voxel_count());
    std::printf("voxel type:  %s\n", voxel_type_name(v.type()));
    std::printf("spacing:     %.9g %.9g %.9g mm\n", g.spacing.x, g.spacing.y, g.spacing.z);
    std::printf("origin:      %.9g %.9g %.9g mm (centre of voxel 0,0,0)\n", g.origin.x, g.origin.y, g.origin.z);
    std::printf("direction:   columns are the i, j, k axes in world\n");
    for (int r = 0; r < 3; ++r)
        std::printf("             [ %9.6f %9.6f %9.6f ]\n", g.direction[0][r], g.direction[1][r], g.direction[2][r]);
    std::printf("space:       %s\n", v.space.empty() ? "(not given)" : v.space.c_str());
    Bounds3f b = g.world_bounds();
    std::printf("world box:   (%.6g, %.6g, %.6g) .. (%.6g, %.6g, %.6g) mm\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z);
    std::printf("value range: %.9g .. %.9g%s\n", v.min_value(), v.max_value(),
                v.value_unit.empty() ? "" : (" " + v.value_unit).c_str());
    std::printf("NaN voxels:  %llu\n", (unsigned long long)v.nan_count());
    if (v.value_slope != 1.0 || v.value_intercept != 0.0)
        std::printf("value scale: physical = %.9g * stored + %.9g (voxels kept as stored)\n", v.value_slope, v.value_intercept);
    std::printf("percentiles: p1 %.6g  p50 %.6g  p99 %.6g\n", s.p01, s.p50, s.p99);
    std::printf("histogram:   16 bins over the value range\n");
    const uint64_t peak = std::max<uint64_t>(1, *std::max_element(s.coarse.begin(), s.coarse.end()));
    const double lo = v.min_value(), w = (v.max_value() - lo) / 16.0;
    for (size_t i = 0; i < 16; ++i) {
        int bar = int(std::lround(40.0 * double(s.coarse[i]) / double(peak)));
        std::printf("  %12.6g .. %-12.6g %6.2f%% %s\n", lo + w * double(i), lo + w * double(i + 1),
                    s.counted ? 100.0 * double(s.coarse[i]) / double(s.counted) : 0.0, std::string(size_t(bar), '#').c_str());
    }
    std::printf("memory:      %.2f MiB\n", double(v.size_bytes()) / (1024.0 * 1024.0));
    for (const auto& [k, val] : v.metadata) std::printf("%-12s %s\n", (k + ":").c_str(), val.c_str());
}

bool is_mesh(const std::string& path) {
    std::string p = path;
    std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* ext : {".stl", ".obj", ".ply", ".3mf", ".stl.gz", ".obj.gz", ".ply.gz", ".3mf.gz"}) {
        std::string e(ext);
        if (p.size() >= e.size() && p.compare(p.size() - e.size(), e.size(), e) == 0) return true;
    }
    return false;
}

int run_info(const InfoArgs& args, const GlobalOptions& global) {
    if (is_mesh(args.file)) return info_mesh(args.file, args.weld_tolerance_mm, global);
    VolumeReadOptions options;
    options.memory_cap_bytes = uint64_t(args.max_memory_gib * double(1ull << 30));
    options.grid = args.grid;
    if (!args.dims.empty() || !args.type.empty()) {
        if (args.dims.empty() || args.type.empty()) throw Error("raw volumes need both --dims and --type");
        RawLayout l;
        l.dims = parse_triple<int>(args.dims, "--dims");
        auto t = parse_voxel_type(args.type);
        if (!t) throw Error("--type: unknown voxel type '" + args.type + "' (u8, i8, u16, i16, u32, i32, f32)");
        l.type = *t;
        l.spacing = parse_triple<double>(args.spacing, "--spacing");
        l.origin = parse_triple<double>(args.origin, "--origin");
        l.big_endian = args.big_endian;
        l.header_bytes = args.header_bytes;
        options.raw = l;
    }
    apply_dicom_options(args.dicom, options, global.quiet || global.json);
    const VolumeFormat format = detect_volume_format(args.file, options);
    // DICOM: every series the folder holds first, then the chosen one as a volume.
    nlohmann::json series = nlohmann::json::array();
    if (format == VolumeFormat::dicom) {
        for (const DicomSeriesInfo& d : list_dicom_series(args.file))
            series.push_back({{"number", d.number}, {"uid", d.uid}, {"description", d.description},
                              {"modality", d.modality}, {"columns", d.columns}, {"rows", d.rows},
                              {"slices", d.slices}, {"files", d.files.size()}});
        if (!global.json) {
            std::printf("DICOM series in %s:\n", args.file.c_str());
            for (const auto& d : series)
                std::printf("  %d: %s  %-4s %d x %d x %d slices (%zu files)  '%s'\n", d["number"].get<int>(),
                            d["uid"].get<std::string>().c_str(), d["modality"].get<std::string>().c_str(),
                            d["columns"].get<int>(), d["rows"].get<int>(), d["slices"].get<int>(),
                            d["files"].get<size_t>(), d["description"].get<std::string>().c_str());
            std::printf("\n");
        }
    }
    const Volume v = read_volume(args.file, options);
    const Stats s = compute_stats(v);
    nlohmann::json j = describe(v, args.file, format, s);
    if (format == VolumeFormat::dicom) j["dicom_series"] = series;
    if (global.json)
        std::cout << j.dump(2) << "\n";
    else
        print_text(j, v, s);
    return 0;
}

}  // namespace

Command add_info_command(CLI::App& root, GlobalOptions& global) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* sub = root.add_subcommand("info", "Describe a volume file: grid, geometry, space, value statistics");
    sub->add_option("file", args->file, "Volume (.nrrd .nhdr .mha .mhd .nii .nii.gz .tif .vdb .dcm, a DICOM folder or DICOMDIR, raw) or mesh")->required();
    sub->add_option("--grid", args->grid, "OpenVDB: the grid to read, by name (default: density, else the first float grid)");
    sub->add_option("--dims", args->dims, "Raw only: samples per axis, X,Y,Z");
    sub->add_option("--type", args->type, "Raw only: voxel type u8, i8, u16, i16, u32, i32, f32");
    sub->add_option("--spacing", args->spacing, "Raw/TIFF: spacing in mm, S or SX,SY,SZ")->capture_default_str();
    sub->add_option("--origin", args->origin, "Raw/TIFF: world position of voxel 0,0,0 in mm")->capture_default_str();
    sub->add_flag("--big-endian", args->big_endian, "Raw only: voxels are big-endian");
    sub->add_option("--header-bytes", args->header_bytes, "Raw only: bytes to skip before the first voxel");
    sub->add_option("--max-memory", args->max_memory_gib, "Refuse volumes larger than this many GiB")
        ->check(CLI::PositiveNumber)->capture_default_str();
    add_dicom_options(sub, args->dicom);
    sub->add_option("--weld-tolerance", args->weld_tolerance_mm,
                    "Meshes: weld points closer than this many mm (default 1e-5 x bounding-box diagonal)")
        ->check(CLI::NonNegativeNumber);
    sub->add_flag("--json", global.json, "Print the description as JSON on stdout");
    return Command{sub, [args, &global] { return run_info(*args, global); }};
}

}  // namespace voxray::app
