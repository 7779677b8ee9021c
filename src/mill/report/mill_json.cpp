// report.json of a mill run: see voxray/mill/report/mill_report.h.
#include <map>

#include "voxray/mill/report/mill_report.h"

namespace voxray::mill {

namespace {

nlohmann::json region_json(const MillRegion& r) {
    return {{"type", r.patch.excess ? "residue" : "gouge"}, {"zone", zone_name(r.zone)},
            {"area_mm2", r.patch.area_mm2}, {"deviation_mm", r.patch.extreme_mm},
            {"at", {r.patch.extreme_at.x, r.patch.extreme_at.y, r.patch.extreme_at.z}},
            {"centre", {r.patch.centre.x, r.patch.centre.y, r.patch.centre.z}}, {"gcode_lines", r.lines}};
}

}  // namespace

nlohmann::json mill_json(const MillJob& job, const MillRun& run) {
    const SimulateResult& s = run.simulation;
    const VerifyResult& v = run.verify;
    nlohmann::json j;
    j["scene"] = job.path;
    j["gcode"] = job.gcode;
    j["verdict"] = mill_passes(run) ? "pass" : "fail";
    j["complete"] = !s.cancelled;
    j["voxel_mm"] = job.voxel;
    j["allowance_mm"] = job.allowance;
    j["tolerance_mm"] = job.tolerance;
    j["chord_tolerance_mm"] = job.chords();
    const Vec3i d = run.stock->geometry().dims;
    j["stock"] = {{"dims", {d.x, d.y, d.z}}, {"memory_mib", double(run.stock->memory_bytes()) / (1 << 20)},
                  {"material_mm3", run.stock->material_volume()}};
    j["program"] = {{"lines", run.program.lines}, {"moves", run.program.moves.size()}, {"rapids", run.program.rapid_count},
                    {"linear", run.program.linear_count}, {"arcs", run.program.arc_count},
                    {"cut_length_mm", run.program.cut_length}, {"rapid_length_mm", run.program.rapid_length},
                    {"warnings", run.warnings}};
    j["simulation"] = {{"moves_done", s.moves_done}, {"segments", s.segments}, {"seconds", s.seconds},
                       {"moves_per_second", s.seconds > 0 ? double(s.moves_done) / s.seconds : 0.0},
                       {"removed_mm3", s.removed_mm3}, {"last_line", s.last_line},
                       {"voxels_visited", s.work.voxels_visited}, {"voxels_evaluated", s.work.voxels_evaluated}};
    j["tools"] = nlohmann::json::array();
    for (const ToolUse& u : s.tools) j["tools"].push_back({{"tool", u.tool}, {"moves", u.moves}, {"removed_mm3", u.removed_mm3}});
    j["events"] = nlohmann::json::array();
    for (const MillEvent& e : s.events)
        j["events"].push_back({{"what", to_string(e.kind)}, {"line", e.line}, {"tool", e.tool}, {"volume_mm3", e.volume_mm3}});
    j["residue"] = {{"volume_mm3", v.residue_volume_mm3}, {"max_thickness_mm", v.max_thickness}, {"regions", v.excess_regions}};
    j["gouges"] = {{"volume_mm3", v.gouge_volume_mm3}, {"max_depth_mm", v.max_gouge_depth}, {"regions", v.gouge_regions}};
    nlohmann::json zones;
    for (int z = -3; z <= 3; ++z) zones[zone_name(z)] = v.zone_area_mm2[z + 3];
    j["zone_area_mm2"] = zones;
    j["surface_area_mm2"] = v.surface_area_mm2;
    j["part_outside_stock"] = {{"area_mm2", v.no_stock_area_mm2}, {"volume_mm3", v.no_stock_volume_mm3}};
    // The part's surface area by the tool that made it (vertex shares of the triangles' areas).
    {
        std::map<std::string, double> by_tool;
        const auto& P = v.part_surface.positions;
        for (const Triangle& t : v.part_surface.triangles) {
            const double a = 0.5 * glm::length(glm::cross(Vec3d(P[t[1]] - P[t[0]]), Vec3d(P[t[2]] - P[t[0]]))) / 3.0;
            for (int k = 0; k < 3; ++k) {
                const int tool = run.cut_by.vertex_tool.empty() ? 0 : run.cut_by.vertex_tool[t[k]];
                by_tool[tool == 0 ? "uncut" : "T" + std::to_string(tool)] += a;
            }
        }
        j["surface_by_tool_mm2"] = by_tool;
    }
    j["regions"] = nlohmann::json::array();
    for (const MillRegion& r : v.regions) j["regions"].push_back(region_json(r));
    j["seconds"] = {{"part", run.seconds_part}, {"simulate", s.seconds}, {"verify", run.seconds_verify}};
    return j;
}

}  // namespace voxray::mill
