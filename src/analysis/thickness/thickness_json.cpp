// report.json of `voxray thickness` (thickness_report.h): every figure, also what --json prints.
#include <cmath>

#include <nlohmann/json.hpp>

#include "voxray/analysis/thickness/thickness_report.h"

namespace voxray {

namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json vec(const Vec3d& p) { return {p.x, p.y, p.z}; }

nlohmann::json stats_json(const ThicknessStats& s) {
    return {{"face_points", s.points},
            {"with_data", s.with_data},
            {"area_mm2", s.area_mm2},
            {"no_data_area_mm2", s.no_data_area_mm2},
            {"min_mm", num(s.min)},
            {"max_mm", num(s.max)},
            {"mean_mm", num(s.mean)},
            {"stddev_mm", num(s.stddev)},
            {"percentiles_mm", {{"p1", num(s.p1)}, {"p5", num(s.p5)}, {"p50", num(s.p50)}, {"p95", num(s.p95)}, {"p99", num(s.p99)}}},
            {"thin_fraction", s.thin_fraction}};
}

}  // namespace

std::string thickness_json(const ThicknessResult& r, const ThicknessReportInputs& in) {
    const ThicknessOptions& o = in.options;
    nlohmann::json j;
    j["input"] = in.input_path;
    j["kind"] = r.source_kind;
    j["command"] = in.command_line;
    j["method"] = thickness_method_name(o.method);
    j["both_methods"] = o.both_methods;
    j["min_wall_mm"] = o.min_wall_mm ? nlohmann::json(*o.min_wall_mm) : nlohmann::json();
    j["verdict"] = r.pass ? nlohmann::json(*r.pass ? "pass" : "fail") : nlohmann::json();
    if (r.source_kind == "volume") {
        j["iso"] = {{"value", r.iso * in.value_slope + in.value_intercept}, {"stored_value", r.iso}, {"how", r.iso_how},
                    {"material", o.material_above ? "above" : "below"}};
        j["voxel_mm"] = r.voxel_mm;
        j["reconstruction"] = name_of(o.sampling.reconstruction);
        j["iso_surface"] = {{"triangles", r.iso_stats.triangles}, {"vertices", r.iso_stats.vertices},
                            {"projected_vertices", r.iso_stats.projected}, {"cap_vertices", r.iso_stats.cap_vertices}};
    }
    j["surface"] = {{"triangles", r.surface.triangles.size()}, {"vertices", r.surface.positions.size()}, {"area_mm2", r.area_mm2}};
    j["samples_per_mm2"] = r.samples_per_mm2;
    j["max_opening_deg"] = o.max_opening_deg;
    j["seed"] = o.seed;
    size_t vertices = 0;
    for (const ThicknessPoint& p : r.points) vertices += p.vertex >= 0;
    j["points"] = {{"vertex_points", vertices}, {"face_points", r.points.size() - vertices}};
    j["ray"] = stats_json(r.ray_stats);
    j["sphere"] = stats_json(r.sphere_stats);
    for (const char* m : {"ray", "sphere"}) {
        const auto [v, at] = thickness_minimum(r, std::string(m) == "ray" ? r.ray : r.sphere);
        j[m]["minimum_mm"] = num(v);
        j[m]["minimum_at_mm"] = vec(at);
    }
    j["sphere"]["edge_stops"] = r.edge_stops;
    j["sphere"]["own_side_stops"] = r.own_side_stops;
    j["sphere"]["mean_shrinks"] = r.mean_shrinks;
    j["minimum_mm"] = num(r.min_mm);
    j["minimum_at_mm"] = vec(r.min_at);
    nlohmann::json regions = nlohmann::json::array();
    for (const ThinRegion& g : r.regions)
        regions.push_back({{"area_mm2", g.area_mm2}, {"min_mm", g.min_mm}, {"min_at_mm", vec(g.min_at)},
                           {"centre_mm", vec(g.centre)}, {"triangles", g.triangles}, {"points", g.points}});
    j["thin_regions"] = regions;
    j["thin_regions_total"] = r.total_regions;
    j["notes"] = r.notes;
    j["seconds"] = {{"iso_surface", r.seconds.iso}, {"bvh", r.seconds.bvh}, {"points", r.seconds.points},
                    {"measure", r.seconds.measure}, {"statistics", r.seconds.statistics}, {"regions", r.seconds.regions}};
    return j.dump(2);
}

}  // namespace voxray
