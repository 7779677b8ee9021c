// What `voxray mill` simulates, as a scene file says it: the [mill] table (program, stock, part,
// voxel size, tolerances) and the [[tool]] tables, beside the ordinary scene sections that
// describe the part ([[csg]] or [[mesh]]) and how the report renders it (camera, lights, film).
//
//     [mill]
//     gcode = "pocket-boss.nc"        # resolved against the scene file's folder
//     part = "bracket"                # the name of a [[csg]] or [[mesh]] of this scene
//     voxel = 0.1                     # mm, the stock's voxel size
//     allowance = 0.0                 # mm of stock the program is meant to leave on the part
//     tolerance = 0.1                 # mm, the band around the allowance that counts as on size
//     chord_tolerance = 0.01          # mm, arcs as chords (default: voxel / 10)
//     skip_unsupported = false        # G-code lines the reader cannot take become warnings
//     work_offsets = { G54 = [0, 0, 0] }
//     colour_by = "deviation"         # the report's part views: "deviation" | "tool" | "operation"
//     start = [30, 20, 10]            # the tool tip before the first move (default: 10 mm above
//                                     # the middle of the stock's top)
//     [mill.stock]
//     box = { min = [0, 0, -20], max = [60, 40, 0] }     # or
//     cylinder = { base = [30, 20, -20], radius = 25, height = 20 }    # or
//     object = "casting"                                 # a closed [[mesh]] or [[csg]] of the scene
//
// Errors cite file:line:col with a did-you-mean (scene::TableReader).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "voxray/mill/cutting/tool_table.h"
#include "voxray/scene/scene_desc.h"

namespace voxray::mill {

enum class StockShape { box, cylinder, object };

struct StockDesc {
    StockShape shape = StockShape::box;
    Vec3d lo{0.0}, hi{0.0};  // box
    Vec3d base{0.0};         // cylinder along +z: base centre, radius, height
    double radius = 0.0, height = 0.0;
    std::string object;      // a [[mesh]] or [[csg]] name (a casting, a previous operation's result)
    SourceLoc loc;
    // The box around a box or cylinder stock, mm (an object's is known once it is voxelized).
    Vec3d bounds_lo() const;
    Vec3d bounds_hi() const;
};

struct MillJob {
    std::string path;          // the scene file
    std::string gcode;         // resolved path of the program
    SourceLoc gcode_loc;
    std::string part;          // the [[csg]] or [[mesh]] that is the nominal part
    SourceLoc part_loc;
    StockDesc stock;
    double voxel = 0.1;
    double allowance = 0.0;
    double tolerance = 0.1;
    double chord_tolerance = 0.0;  // 0: voxel / 10
    bool skip_unsupported = false;
    std::map<int, Vec3d> work_offsets;  // 54..59
    std::optional<Vec3d> start;         // the tip before the first move; absent: above the stock
    std::string colour_by = "deviation";  // the report's part views: deviation, tool or operation
    ToolTable tools;
    SceneDesc scene;           // the part, camera, lights, film: what the report renders

    double chords() const { return chord_tolerance > 0.0 ? chord_tolerance : voxel / 10.0; }
};

// Reads a mill scene (its tool table may be empty: a caller may give one of its own; run_mill
// refuses an empty one). `overrides` are --set key=value strings, as for render (mill.voxel=0.2).
MillJob load_mill_job(const std::string& path, const std::vector<std::string>& overrides = {});
MillJob parse_mill_job(const std::string& text, const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace voxray::mill
