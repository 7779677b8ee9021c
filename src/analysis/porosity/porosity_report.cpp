// The porosity report folder (porosity_report.h): JSON, CSV, the size field, the render, HTML.
#include "voxray/analysis/porosity/porosity_report.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "voxray/report/number_text.h"
#include "voxray/core/seconds_since.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/integrator/render.h"
#include "voxray/report/embed.h"
#include "voxray/report/view_renders.h"
#include "voxray/report/html_report.h"
#include "voxray/report/svg_charts.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray {

namespace {

using report::fmt;
using report::percent;
using report::point_text;

namespace fs = std::filesystem;

nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json pores_json(const std::vector<PoreMeasure>& pores) {
    nlohmann::json a = nlohmann::json::array();
    for (const PoreMeasure& p : pores)
        a.push_back({{"id", p.id},
                     {"volume_mm3", p.volume_mm3},
                     {"voxels", p.voxels},
                     {"equivalent_diameter_mm", p.equivalent_diameter_mm},
                     {"surface_area_mm2", p.surface_area_mm2},
                     {"sphericity", p.sphericity},
                     {"centroid_mm", {p.centroid.x, p.centroid.y, p.centroid.z}},
                     {"centroid_index", {p.centroid_index.x, p.centroid_index.y, p.centroid_index.z}},
                     {"distance_to_surface_mm", finite(p.distance_to_surface_mm)},
                     {"bbox_index", {{p.lo.x, p.lo.y, p.lo.z}, {p.hi.x, p.hi.y, p.hi.z}}}});
    return a;
}

template <class T>
void put(std::string& line, T v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, res.ptr);
}

void write_pores_csv(const PorosityResult& r, const std::string& path) {
    write_atomically(path, [&](const std::string& temp) {
        std::ofstream f(temp, std::ios::binary);
        f << "kind,id,volume_mm3,voxels,equivalent_diameter_mm,surface_area_mm2,sphericity,x_mm,y_mm,z_mm,i,j,k,"
             "distance_to_surface_mm\n";
        std::string chunk;
        auto rows = [&](const char* kind, const std::vector<PoreMeasure>& ps) {
            for (const PoreMeasure& p : ps) {
                chunk += kind;
                chunk += ',', put(chunk, p.id);
                chunk += ',', put(chunk, p.volume_mm3);
                chunk += ',', put(chunk, p.voxels);
                chunk += ',', put(chunk, p.equivalent_diameter_mm);
                chunk += ',', put(chunk, p.surface_area_mm2);
                chunk += ',', put(chunk, p.sphericity);
                for (int a = 0; a < 3; ++a) chunk += ',', put(chunk, p.centroid[a]);
                for (int a = 0; a < 3; ++a) chunk += ',', put(chunk, p.centroid_index[a]);
                chunk += ',';
                if (std::isfinite(p.distance_to_surface_mm)) put(chunk, p.distance_to_surface_mm);
                chunk += '\n';
            }
        };
        rows("pore", r.pores);
        rows("inclusion", r.inclusions);
        f << chunk;
        f.close();
        if (!f) throw Error("cannot write " + temp);
    });
}

// The render's two fields on a grid downsampled by `f`: occupancy (0 outside, 1 part, up to 3
// where a block is all pore or inclusion) and size (the largest counted pore's equivalent
// diameter in the block, mm; -1 for an inclusion; 0 otherwise).
struct RenderFields {
    Volume occupancy, size;
};

RenderFields render_fields(const PorosityResult& r, const Volume& volume) {
    const Vec3i d = volume.dims();
    const int f = std::max(1, int(std::ceil(std::max({d.x, d.y, d.z}) / 160.0)));
    GridGeometry g = volume.geometry();
    g.dims = (d + f - 1) / f;
    g.origin = volume.geometry().world_from_index(Vec3d(0.5 * (f - 1)));
    g.spacing = volume.geometry().spacing * double(f);
    RenderFields out{Volume(g, VoxelType::f32), Volume(g, VoxelType::f32)};
    float* occ = out.occupancy.data<float>();
    float* size = out.size.data<float>();
    const PhaseLabels& voids = *r.void_labels;
    std::vector<float> pore_size(voids.components(), 0.f), incl(r.inclusion_labels ? r.inclusion_labels->components() : 0, 0.f);
    for (const PoreMeasure& p : r.pores) pore_size[p.component] = float(p.equivalent_diameter_mm);
    for (const PoreMeasure& p : r.inclusions) incl[p.component] = 1.f;
    std::vector<uint32_t> row(size_t(d.x)), irow(size_t(d.x), kNoComponent);
    const double per_block = 1.0 / (double(f) * f * f);
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j) {
            voids.fill_row(j, k, row.data());
            if (r.inclusion_labels) r.inclusion_labels->fill_row(j, k, irow.data());
            const size_t base = out.occupancy.index(0, j / f, k / f);
            for (int i = 0; i < d.x; ++i) {
                const uint32_t c = row[size_t(i)];
                const size_t b = base + size_t(i / f);
                if (c != kNoComponent && voids.touches_boundary[c]) continue;  // outside: 0
                float v = 1.f;
                if (c != kNoComponent && pore_size[c] > 0) {
                    v = 3.f;
                    size[b] = std::max(size[b], pore_size[c]);
                } else if (irow[size_t(i)] != kNoComponent && incl[irow[size_t(i)]] > 0) {
                    v = 3.f;
                    if (size[b] == 0) size[b] = -1.f;
                }
                occ[b] += float(v * per_block);
            }
        }
    // Blocks cut by the grid's last face hold fewer voxels: scale them up to full.
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const Vec3i n = glm::min(Vec3i(i + 1, j + 1, k + 1) * f, d) - Vec3i(i, j, k) * f;
                occ[out.occupancy.index(i, j, k)] *= float(double(f) * f * f / (double(n.x) * n.y * n.z));
            }
    out.occupancy.update_range();
    out.size.update_range();
    return out;
}

std::string css_rgb(const Vec3f& c) {
    char s[48];
    std::snprintf(s, sizeof s, "rgb(%d,%d,%d)", int(std::lround(255 * std::clamp(c.r, 0.f, 1.f))),
                  int(std::lround(255 * std::clamp(c.g, 0.f, 1.f))), int(std::lround(255 * std::clamp(c.b, 0.f, 1.f))));
    return s;
}

// Pore colours by equivalent diameter: blue (smallest) through yellow to red (largest), linear
// scene colours; the sRGB of the same for the legend.
const Vec3f kSmall(0.1f, 0.3f, 1.0f), kMid(1.0f, 0.85f, 0.1f), kLarge(1.0f, 0.12f, 0.05f), kInclusion(0.9f, 0.2f, 0.9f);
Vec3f srgb(const Vec3f& linear) {
    auto e = [](float c) { return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.f / 2.4f) - 0.055f; };
    return Vec3f(e(linear.r), e(linear.g), e(linear.b));
}

std::string vec(const Vec3f& c) {
    std::ostringstream s;
    s << "[" << c.r << ", " << c.g << ", " << c.b << "]";
    return s.str();
}

}  // namespace

std::string porosity_json(const PorosityResult& r, const PorosityReportInputs& in) {
    const auto phys = [&](double stored) { return stored * in.value_slope + in.value_intercept; };
    nlohmann::json j;
    j["volume"] = in.volume_path;
    j["command"] = in.command_line;
    j["verdict"] = r.pass ? (*r.pass ? "pass" : "fail") : "none";
    j["max_porosity"] = in.options.max_porosity ? nlohmann::json(*in.options.max_porosity) : nlohmann::json();
    j["iso"] = {{"value", phys(r.iso)}, {"how", r.iso_how}};
    j["inclusion_threshold"] = r.inclusion_threshold ? nlohmann::json(phys(*r.inclusion_threshold)) : nlohmann::json();
    j["reconstruction"] = r.reconstruction;
    j["connectivity"] = 6;
    j["voxel_volume_mm3"] = r.voxel_volume_mm3;
    j["min_volume_mm3"] = r.min_volume_mm3;
    j["min_voxels"] = r.voxel_volume_mm3 > 0 ? r.min_volume_mm3 / r.voxel_volume_mm3 : 0.0;
    j["porosity"] = r.porosity;
    j["pore_count"] = r.pores.size();
    j["pore_volume_mm3"] = r.pore_volume_mm3;
    j["part_volume_mm3"] = r.part_volume_mm3;
    j["material_volume_mm3"] = r.material_volume_mm3;
    j["grid_volume_mm3"] = r.grid_volume_mm3;
    j["outside_volume_mm3"] = r.outside_volume_mm3;
    j["small_voids"] = {{"count", r.small_voids}, {"volume_mm3", r.small_void_volume_mm3}};
    j["open_void_regions"] = r.open_voids;
    j["pores"] = pores_json(r.pores);
    if (r.inclusion_threshold) {
        j["inclusion_count"] = r.inclusions.size();
        j["inclusion_volume_mm3"] = r.inclusion_volume_mm3;
        j["small_inclusions"] = r.small_inclusions;
        j["open_inclusion_regions"] = r.open_inclusions;
        j["inclusions"] = pores_json(r.inclusions);
    }
    j["outer_surface_points"] = r.outer_surface_points;
    j["notes"] = r.notes;
    j["seconds"] = {{"iso", r.seconds.iso}, {"labels", r.seconds.labels}, {"volumes", r.seconds.measures},
                    {"surfaces", r.seconds.surfaces}, {"total", r.seconds.total}};
    return j.dump(2);
}

PorosityReportFiles write_porosity_report(const PorosityResult& r, const Volume& volume, const PorosityReportInputs& in,
                                          const std::string& dir) {
    PorosityReportFiles files;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create the report folder: " + ec.message());
    auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
    const auto phys = [&](double stored) { return stored * in.value_slope + in.value_intercept; };
    Progress progress("report", in.renders ? 5 : 3, "files", in.quiet);
    auto t0 = std::chrono::steady_clock::now();

    write_text_atomically(path("report.json"), porosity_json(r, in) + "\n");
    files.written.push_back(path("report.json"));
    progress.advance();
    write_pores_csv(r, path("pores.csv"));
    files.written.push_back(path("pores.csv"));
    progress.advance();
    files.write_seconds += seconds_since(t0);

    // The render: pores coloured by size inside the translucent part.
    double dmin = 0, dmax = 0;
    for (const PoreMeasure& p : r.pores) {
        dmin = dmin == 0 ? p.equivalent_diameter_mm : std::min(dmin, p.equivalent_diameter_mm);
        dmax = std::max(dmax, p.equivalent_diameter_mm);
    }
    if (dmax <= dmin) dmax = dmin + std::max(1e-3, 0.01 * dmin);
    if (dmin <= 0) dmin = 1e-3, dmax = 1.0;
    report::ReportImage render_image;
    if (in.renders) {
        t0 = std::chrono::steady_clock::now();
        RenderFields fields = render_fields(r, volume);
        write_nrrd(fields.size, path("pore_size.nrrd"));
        files.written.push_back(path("pore_size.nrrd"));
        progress.advance();
        std::ostringstream s;
        s << "[film]\nwidth = " << in.render_width << "\nheight = " << in.render_height
          << "\nspp = " << report::report_spp(in.render, 4) << "\nbackground = 0.03\n"
          << "[camera]\nfov = 26\nview_dir = [-0.6, 0.8, -0.45]\nup = [0, 0, 1]\n"
          << report::report_render_and_lights(in.render, false, 0.7f, 0.3f, 0.5f)
          << "[[volume]]\nname = \"part\"\nfile = \"<memory>\"\nstep = 0.5\n"
          << "[volume.opacity]\nmethod = \"tf1d\"\npoints = [{ value = 0, alpha = 0 }, { value = 0.5, alpha = 0 }, { value = 1, "
             "alpha = 0.012 }, { value = 1.3, alpha = 0.012 }, { value = 2, alpha = 0.7 }, { value = 3, alpha = 0.95 }]\n"
          << "[volume.material]\nfield = \"size\"\npoints = [{ value = -1, color = " << vec(kInclusion)
          << " }, { value = -0.5, color = " << vec(kInclusion) << " }, { value = 0, color = [0.75, 0.75, 0.72] }, { value = "
          << 0.999 * dmin << ", color = " << vec(kSmall) << " }, { value = " << 0.5 * (dmin + dmax) << ", color = " << vec(kMid)
          << " }, { value = " << dmax << ", color = " << vec(kLarge) << " }]\n"
          << "[[field]]\nname = \"size\"\nfile = \"" << path("pore_size.nrrd") << "\"\nreconstruction = \"nearest\"\noutside = 0\n";
        SceneDesc desc = parse_scene(s.str(), "<porosity report>");
        std::vector<Volume> vols;
        vols.push_back(std::move(fields.occupancy));
        const Film film = report::render_film(build_scene(desc, std::move(vols)));
        files.written.push_back(path("render.png"));
        render_image = {report::write_png(film, path("render.png")), "the pores coloured by size inside the translucent part",
                        "volume render: pores coloured by equivalent diameter (blue smallest, yellow, red largest)" +
                            std::string(r.inclusion_threshold ? ", inclusions magenta" : "") + ", inside the translucent part"};
        progress.advance();
        files.render_seconds = seconds_since(t0);
    }

    t0 = std::chrono::steady_clock::now();
    report::HtmlReport page("voxray porosity: " + fs::path(in.volume_path).filename().string());
    std::ostringstream summary;
    summary << r.pores.size() << " pore(s), " << fmt(r.pore_volume_mm3, 5) << " mm³: porosity " << percent(r.porosity)
            << " of the part (" << fmt(r.part_volume_mm3, 6) << " mm³)";
    if (r.inclusion_threshold) summary << "; " << r.inclusions.size() << " inclusion(s), " << fmt(r.inclusion_volume_mm3, 5) << " mm³";
    summary << ".";
    if (r.pass) page.verdict(*r.pass, summary.str() + " Limit: " + percent(*in.options.max_porosity) + ".");
    else page.paragraph(summary.str() + " (No limit given: --max-porosity gives a verdict.)");
    page.heading("Summary");
    const Vec3i d = volume.dims();
    std::vector<std::vector<std::string>> rows = {
        {"volume", in.volume_path + " (" + std::to_string(d.x) + " × " + std::to_string(d.y) + " × " + std::to_string(d.z) +
                       " voxels of " + fmt(r.voxel_volume_mm3, 4) + " mm³)"},
        {"iso value (void | material)", fmt(phys(r.iso), 6) + " — " + r.iso_how},
        {"reconstruction", r.reconstruction + ", mixed cells supersampled " + std::to_string(in.options.subsamples) + "³"},
        {"connectivity", "6 (face-adjacent voxels)"},
        {"minimum size", fmt(r.min_volume_mm3, 4) + " mm³ (" + fmt(r.min_volume_mm3 / r.voxel_volume_mm3, 4) + " voxels)"},
        {"pores", std::to_string(r.pores.size())},
        {"pore volume", fmt(r.pore_volume_mm3, 6) + " mm³"},
        {"porosity", percent(r.porosity)},
        {"part volume (material + enclosed voids)", fmt(r.part_volume_mm3, 7) + " mm³"},
        {"material volume", fmt(r.material_volume_mm3, 7) + " mm³"},
        {"voids under the minimum size", std::to_string(r.small_voids) + ", " + fmt(r.small_void_volume_mm3, 4) + " mm³"},
        {"void regions open to the outside", std::to_string(r.open_voids)}};
    if (r.inclusion_threshold) {
        rows.push_back({"inclusion threshold", fmt(phys(*r.inclusion_threshold), 6)});
        rows.push_back({"inclusions", std::to_string(r.inclusions.size()) + ", " + fmt(r.inclusion_volume_mm3, 6) + " mm³"});
        rows.push_back({"inclusions under the minimum size", std::to_string(r.small_inclusions)});
    }
    rows.push_back({"command", in.command_line});
    page.table({"", "value"}, rows);

    // Pore-size histogram (equivalent diameter).
    if (!r.pores.empty()) {
        report::HistogramChart h;
        const int bins = std::clamp(int(std::sqrt(double(r.pores.size()))) + 4, 5, 40);
        const double lo = 0, hi = dmax * 1.05;
        for (int i = 0; i <= bins; ++i) h.edges.push_back(lo + (hi - lo) * i / bins);
        h.counts.assign(size_t(bins), 0.0);
        for (const PoreMeasure& p : r.pores)
            h.counts[size_t(std::clamp(int((p.equivalent_diameter_mm - lo) / (hi - lo) * bins), 0, bins - 1))] += 1;
        for (int i = 0; i < bins; ++i) {
            const double c = 0.5 * (h.edges[size_t(i)] + h.edges[size_t(i + 1)]);
            const float u = float(std::clamp((c - dmin) / (dmax - dmin), 0.0, 1.0));
            const Vec3f col = u < 0.5f ? glm::mix(kSmall, kMid, 2 * u) : glm::mix(kMid, kLarge, 2 * u - 1);
            h.bin_colours.push_back(css_rgb(srgb(col)));
        }
        h.title = "Pore sizes";
        h.x_label = "equivalent diameter (6V/π)^(1/3), mm";
        h.y_label = "pores";
        page.heading("Pore sizes");
        page.svg(report::svg_histogram(h), "Coloured as in the render.");
    }
    if (!render_image.png.empty()) page.image(render_image);

    auto pore_table = [&](const char* title, const std::vector<PoreMeasure>& ps, const char* none) {
        page.heading(title);
        if (ps.empty()) {
            page.paragraph(none);
            return;
        }
        std::vector<std::vector<std::string>> t;
        for (size_t n = 0; n < ps.size() && n < 25; ++n) {
            const PoreMeasure& p = ps[n];
            t.push_back({std::to_string(p.id), fmt(p.volume_mm3, 5), fmt(p.equivalent_diameter_mm, 4), fmt(p.sphericity, 3),
                         point_text(p.centroid),
                         fmt(p.distance_to_surface_mm, 4), std::to_string(p.voxels)});
        }
        page.table({"#", "volume (mm³)", "diameter (mm)", "sphericity", "centroid (mm)", "to surface (mm)", "voxels"}, t,
                   ps.size() > 25 ? "The 25 largest of " + std::to_string(ps.size()) + "; every one is in pores.csv."
                                  : std::string("Largest first."));
    };
    pore_table("Largest pores", r.pores, "No enclosed void reaches the minimum size.");
    if (r.inclusion_threshold) pore_table("Largest inclusions", r.inclusions, "No region above the threshold reaches the minimum size.");
    page.paragraph("Definitions: a pore is a 6-connected region at or below the iso value that no path of such voxels joins "
                   "to the grid's faces; its volume is that of the reconstructed field below the iso value (sub-voxel); "
                   "equivalent diameter (6V/π)^(1/3); sphericity π^(1/3)(6V)^(2/3)/A with A the area of its own iso-surface; "
                   "distance to surface from the centroid to the part's outer surface. Porosity = pore volume / (material + "
                   "enclosed voids). See docs/porosity.md.");
    if (!r.notes.empty()) {
        page.heading("Notes");
        for (const std::string& n : r.notes) page.paragraph(n);
    }
    page.paragraph("Files: report.json (every figure), pores.csv (one row per pore and inclusion), pore_size.nrrd (the "
                   "render's size field), render.png.");
    page.write(path("report.html"));
    files.written.push_back(path("report.html"));
    progress.advance();
    progress.finish();
    files.write_seconds += seconds_since(t0);
    return files;
}

}  // namespace voxray
