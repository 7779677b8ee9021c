// The files of a mill run: see voxray/mill/report/mill_report.h.
#include "voxray/mill/report/mill_report.h"

#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "voxray/report/number_text.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/film/image_output.h"
#include "voxray/integrator/render.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/report/embed.h"
#include "voxray/report/view_renders.h"
#include "voxray/report/html_report.h"
#include "voxray/report/svg_charts.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::mill {

namespace fs = std::filesystem;

namespace {

using report::fmt;
using report::mm;



// The thickness colours: the tolerance band green around the allowance, a diverging map from
// gouge (blue) to excess (red) over +-5 tolerances.
ColorByDesc thickness_colors(const MillJob& job) {
    ColorByDesc c;
    c.scalar = "deviation";
    c.lo = float(-5.0 * job.tolerance);
    c.hi = float(5.0 * job.tolerance);
    c.band = float(job.tolerance);
    return c;
}

std::string render_settings(int w, int h, const Vec3d& view_dir, const report::ReportRender& r) {
    std::ostringstream s;
    s << "[film]\nwidth = " << w << "\nheight = " << h << "\nspp = " << report::report_spp(r, 2) << "\nbackground = 0.08\n"
      << "[camera]\nfov = 28\nview_dir = [" << view_dir.x << ", " << view_dir.y << ", " << view_dir.z << "]\nup = [0, 0, 1]\n"
      << report::report_render_and_lights(r, true, 0.7f, 0.3f, 0.45f);
    return s.str();
}


// The categories of colour_by = tool | operation: 1..n along viridis, NaN (grey) for uncut.
ColorByDesc category_colors(const MillRun& run, const std::string& by) {
    ColorByDesc c;
    c.scalar = by;
    c.map = ColorMapKind::viridis;
    int n = 1;
    if (by == "tool") n = int(run.cut_by.tools.size());
    else
        for (int op : run.cut_by.vertex_operation) n = std::max(n, op);
    c.lo = 1.f;
    c.hi = float(std::max(n, 2));
    return c;
}

// What the part's vertices are coloured by: deviation from the allowance, or the category index.
std::vector<float> part_scalar(const MillJob& job, const MillRun& run) {
    const VerifyResult& v = run.verify;
    std::vector<float> out(v.vertex_thickness.size(), std::numeric_limits<float>::quiet_NaN());
    for (size_t i = 0; i < out.size(); ++i) {
        if (job.colour_by == "deviation") {
            out[i] = float(v.vertex_thickness[i] - job.allowance);
        } else if (job.colour_by == "tool") {
            const auto& t = run.cut_by.tools;
            const auto it = std::find(t.begin(), t.end(), run.cut_by.vertex_tool[i]);
            if (run.cut_by.vertex_tool[i] != 0 && it != t.end()) out[i] = float(1 + (it - t.begin()));
        } else if (run.cut_by.vertex_operation[i] != 0) {
            out[i] = float(run.cut_by.vertex_operation[i]);
        }
    }
    return out;
}

std::string css_of(const ColorByDesc& c, double value) {
    const Vec3f s = color_map_srgb(c.map, float((value - c.lo) / (c.hi - c.lo)));
    char buf[40];
    std::snprintf(buf, sizeof buf, "rgb(%d,%d,%d)", int(std::lround(255 * s.r)), int(std::lround(255 * s.g)), int(std::lround(255 * s.b)));
    return buf;
}


}  // namespace

bool mill_passes(const MillRun& run) {
    return run.verify.gouge_regions == 0 && run.simulation.events.empty() && !run.simulation.cancelled;
}


void write_mill_outputs(const MillJob& job, const MillRun& run, const std::string& dir, const MillReportOptions& options) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create the output folder: " + ec.message());
    auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
    const VerifyResult& v = run.verify;
    Progress progress("report", options.renders ? 11 : 7, "files", options.quiet);
    write_nrrd(v.residue, path("residue.nrrd"));
    progress.advance();
    write_nrrd(v.thickness, path("thickness.nrrd"));
    progress.advance();
    write_nrrd(v.labels, path("labels.nrrd"));
    progress.advance();
    write_nrrd(run.stock->to_volume(), path("stock.nrrd"));  // the remaining stock's signed distance
    progress.advance();
    // The part's surface with the residue thickness at each vertex (mm; negative: gouge depth).
    auto as_float = [](const std::vector<int>& values) { return std::vector<float>(values.begin(), values.end()); };
    write_mesh(v.part_surface, path("part-thickness.ply"),
               {VertexScalar{"thickness", v.vertex_thickness}, VertexScalar{"tool", as_float(run.cut_by.vertex_tool)},
                VertexScalar{"operation", as_float(run.cut_by.vertex_operation)},
                VertexScalar{"gcode_line", as_float(run.cut_by.vertex_line)}});
    progress.advance();
    if (run.part_mesh) {  // a mesh part: the thickness on its own vertices too
        write_mesh(*run.part_mesh, path("part-mesh-thickness.ply"), {VertexScalar{"thickness", run.part_mesh_thickness}});
        progress.advance();
    }
    const nlohmann::json json = mill_json(job, run);
    write_text_atomically(path("report.json"), json.dump(2) + "\n");
    progress.advance();

    // Renders: the part coloured by its deviation from the allowance (residue red, gouges blue,
    // on size green), from three views; then the residue as a volume coloured by thickness.
    // colour_by = "tool" | "operation": each face in the colour of the tool (the operation) that
    // made it, grey where no tool touched the raw stock.
    const ColorByDesc colors = job.colour_by == "deviation" ? thickness_colors(job) : category_colors(run, job.colour_by);
    MeshDesc part;
    part.name = "part";
    part.file = "<mill part>";
    part.mesh = std::make_shared<TriangleMesh>(v.part_surface);
    part.vertex_scalar = std::make_shared<std::vector<float>>(part_scalar(job, run));
    part.color_by = colors;
    part.material.specular = 0.15f;
    part.material.shininess = 30.f;
    struct View {
        const char* caption;
        Vec3d dir;
    };
    const View views[] = {{"oblique", {-0.55, 0.75, -0.7}}, {"top (looking along −z)", {0.0001, 0.0001, -1}},
                          {"front (looking along +y)", {0, 1, -0.25}}};
    std::vector<report::ReportImage> images;
    report::ReportImage volume_image;
    if (options.renders) {
        auto renders = std::make_unique<report::ViewRenders>(std::vector<MeshDesc>{part});
        for (const View& view : views) {
            const Film film = renders->render(
                parse_scene(render_settings(options.render_width, options.render_height, view.dir, options.render), "<mill report>"));
            // The first view is also kept as part.png.
            images.push_back({&view == &views[0] ? report::write_png(film, path("part.png")) : report::encode_png(film),
                              "the part coloured by " + job.colour_by + ", " + std::string(view.caption), view.caption});
            progress.advance();
        }
        renders.reset();  // its BVH goes before the residue scene builds its own
        // The residue as true volume: opacity from its signed distance, colour from the thickness
        // field (multifield classification), over the part in grey.
        const double h = job.voxel, t = job.tolerance;
        std::ostringstream s;
        s << render_settings(options.render_width * 4 / 3, options.render_height * 4 / 3, views[0].dir, options.render)
          << "[[volume]]\nname = \"residue\"\nfile = \"<memory>\"\nstep = 0.5\n"
          << "[volume.opacity]\npoints = [{ value = " << -h << ", alpha = 0.9 }, { value = " << 0.5 * h << ", alpha = 0 }]\n"
          << "[volume.material]\nfield = \"thickness\"\npoints = [{ value = 0, color = [0.2, 0.4, 1.0] }, { value = " << t
          << ", color = [0.2, 0.8, 0.3] }, { value = " << 5 * t << ", color = [1.0, 0.85, 0.2] }, { value = " << 20 * t
          << ", color = [1.0, 0.2, 0.1] }]\n"
          << "[[field]]\nname = \"thickness\"\nfile = \"" << path("thickness.nrrd") << "\"\nreconstruction = \"nearest\"\n";
        SceneDesc desc = parse_scene(s.str(), "<mill report>");
        MeshDesc grey = part;
        grey.color_by.reset();
        grey.vertex_scalar.reset();
        grey.material.color = Vec3f(0.55f);
        desc.meshes.push_back(grey);
        std::vector<Volume> vols;
        vols.push_back(v.residue);
        const Film film = report::render_film(build_scene(desc, std::move(vols)));
        volume_image = {report::write_png(film, path("residue.png")), "the residue as a volume coloured by its thickness over the grey part",
                        "residue drawn as volume, coloured by thickness (blue thin, green = tolerance, yellow 5x, red 20x)"};
        progress.advance();
    }

    report::HtmlReport page("voxray mill: " + fs::path(job.gcode).filename().string() + " on " + job.part);
    const SimulateResult& sim = run.simulation;
    std::ostringstream verdict;
    verdict << v.gouge_regions << " gouge region(s) (deepest " << mm(v.max_gouge_depth) << "), " << sim.events.size()
            << " collision / rapid-cut event(s); residue up to " << mm(v.max_thickness) << " over the allowance of "
            << mm(job.allowance) << " (tolerance ±" << mm(job.tolerance) << ")"
            << (sim.cancelled ? "; the simulation was interrupted at line " + std::to_string(sim.last_line) : "") << ".";
    page.verdict(mill_passes(run), verdict.str());
    page.heading("Summary");
    const Vec3i d = run.stock->geometry().dims;
    page.table({"", "value"},
               {{"program", job.gcode + " (" + std::to_string(run.program.lines) + " lines, " +
                                std::to_string(run.program.moves.size()) + " moves)"},
                {"stock grid", std::to_string(d.x) + " × " + std::to_string(d.y) + " × " + std::to_string(d.z) + " voxels of " +
                                   mm(job.voxel) + ", " + fmt(double(run.stock->memory_bytes()) / (1 << 20), 3) + " MiB"},
                {"simulation", fmt(sim.seconds, 3) + " s, " + fmt(sim.seconds > 0 ? sim.moves_done / sim.seconds : 0.0, 4) +
                                   " moves/s, " + std::to_string(sim.segments) + " cuts"},
                {"material removed", fmt(sim.removed_mm3, 6) + " mm³"},
                {"residue", fmt(v.residue_volume_mm3, 6) + " mm³, max thickness " + mm(v.max_thickness)},
                {"gouges", fmt(v.gouge_volume_mm3, 6) + " mm³, max depth " + mm(v.max_gouge_depth)},
                {"part outside the raw stock", fmt(v.no_stock_area_mm2, 4) + " mm² of surface, " + fmt(v.no_stock_volume_mm3, 4) + " mm³"}});
    std::vector<std::vector<std::string>> zone_rows;
    for (int z = 3; z >= -3; --z)
        zone_rows.push_back({zone_name(z), fmt(v.zone_area_mm2[z + 3], 5),
                             v.surface_area_mm2 > 0 ? fmt(100.0 * v.zone_area_mm2[z + 3] / v.surface_area_mm2, 3) + " %" : "-"});
    page.table({"zone", "area (mm²)", "share"}, zone_rows,
               "deviation d = thickness − allowance, t the tolerance: on size |d| ≤ t; 1: up to 2t; 2: up to 5t; 3: beyond");
    if (!images.empty()) {
        if (job.colour_by == "deviation") {
            page.images_row(images, "the part's surface coloured by residue thickness over the allowance (green on size, red "
                                    "excess, blue gouge)");
        } else {
            page.images_row(images, "the part's surface coloured by the " + job.colour_by +
                                        " that made each face (grey: the raw stock's own faces, never cut)");
            std::vector<std::vector<std::string>> legend;
            const int n = int(colors.hi);
            for (int k = 1; k <= n; ++k) {
                std::string what = job.colour_by == "tool" && size_t(k) <= run.cut_by.tools.size()
                                       ? "T" + std::to_string(run.cut_by.tools[size_t(k - 1)])
                                       : "operation " + std::to_string(k);
                if (job.colour_by == "tool")
                    if (const Tool* t = job.tools.find(run.cut_by.tools[size_t(std::min(k, int(run.cut_by.tools.size())) - 1)]))
                        what += " " + t->name;
                legend.push_back({what, css_of(colors, k)});
            }
            page.table({job.colour_by, "colour (sRGB)"}, legend);
        }
    }
    if (!volume_image.png.empty()) page.image(volume_image);
    page.heading("Events");
    if (sim.events.empty()) page.paragraph("No collision of shank or holder with material, no rapid move cutting.");
    else {
        std::vector<std::vector<std::string>> rows;
        for (const MillEvent& e : sim.events)
            rows.push_back({std::to_string(e.line), to_string(e.kind), "T" + std::to_string(e.tool), fmt(e.volume_mm3, 4)});
        page.table({"G-code line", "what", "tool", "volume (mm³)"}, rows);
    }
    page.heading("Regions beyond the tolerance");
    std::vector<std::vector<std::string>> rows;
    for (const MillRegion& r : v.regions) {
        std::string lines;
        for (size_t i = 0; i < r.lines.size() && i < 8; ++i) lines += (i ? ", " : "") + std::to_string(r.lines[i]);
        if (r.lines.size() > 8) lines += ", …";
        const Vec3d& at = r.patch.extreme_at;
        rows.push_back({r.patch.excess ? "residue" : "gouge", zone_name(r.zone), fmt(r.patch.area_mm2, 4), fmt(r.patch.extreme_mm, 4),
                        "(" + fmt(at.x, 4) + ", " + fmt(at.y, 4) + ", " + fmt(at.z, 4) + ")", lines.empty() ? "-" : lines});
    }
    if (rows.empty()) page.paragraph("None: the whole surface is on size.");
    else page.table({"type", "zone", "area (mm²)", "deviation (mm)", "at", "G-code lines"}, rows);
    // Thickness histogram over the part's surface (area-weighted by vertex).
    report::HistogramChart hist;
    const int bins = 40;
    const double lo = -5.0 * job.tolerance + job.allowance, hi = std::max(v.max_thickness, job.allowance + 5.0 * job.tolerance);
    for (int i = 0; i <= bins; ++i) hist.edges.push_back(lo + (hi - lo) * i / bins);
    hist.counts.assign(bins, 0.0);
    std::vector<double> vertex_area(v.part_surface.positions.size(), 0.0);
    const auto& P = v.part_surface.positions;
    for (const Triangle& tri : v.part_surface.triangles) {
        const double a = 0.5 * glm::length(glm::cross(Vec3d(P[tri[1]] - P[tri[0]]), Vec3d(P[tri[2]] - P[tri[0]]))) / 3.0;
        for (int k = 0; k < 3; ++k) vertex_area[tri[k]] += a;
    }
    for (size_t i = 0; i < vertex_area.size(); ++i) {
        if (!std::isfinite(v.vertex_thickness[i])) continue;
        const int b = std::clamp(int((v.vertex_thickness[i] - lo) / (hi - lo) * bins), 0, bins - 1);
        hist.counts[size_t(b)] += vertex_area[i];
    }
    hist.band = std::make_pair(job.allowance - job.tolerance, job.allowance + job.tolerance);
    hist.title = "Residue thickness over the part's surface (area-weighted)";
    hist.x_label = "thickness along the surface normal (mm): negative = gouge";
    hist.y_label = "area (mm²)";
    page.svg(report::svg_histogram(hist));
    page.paragraph("Files: stock.nrrd (the remaining stock's signed distance), residue.nrrd (the residue's), thickness.nrrd, labels.nrrd (0 air, 1 part, 2 residue, "
                   "3 gouge, 4 uncut stock, 5 part outside the raw stock), part-thickness.ply (the part's surface; vertex properties "
                   "thickness, tool, operation, gcode_line), part-mesh-thickness.ply (a mesh part's own vertices), report.json. "
                   "Command: " + options.command_line);
    page.write(path("report.html"));
    progress.advance();
    progress.finish();
}

}  // namespace voxray::mill
