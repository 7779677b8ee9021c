// The thickness report folder (thickness_report.h): CSV, the surface with its thickness as PLY,
// renders coloured by thickness through the report renderer, and the HTML page; the JSON is
// thickness_json.cpp.
#include "voxray/analysis/thickness/thickness_report.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
using report::point_text;

namespace fs = std::filesystem;


const Vec3f kThinLinear{0.80f, 0.03f, 0.03f};  // thinner than min wall, in the renders
const char* kThinCss = "rgb(231,49,49)";        // the same in sRGB

std::string css_rgb(const Vec3f& srgb) {
    char s[48];
    std::snprintf(s, sizeof s, "rgb(%d,%d,%d)", int(std::lround(255 * std::clamp(srgb.r, 0.f, 1.f))),
                  int(std::lround(255 * std::clamp(srgb.g, 0.f, 1.f))), int(std::lround(255 * std::clamp(srgb.b, 0.f, 1.f))));
    return s;
}

// Viridis from the smaller of min wall and the 1st percentile up to twice the median (at most
// the 99th percentile): the walls get the range, and the few readings across a whole part (a
// plate's rim, a ray along a flat part) saturate instead of washing the map out. With a min
// wall, |t| <= min wall (thickness is never negative) is drawn red through the map's band.
ColorByDesc thickness_colors(const ThicknessResult& r, const ThicknessOptions& o) {
    const ThicknessStats& s = r.chosen_stats(o.method);
    ColorByDesc c;
    c.scalar = "thickness";
    c.map = ColorMapKind::viridis;
    double lo = std::isfinite(s.p1) ? s.p1 : 0.0, hi = std::isfinite(s.p99) ? std::min(s.p99, 2.0 * s.p50) : 1.0;
    if (o.min_wall_mm) lo = std::min(lo, *o.min_wall_mm), hi = std::max(hi, 1.5 * *o.min_wall_mm);
    if (!(hi > lo)) hi = lo + std::max(1e-3, 0.1 * std::abs(lo));
    c.lo = float(lo), c.hi = float(hi);
    if (o.min_wall_mm) {
        c.band = float(*o.min_wall_mm);
        c.band_color = kThinLinear;
    }
    return c;
}

report::HistogramChart thickness_histogram(const ThicknessResult& r, const ThicknessOptions& o, const ColorByDesc& colors) {
    report::HistogramChart h;
    const int bins = 40;
    const double hi = std::max(double(colors.hi) * 1.1, o.min_wall_mm ? 1.2 * *o.min_wall_mm : 0.0);
    for (int i = 0; i <= bins; ++i) h.edges.push_back(hi * i / bins);
    h.counts.assign(bins, 0.0);
    const std::vector<double>& v = r.chosen(o.method);
    for (size_t i = 0; i < r.points.size(); ++i) {
        if (r.points[i].vertex >= 0 || !std::isfinite(v[i])) continue;
        const int b = std::clamp(int(v[i] / hi * bins), 0, bins - 1);
        h.counts[size_t(b)] += r.points[i].weight_mm2;
    }
    for (int i = 0; i < bins; ++i) {
        const double centre = 0.5 * (h.edges[size_t(i)] + h.edges[size_t(i + 1)]);
        const bool thin = o.min_wall_mm && centre < *o.min_wall_mm;
        h.bin_colours.push_back(thin ? kThinCss
                                     : css_rgb(color_map_srgb(colors.map, float((centre - colors.lo) / (colors.hi - colors.lo)))));
    }
    if (o.min_wall_mm) h.band = std::make_pair(0.0, *o.min_wall_mm);
    h.title = std::string("Wall thickness, ") + thickness_method_name(o.method) + " method (area-weighted)";
    h.x_label = "thickness (mm)";
    h.y_label = "area (mm²)";
    return h;
}

report::ColourLegend thickness_legend(const ColorByDesc& c, const ThicknessOptions& o) {
    report::ColourLegend l;
    for (int i = 0; i <= 8; ++i) {
        const double u = i / 8.0;
        l.stops.emplace_back(c.lo + u * (c.hi - c.lo), css_rgb(color_map_srgb(c.map, float(u))));
    }
    l.units = "mm";
    if (o.min_wall_mm && *o.min_wall_mm > c.lo) {
        l.band = std::make_pair(double(c.lo), *o.min_wall_mm);
        l.band_colour = kThinCss;
    }
    return l;
}

std::string render_scene_text(int w, int h, const Vec3d& view_dir, const Vec3d& up, const report::ReportRender& r) {
    std::ostringstream s;
    s << "[film]\nwidth = " << w << "\nheight = " << h << "\nspp = " << report::report_spp(r, 4) << "\n"
      << "[camera]\nfov = 30\nview_dir = [" << view_dir.x << ", " << view_dir.y << ", " << view_dir.z << "]\nup = [" << up.x
      << ", " << up.y << ", " << up.z << "]\n"
      << report::report_render_and_lights(r, false, 0.75f, 0.25f, 0.45f);
    return s.str();
}

template <class T>
void put(std::string& line, T v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, res.ptr);
}

void write_points_csv(const ThicknessResult& r, size_t max_rows, const std::string& path) {
    size_t faces = 0;
    for (const ThicknessPoint& p : r.points) faces += p.vertex < 0;
    const size_t stride = std::max<size_t>(1, (faces + max_rows - 1) / std::max<size_t>(1, max_rows));
    write_atomically(path, [&](const std::string& temp) {
        std::ofstream f(temp, std::ios::binary);
        f << "x_mm,y_mm,z_mm,nx,ny,nz,ray_mm,sphere_mm,triangle,area_mm2\n";
        std::string chunk;
        size_t k = 0;
        for (size_t i = 0; i < r.points.size(); ++i) {
            const ThicknessPoint& p = r.points[i];
            if (p.vertex >= 0 || k++ % stride != 0) continue;
            for (int a = 0; a < 3; ++a) put(chunk, float(p.point[a])), chunk += ',';
            for (int a = 0; a < 3; ++a) put(chunk, float(p.normal[a])), chunk += ',';
            if (std::isfinite(r.ray[i])) put(chunk, float(r.ray[i]));
            chunk += ',';
            if (std::isfinite(r.sphere[i])) put(chunk, float(r.sphere[i]));
            chunk += ',', put(chunk, p.triangle);
            chunk += ',', put(chunk, float(p.weight_mm2 * double(stride)));
            chunk += '\n';
        }
        f << chunk;
        f.close();
        if (!f) throw Error("cannot write " + temp);
    });
}

void write_regions_csv(const ThicknessResult& r, const std::string& path) {
    std::ostringstream s;
    s.precision(9);
    s << "region,area_mm2,min_mm,min_x_mm,min_y_mm,min_z_mm,centre_x_mm,centre_y_mm,centre_z_mm,triangles\n";
    for (size_t i = 0; i < r.regions.size(); ++i) {
        const ThinRegion& g = r.regions[i];
        s << (i + 1) << ',' << g.area_mm2 << ',' << g.min_mm << ',' << g.min_at.x << ',' << g.min_at.y << ',' << g.min_at.z << ','
          << g.centre.x << ',' << g.centre.y << ',' << g.centre.z << ',' << g.triangles << '\n';
    }
    write_text_atomically(path, s.str());
}

}  // namespace

ThicknessReportFiles write_thickness_report(const ThicknessResult& r, const ThicknessReportInputs& in, const std::string& dir) {
    ThicknessReportFiles files;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create the report folder: " + ec.message());
    const ThicknessOptions& o = in.options;
    const ColorByDesc colors = thickness_colors(r, o);
    auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
    auto t0 = std::chrono::steady_clock::now();

    struct View {
        const char* file;
        const char* caption;
        Vec3d dir, up;
    };
    const View views[] = {{"thickness_front.png", "front (looking along +y)", {0, 1, 0}, {0, 0, 1}},
                          {"thickness_side.png", "side (looking along −x)", {-1, 0, 0}, {0, 0, 1}},
                          {"thickness_top.png", "top (looking along −z)", {0, 0, -1}, {0, 1, 0}},
                          {"thickness_oblique.png", "oblique", {-0.6, 0.8, -0.45}, {0, 0, 1}}};
    Progress progress("report", 8, "files", in.quiet);
    MeshDesc mesh;
    mesh.name = "surface";
    mesh.file = "<thickness surface>";
    mesh.mesh = std::shared_ptr<const TriangleMesh>(std::shared_ptr<void>(), &r.surface);
    mesh.vertex_scalar =
        std::make_shared<std::vector<float>>(o.method == ThicknessMethod::ray ? r.vertex_ray : r.vertex_sphere);
    mesh.color_by = colors;
    mesh.material.specular = 0.15f;
    mesh.material.shininess = 30.f;
    std::vector<report::ReportImage> view_images;
    report::ViewRenders renders({mesh});
    for (const View& v : views) {
        const Film film =
            renders.render(parse_scene(render_scene_text(in.render_width, in.render_height, v.dir, v.up, in.render), "<thickness report>"));
        view_images.push_back({report::write_png(film, path(v.file)), std::string("surface coloured by wall thickness, ") + v.caption, v.caption});
        files.written.push_back(path(v.file));
        progress.advance();
    }
    files.render_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();

    write_text_atomically(path("report.json"), thickness_json(r, in) + "\n");
    files.written.push_back(path("report.json"));
    progress.advance();
    write_points_csv(r, in.csv_rows, path("thickness.csv"));
    files.written.push_back(path("thickness.csv"));
    write_regions_csv(r, path("regions.csv"));
    files.written.push_back(path("regions.csv"));
    progress.advance();
    const std::vector<float>& chosen = o.method == ThicknessMethod::ray ? r.vertex_ray : r.vertex_sphere;
    write_mesh(r.surface, path("thickness.ply"),
               {VertexScalar{"thickness", chosen}, VertexScalar{"ray_thickness", r.vertex_ray},
                VertexScalar{"sphere_thickness", r.vertex_sphere}});
    files.written.push_back(path("thickness.ply"));
    progress.advance();

    const ThicknessStats& s = r.chosen_stats(o.method);
    report::HtmlReport page("voxray thickness: " + fs::path(in.input_path).filename().string());
    if (o.min_wall_mm && r.pass) {
        std::ostringstream v;
        if (*r.pass)
            v << "No point of the surface is thinner than the minimum wall " << mm(*o.min_wall_mm) << " ("
              << thickness_method_name(o.method) << " method); the thinnest is " << mm(r.min_mm) << " at "
              << point_text(r.min_at) << " mm.";
        else
            v << "The wall is thinner than " << mm(*o.min_wall_mm) << " (" << thickness_method_name(o.method) << " method) on "
              << percent(s.thin_fraction) << " of the surface, in " << r.total_regions << " region"
              << (r.total_regions == 1 ? "" : "s") << "; the thinnest is " << mm(r.min_mm) << " at " << point_text(r.min_at)
              << " mm.";
        page.verdict(*r.pass, v.str());
    } else {
        page.paragraph("No minimum wall was given (--min-wall), so there is no verdict. The thinnest wall is " + mm(r.min_mm) +
                       " at " + point_text(r.min_at) + " mm (" + thickness_method_name(o.method) + " method).");
    }
    page.heading("What was measured");
    std::vector<std::vector<std::string>> what = {
        {"input", in.input_path + " (" + r.source_kind + ")"},
        {"surface", std::to_string(r.surface.triangles.size()) + " triangles, " + fmt(r.area_mm2, 6) + " mm²" +
                        (r.source_kind == "volume" ? " inside the grid" : "")}};
    if (r.source_kind == "volume")
        what.push_back({"iso value", fmt(r.iso * in.value_slope + in.value_intercept, 6) + " — " + r.iso_how + "; material " +
                                         (o.material_above ? "above" : "below") + " it; sub-voxel iso-surface of the " +
                                         name_of(o.sampling.reconstruction) + " reconstruction, voxel " + mm(r.voxel_mm)});
    what.push_back({"methods", "ray: along the inward normal to where the ray leaves the material; sphere: the largest "
                               "inscribed ball touching the point (shrinking ball, edge stop above " +
                                   fmt(o.max_opening_deg, 3) + "°). Colours, histogram, regions and verdict: " +
                                   thickness_method_name(o.method) + "."});
    what.push_back({"sampling", fmt(r.samples_per_mm2) + " area-uniform points per mm² (seed " + std::to_string(o.seed) +
                                    ") for the statistics; every vertex as well for the minimum and the PLY"});
    what.push_back({"command", in.command_line});
    page.table({"", ""}, what);
    page.heading("Statistics");
    auto row = [&](const std::string& name, double a, double b) { return std::vector<std::string>{name, mm(a), mm(b)}; };
    const auto ray_min = thickness_minimum(r, r.ray), sphere_min = thickness_minimum(r, r.sphere);
    std::vector<std::vector<std::string>> rows = {
        row("minimum (every point)", ray_min.first, sphere_min.first),
        row("mean", r.ray_stats.mean, r.sphere_stats.mean),
        row("standard deviation", r.ray_stats.stddev, r.sphere_stats.stddev),
        row("1st percentile", r.ray_stats.p1, r.sphere_stats.p1),
        row("5th percentile", r.ray_stats.p5, r.sphere_stats.p5),
        row("median", r.ray_stats.p50, r.sphere_stats.p50),
        row("95th percentile", r.ray_stats.p95, r.sphere_stats.p95),
        row("99th percentile", r.ray_stats.p99, r.sphere_stats.p99),
        row("maximum (face points)", r.ray_stats.max, r.sphere_stats.max)};
    if (o.min_wall_mm)
        rows.push_back({"thinner than " + mm(*o.min_wall_mm) + " (area)", percent(r.ray_stats.thin_fraction),
                        percent(r.sphere_stats.thin_fraction)});
    rows.push_back({"face points with data", std::to_string(r.ray_stats.with_data) + " of " + std::to_string(r.ray_stats.points),
                    std::to_string(r.sphere_stats.with_data) + " of " + std::to_string(r.sphere_stats.points)});
    page.table({"", "ray method", "sphere method"}, rows,
               "Area-weighted over the face points (each stands for the same area); the minimum also over every vertex. The "
               "sphere thickness never exceeds the ray thickness at a point.");
    page.heading("Thickness");
    page.svg(report::svg_histogram(thickness_histogram(r, o, colors)),
             o.min_wall_mm ? "Shaded and red: thinner than the minimum wall " + mm(*o.min_wall_mm) +
                                 " (the band's right edge is the min-wall line). The last bin also holds what lies beyond it."
                           : std::string("The last bin also holds what lies beyond it."));
    page.svg(report::svg_colour_legend(thickness_legend(colors, o)),
             std::string("Colour map of the renders (viridis") + (o.min_wall_mm ? "; red: thinner than the minimum wall" : "") +
                 "; grey where there is no data).");
    page.images_row(view_images, "The surface coloured by its wall thickness at the vertices.");
    page.heading("Thin regions");
    if (!o.min_wall_mm) page.paragraph("Give --min-wall MM to mark the regions thinner than it.");
    else if (r.regions.empty()) page.paragraph("No region of the surface is thinner than " + mm(*o.min_wall_mm) + ".");
    else {
        std::vector<std::vector<std::string>> reg;
        for (size_t i = 0; i < r.regions.size(); ++i) {
            const ThinRegion& g = r.regions[i];
            reg.push_back({std::to_string(i + 1), fmt(g.area_mm2, 4), mm(g.min_mm), point_text(g.min_at), point_text(g.centre),
                           std::to_string(g.triangles)});
        }
        page.table({"#", "area (mm²)", "minimum", "minimum at (mm)", "centre (mm)", "triangles"}, reg,
                   "Connected patches of triangles with a point thinner than " + mm(*o.min_wall_mm) + ", largest first" +
                       (r.total_regions > r.regions.size()
                            ? " (" + std::to_string(r.regions.size()) + " of " + std::to_string(r.total_regions) + " shown)"
                            : std::string()) +
                       ". Area: the thin part of the patch.");
    }
    if (!r.notes.empty()) {
        page.heading("Notes");
        for (const std::string& n : r.notes) page.paragraph(n);
    }
    page.paragraph("Files: report.json (every figure), thickness.csv (a sample of the points), regions.csv, thickness.ply "
                   "(per-vertex thickness, ray_thickness and sphere_thickness for MeshLab, CloudCompare or ParaView), and the "
                   "renders as PNG.");
    page.write(path("report.html"));
    files.written.push_back(path("report.html"));
    progress.advance();
    progress.finish();
    files.write_seconds = seconds_since(t0);
    return files;
}

}  // namespace voxray
