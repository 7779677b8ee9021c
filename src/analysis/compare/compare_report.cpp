// The compare report folder (compare_report.h): figures as JSON and CSV, the mesh with its
// deviation as PLY, renders of the deviation through the hybrid integrator, and the HTML page.
#include "voxray/analysis/compare/compare_report.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include "voxray/report/number_text.h"
#include "voxray/core/seconds_since.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/integrator/render.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/report/embed.h"
#include "voxray/report/view_renders.h"
#include "voxray/report/html_report.h"
#include "voxray/report/svg_charts.h"
#include "voxray/scene/render_scene.h"
#include "voxray/shading/colormap.h"

namespace voxray {

namespace {

using report::fmt;
using report::mm;
using report::percent;

namespace fs = std::filesystem;


// The colour map's symmetric range: wide enough for the bulk of the deviations (1st..99th
// percentile) and never narrower than twice the tolerance, so the band is visible.
double color_range(const CompareResult& r, double tolerance) {
    const DeviationStats& s = r.mesh_stats;
    double a = std::max(std::abs(s.p1), std::abs(s.p99));
    if (!std::isfinite(a)) a = 0;
    return std::max(a, 2.0 * tolerance);
}

ColorByDesc deviation_colors(const CompareResult& r, double tolerance) {
    ColorByDesc c;
    c.scalar = "deviation";
    const double range = color_range(r, tolerance);
    c.lo = float(-range), c.hi = float(range);
    c.band = float(tolerance);
    return c;
}

std::string css_rgb(const Vec3f& srgb) {
    char s[48];
    std::snprintf(s, sizeof s, "rgb(%d,%d,%d)", int(std::lround(255 * std::clamp(srgb.r, 0.f, 1.f))),
                  int(std::lround(255 * std::clamp(srgb.g, 0.f, 1.f))), int(std::lround(255 * std::clamp(srgb.b, 0.f, 1.f))));
    return s;
}
const char* kBandCss = "rgb(97,194,117)";  // the band colour (0.12, 0.55, 0.18) linear, in sRGB

nlohmann::json stats_json(const DeviationStats& s, double diagonal) {
    auto rel = [&](double v) { return std::isfinite(v) && diagonal > 0 ? nlohmann::json(v / diagonal) : nlohmann::json(); };
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    return {{"samples", s.samples},
            {"with_data", s.with_data},
            {"no_data", {{"outside_volume", s.outside_volume}, {"no_surface_in_range", s.no_surface}, {"area_mm2", s.no_data_area_mm2}}},
            {"area_mm2", s.area_mm2},
            {"min_mm", num(s.min)},
            {"max_mm", num(s.max)},
            {"mean_mm", num(s.mean)},
            {"mean_standard_error_mm", num(s.mean_standard_error)},
            {"mean_abs_mm", num(s.mean_abs)},
            {"rms_mm", num(s.rms)},
            {"stddev_mm", num(s.stddev)},
            {"percentiles_mm", {{"p1", num(s.p1)}, {"p5", num(s.p5)}, {"p50", num(s.p50)}, {"p95", num(s.p95)}, {"p99", num(s.p99)}}},
            {"hausdorff_mm", s.hausdorff},
            {"relative_to_bbox_diagonal",
             {{"mean_abs", rel(s.mean_abs)}, {"rms", rel(s.rms)}, {"hausdorff", rel(s.hausdorff)}}},
            {"within_tolerance", s.within_tolerance}};
}

std::vector<std::vector<std::string>> stats_rows(const DeviationStats& a, const DeviationStats& b) {
    auto row = [&](const std::string& name, double x, double y, bool as_mm = true) {
        return std::vector<std::string>{name, as_mm ? mm(x) : fmt(x), as_mm ? mm(y) : fmt(y)};
    };
    return {row("min", a.min, b.min),
            row("max", a.max, b.max),
            row("mean", a.mean, b.mean),
            row("standard error of the mean", a.mean_standard_error, b.mean_standard_error),
            row("mean |d|", a.mean_abs, b.mean_abs),
            row("RMS", a.rms, b.rms),
            row("standard deviation", a.stddev, b.stddev),
            row("1st percentile", a.p1, b.p1),
            row("5th percentile", a.p5, b.p5),
            row("median", a.p50, b.p50),
            row("95th percentile", a.p95, b.p95),
            row("99th percentile", a.p99, b.p99),
            row("Hausdorff (one-sided)", a.hausdorff, b.hausdorff),
            {"within ± tolerance (area)", percent(a.within_tolerance), percent(b.within_tolerance)},
            {"samples (face points + vertices)", std::to_string(a.samples), std::to_string(b.samples)},
            {"no data: outside the volume", std::to_string(a.outside_volume), std::to_string(b.outside_volume)},
            {"no data: no surface in range", std::to_string(a.no_surface), std::to_string(b.no_surface)},
            row("area measured (mm²)", a.area_mm2, b.area_mm2, false)};
}

// The area-weighted histogram of the mesh -> iso-surface deviations.
report::HistogramChart deviation_histogram(const CompareResult& r, const ColorByDesc& colors, double tolerance) {
    report::HistogramChart h;
    const int bins = 41;
    const double range = colors.hi * 1.25;
    for (int i = 0; i <= bins; ++i) h.edges.push_back(-range + 2.0 * range * i / bins);
    h.counts.assign(bins, 0.0);
    for (size_t i = 0; i < r.mesh_samples.size(); ++i) {
        const double d = r.mesh_to_iso[i].distance;
        if (!std::isfinite(d)) continue;
        const int b = std::clamp(int((d + range) / (2.0 * range) * bins), 0, bins - 1);
        h.counts[size_t(b)] += r.mesh_samples[i].weight_mm2;
    }
    for (int i = 0; i < bins; ++i) {
        const double centre = 0.5 * (h.edges[size_t(i)] + h.edges[size_t(i + 1)]);
        h.bin_colours.push_back(std::abs(centre) <= tolerance
                                    ? kBandCss
                                    : css_rgb(color_map_srgb(colors.map, float((centre - colors.lo) / (colors.hi - colors.lo)))));
    }
    h.band = std::make_pair(-tolerance, tolerance);
    h.title = "Signed deviation, mesh → iso-surface (area-weighted)";
    h.x_label = "signed distance (mm): negative = missing material, positive = excess";
    h.y_label = "area (mm²)";
    return h;
}

report::ColourLegend deviation_legend(const ColorByDesc& c, double tolerance) {
    report::ColourLegend l;
    for (int i = 0; i <= 8; ++i) {
        const double u = i / 8.0;
        l.stops.emplace_back(c.lo + u * (c.hi - c.lo), css_rgb(color_map_srgb(c.map, float(u))));
    }
    l.units = "mm";
    l.band = std::make_pair(-tolerance, tolerance);
    l.band_colour = kBandCss;
    return l;
}

// Settings of the report renders: a headlight and fill so every view is lit from the camera.
std::string render_scene_text(int w, int h, const Vec3d& view_dir, const Vec3d& up, const report::ReportRender& r) {
    std::ostringstream s;
    s << "[film]\nwidth = " << w << "\nheight = " << h << "\nspp = " << report::report_spp(r, 4) << "\n"
      << "[camera]\nfov = 30\nview_dir = [" << view_dir.x << ", " << view_dir.y << ", " << view_dir.z << "]\nup = [" << up.x
      << ", " << up.y << ", " << up.z << "]\n"
      << report::report_render_and_lights(r, false, 0.75f, 0.25f, 0.45f);
    return s.str();
}

MeshDesc deviation_mesh(const CompareResult& r, const ColorByDesc& colors) {
    MeshDesc m;
    m.name = "mesh";
    m.file = "<compare mesh>";
    m.mesh = std::make_shared<TriangleMesh>(r.mesh);
    m.vertex_scalar = std::make_shared<std::vector<float>>(r.vertex_deviation);
    m.color_by = colors;
    m.material.specular = 0.15f;
    m.material.shininess = 30.f;
    return m;
}



// Appends a number in the shortest form that reads back exactly (std::to_chars): fast for the
// millions of rows a CT compare has, and exact.
template <class T>
void put(std::string& line, T v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, res.ptr);
}

// The rows of one direction that go into samples.csv.gz: all up to max_rows, else an even
// subsample (every k-th), so the file stays bounded on a CT with millions of samples.
size_t samples_stride(size_t n, size_t max_rows) { return max_rows == 0 || n <= max_rows ? 1 : (n + max_rows - 1) / max_rows; }

void write_samples_csv(const CompareResult& r, const std::string& path, size_t max_rows) {
    write_atomically(path, [&](const std::string& temp) {
        gzFile f = gzopen(temp.c_str(), "wb6");
        if (!f) throw Error("cannot write " + temp);
        bool ok = true;
        auto put_text = [&](const std::string& text) {
            if (!text.empty() && gzwrite(f, text.data(), unsigned(text.size())) != int(text.size())) ok = false;
        };
        put_text("direction,x_mm,y_mm,z_mm,signed_distance_mm,triangle,closest_triangle,area_mm2,no_data\n");
        std::string chunk;
        auto rows = [&](const char* dir, const std::vector<SurfaceSample>& s, const std::vector<SampleDeviation>& d) {
            const size_t stride = samples_stride(s.size(), max_rows);
            for (size_t i = 0; i < s.size(); i += stride) {
                const SampleDeviation& x = d[i];
                chunk += dir;
                for (int a = 0; a < 3; ++a) chunk += ',', put(chunk, float(s[i].point[a]));
                chunk += ',';
                if (std::isfinite(x.distance)) put(chunk, x.distance);
                chunk += ',', put(chunk, s[i].triangle);
                chunk += ',', put(chunk, x.closest_triangle);
                chunk += ',', put(chunk, float(s[i].weight_mm2));
                chunk += ',';
                if (x.no_data != NoData::none) chunk += no_data_name(x.no_data);
                chunk += '\n';
                if (chunk.size() > (1 << 20)) put_text(chunk), chunk.clear();
            }
        };
        rows("mesh_to_iso", r.mesh_samples, r.mesh_to_iso);
        rows("iso_to_mesh", r.iso_samples, r.iso_to_mesh);
        put_text(chunk);
        if (gzclose(f) != Z_OK || !ok) throw Error("cannot write " + temp);
    });
}

}  // namespace

std::string compare_json(const CompareResult& r, const CompareReportInputs& in) {
    nlohmann::json j;
    j["volume"] = in.volume_path;
    j["mesh"] = in.mesh_path;
    j["command"] = in.command_line;
    j["verdict"] = r.pass ? "pass" : "fail";
    j["tolerance_mm"] = in.options.tolerance_mm;
    j["pass_fraction"] = in.options.pass_fraction;
    j["iso"] = {{"value", r.iso}, {"how", r.iso_how}};
    j["reconstruction"] = name_of(in.options.sampling.reconstruction);
    j["mesh_units"] = in.mesh_units;
    j["mesh_space"] = in.mesh_space;
    j["samples_per_mm2"] = r.samples_per_mm2;
    j["bbox_diagonal_mm"] = r.bbox_diagonal_mm;
    j["mesh_to_iso"] = stats_json(r.mesh_stats, r.bbox_diagonal_mm);
    j["iso_to_mesh"] = stats_json(r.iso_stats_dev, r.bbox_diagonal_mm);
    j["hausdorff_mm"] = r.hausdorff_mm;
    j["hausdorff_relative_to_bbox_diagonal"] = r.bbox_diagonal_mm > 0 ? r.hausdorff_mm / r.bbox_diagonal_mm : 0.0;
    j["iso_surface"] = {{"triangles", r.iso_stats.triangles}, {"vertices", r.iso_stats.vertices},
                        {"projected_vertices", r.iso_stats.projected}, {"unprojected_vertices", r.iso_stats.unprojected},
                        {"max_residual", r.iso_stats.max_residual}};
    j["mesh_triangles"] = r.mesh.triangles.size();
    if (r.overlap)
        j["overlap"] = {{"dice", r.overlap->dice},           {"jaccard", r.overlap->jaccard},
                        {"mesh_mm3", r.overlap->mesh_mm3},   {"volume_mm3", r.overlap->volume_mm3},
                        {"excess_mm3", r.overlap->excess_mm3}, {"missing_mm3", r.overlap->missing_mm3}};
    nlohmann::json regions = nlohmann::json::array();
    for (const DeviationRegion& g : r.regions)
        regions.push_back({{"kind", g.excess ? "excess" : "missing"},
                           {"area_mm2", g.area_mm2},
                           {"centre_mm", {g.centre.x, g.centre.y, g.centre.z}},
                           {"extreme_mm", g.extreme_mm},
                           {"extreme_at_mm", {g.extreme_at.x, g.extreme_at.y, g.extreme_at.z}},
                           {"triangles", g.triangles}});
    j["worst_regions"] = regions;
    j["material"] = {{"side", material_side_name(r.polarity.material_below)}, {"detected", r.polarity.detected},
                     {"how", r.polarity.how}, {"votes_above", r.polarity.votes_above}, {"votes_below", r.polarity.votes_below}};
    j["alignment"] = {{"applied", !r.alignment_text.empty()}, {"text", r.alignment_text}};
    if (r.registration.applied)
        j["alignment"]["registration"] = {{"ok", r.registration.ok},
                                          {"failure", r.registration.failure},
                                          {"scale", r.registration.scale},
                                          {"scale_sigma", r.registration.scale_sigma},
                                          {"matched_fraction", r.registration.matched_fraction},
                                          {"matched_within_mm", r.registration.matched_mm},
                                          {"residual_rms_mm", r.registration.rms_mm}};
    nlohmann::json m = nlohmann::json::array();
    for (int row = 0; row < 4; ++row) m.push_back({r.alignment[0][row], r.alignment[1][row], r.alignment[2][row], r.alignment[3][row]});
    j["alignment"]["matrix"] = m;
    j["notes"] = r.notes;
    j["seconds"] = {{"iso_surface", r.seconds.iso}, {"sampling", r.seconds.sampling}, {"mesh_to_iso", r.seconds.mesh_to_iso},
                    {"iso_to_mesh", r.seconds.iso_to_mesh}, {"overlap", r.seconds.overlap}, {"regions", r.seconds.regions},
                    {"alignment", r.seconds.align}};
    return j.dump(2);
}

CompareReportFiles write_compare_report(const CompareResult& r, Volume&& volume, const CompareReportInputs& in,
                                        const std::string& dir) {
    CompareReportFiles files;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create the report folder: " + ec.message());
    const double tol = in.options.tolerance_mm;
    const ColorByDesc colors = deviation_colors(r, tol);
    auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
    auto t0 = std::chrono::steady_clock::now();

    // Renders: the mesh coloured by deviation from three views, then over the volume.
    struct View {
        const char* file;
        const char* caption;
        Vec3d dir, up;
    };
    const View views[] = {{"deviation_front.png", "front (looking along +y)", {0, 1, 0}, {0, 0, 1}},
                          {"deviation_side.png", "side (looking along −x)", {-1, 0, 0}, {0, 0, 1}},
                          {"deviation_top.png", "top (looking along −z)", {0, 0, -1}, {0, 1, 0}},
                          {"deviation_oblique.png", "oblique", {-0.6, 0.8, -0.45}, {0, 0, 1}}};
    Progress progress("report", 9, "files", in.quiet);  // four views, the hybrid, four files
    const MeshDesc mesh = deviation_mesh(r, colors);      // one copy of the mesh for every render
    std::vector<report::ReportImage> view_images;
    auto renders = std::make_unique<report::ViewRenders>(std::vector<MeshDesc>{mesh});
    for (const View& v : views) {
        const Film film =
            renders->render(parse_scene(render_scene_text(in.render_width, in.render_height, v.dir, v.up, in.render), "<compare report>"));
        view_images.push_back({report::write_png(film, path(v.file)), std::string("mesh coloured by signed deviation, ") + v.caption, v.caption});
        files.written.push_back(path(v.file));
        progress.advance();
    }
    renders.reset();  // its BVH goes before the hybrid scene builds its own
    // The mesh over the semi-transparent volume, framed on the mesh.
    report::ReportImage hybrid_image;
    {
        const double lo = volume.min_value(), hi = volume.max_value(), iso = r.iso;
        const double w = 0.15 * (hi - lo);
        std::ostringstream s;
        s << render_scene_text(in.render_width * 4 / 3, in.render_height * 4 / 3, {-0.6, 0.8, -0.45}, {0, 0, 1}, in.render)
          << "[[volume]]\nname = \"scan\"\nfile = \"<memory>\"\nstep = 0.5\n";
        // The points must increase strictly: one that would not (an iso value within w of an
        // end of the range) is left out, and the ramp starts at the range's end instead.
        std::vector<std::pair<double, double>> points;  // (value, alpha)
        auto add = [&](double value, double alpha) {
            if (points.empty() || value > points.back().first) points.emplace_back(value, alpha);
        };
        if (r.polarity.material_below) {  // the material is the low side: the ramp runs down
            add(std::min(lo, iso - 1e-6 * (hi - lo)), 0.12);
            add(iso, 0.06);
            add(std::min(hi, iso + w), 0);
            add(std::max(hi, std::min(hi, iso + w) + 1e-6 * (hi - lo)), 0);
        } else {
            add(lo, 0);
            add(std::max(lo, iso - w), 0);
            add(iso, 0.06);
            add(std::max(iso + 1e-6 * (hi - lo), hi), 0.12);
        }
        s << "[volume.opacity]\npoints = [";
        for (size_t i = 0; i < points.size(); ++i)
            s << (i ? ", " : "") << "{ value = " << points[i].first << ", alpha = " << points[i].second << " }";
        s << "]\n";
        s << "[volume.material]\npoints = [{ value = " << lo << ", color = [0.9, 0.85, 0.75] }, { value = " << hi
          << ", color = [0.9, 0.85, 0.75] }]\n";
        SceneDesc desc = parse_scene(s.str(), "<compare report>");
        desc.meshes.push_back(mesh);
        std::vector<Volume> vols;
        vols.push_back(std::move(volume));
        const Film film = report::render_film(build_scene(desc, std::move(vols)));
        hybrid_image = {report::write_png(film, path("hybrid.png")), "the mesh coloured by deviation inside the semi-transparent scan",
                        "mesh over the semi-transparent volume (oblique view)"};
        files.written.push_back(path("hybrid.png"));
        progress.advance();
    }
    files.render_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();

    const std::string json = compare_json(r, in);
    write_text_atomically(path("report.json"), json + "\n");
    files.written.push_back(path("report.json"));
    progress.advance();
    if (in.samples_csv) {
        write_samples_csv(r, path("samples.csv.gz"), in.samples_csv_max_rows);
        files.written.push_back(path("samples.csv.gz"));
    }
    progress.advance();
    write_mesh(r.mesh, path("deviation.ply"), {VertexScalar{"deviation", r.vertex_deviation}});
    files.written.push_back(path("deviation.ply"));
    progress.advance();

    // The page.
    report::HtmlReport page("voxray compare: " + fs::path(in.mesh_path).filename().string() + " against " +
                            fs::path(in.volume_path).filename().string());
    std::ostringstream verdict;
    verdict << percent(r.mesh_stats.within_tolerance) << " of the mesh and "
            << percent(r.iso_stats_dev.within_tolerance) << " of the scan's surface lie within ±" << mm(tol)
            << " (required: " << percent(in.options.pass_fraction) << " in both directions); symmetric Hausdorff "
            << mm(r.hausdorff_mm) << ".";
    page.verdict(r.pass, verdict.str());
    page.heading("What was compared");
    page.table({"", ""},
               {{"volume", in.volume_path},
                {"mesh", in.mesh_path + " (" + std::to_string(r.mesh.triangles.size()) + " triangles, units " + in.mesh_units +
                             ", space " + in.mesh_space + ")"},
                {"iso value", fmt(r.iso, 6) + " — " + r.iso_how},
                {"material", std::string(r.polarity.material_below ? "below" : "above") + " the iso value — " + r.polarity.how},
                {"reference surface", std::string("iso-surface of the ") + name_of(in.options.sampling.reconstruction) +
                                          " reconstruction, " + std::to_string(r.iso_stats.triangles) +
                                          " triangles, vertices projected onto the field (|value − iso| ≤ " +
                                          fmt(r.iso_stats.max_residual, 2) + " after projection)"},
                {"sampling", fmt(r.samples_per_mm2) + " points per mm² (at least one per triangle), uniform in area, on both "
                             "surfaces: the statistics; plus every vertex: the extremes and the deviation map"},
                {"alignment", r.alignment_text.empty() ? "none" : r.alignment_text},
                {"registration", !r.registration.applied ? "none"
                                 : r.registration.ok    ? "a fit: " + percent(r.registration.matched_fraction) +
                                                              " of the mesh matched within " + mm(r.registration.matched_mm)
                                                        : "FAILED: " + r.registration.failure},
                {"command", in.command_line}});
    page.heading("Statistics");
    page.table({"", "mesh → iso-surface", "iso-surface → mesh"}, stats_rows(r.mesh_stats, r.iso_stats_dev),
               "Area-weighted. Sign: positive where the mesh lies outside the material (excess), negative inside "
               "(missing), from the field value. Bounding-box diagonal " + mm(r.bbox_diagonal_mm) + ": Hausdorff is " +
                   percent(r.bbox_diagonal_mm > 0 ? r.hausdorff_mm / r.bbox_diagonal_mm : 0) + " of it.");
    if (r.overlap)
        page.table({"volume overlap", ""},
                   {{"Dice", fmt(r.overlap->dice, 5)},
                    {"Jaccard", fmt(r.overlap->jaccard, 5)},
                    {"inside the mesh", fmt(r.overlap->mesh_mm3, 6) + " mm³"},
                    {"above the iso value", fmt(r.overlap->volume_mm3, 6) + " mm³"},
                    {"excess (mesh only)", fmt(r.overlap->excess_mm3, 6) + " mm³"},
                    {"missing (scan only)", fmt(r.overlap->missing_mm3, 6) + " mm³"}},
                   "The mesh voxelized on the scan's own grid (majority vote of ray parity) against the voxels above the iso value.");
    page.heading("Deviation");
    page.svg(report::svg_histogram(deviation_histogram(r, colors, tol)),
             "Green: within ±" + mm(tol) + ". The outermost bins also hold what lies beyond them.");
    page.svg(report::svg_colour_legend(deviation_legend(colors, tol)),
             "Colour map of the renders (cool-warm; grey where there is no data).");
    page.images_row(view_images, "The mesh coloured by its signed deviation from the scan's iso-surface.");
    page.image(hybrid_image);
    page.heading("Worst regions");
    std::vector<std::vector<std::string>> rows;
    for (size_t i = 0; i < r.regions.size(); ++i) {
        const DeviationRegion& g = r.regions[i];
        rows.push_back({std::to_string(i + 1), g.excess ? "excess" : "missing", fmt(g.area_mm2, 4),
                        "(" + fmt(g.centre.x, 5) + ", " + fmt(g.centre.y, 5) + ", " + fmt(g.centre.z, 5) + ")",
                        mm(g.extreme_mm), std::to_string(g.triangles)});
    }
    if (rows.empty()) page.paragraph("No region of the mesh lies beyond the tolerance.");
    else
        page.table({"#", "kind", "area (mm²)", "centre (mm)", "extreme", "triangles"}, rows,
                   "Connected patches whose mean deviation is beyond ±" + mm(tol) + ", largest first.");
    if (!r.notes.empty()) {
        page.heading("Notes");
        for (const std::string& n : r.notes) page.paragraph(n);
    }
    page.paragraph(std::string("Files: report.json (every figure), ") +
                   (in.samples_csv ? "samples.csv.gz (the samples, gzip-compressed, at most " +
                                         std::to_string(in.samples_csv_max_rows) + " per direction), "
                                   : "") +
                   "deviation.ply (per-vertex signed deviation, for MeshLab, CloudCompare or ParaView), " +
                   (in.save_transform.empty() ? "" : "the alignment in " + in.save_transform + ", ") + "and the renders as PNG.");
    page.write(path("report.html"));
    files.written.push_back(path("report.html"));
    progress.advance();
    progress.finish();
    files.write_seconds = seconds_since(t0);
    return files;
}

}  // namespace voxray
