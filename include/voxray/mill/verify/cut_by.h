// Which tool made each machined face (issue 8: "colour by tool or by operation"): for every
// vertex of the part's surface, the point of the stock's surface above it (the vertex moved by
// its residue thickness along the normal) is matched to the last move, in program order, whose
// cutter sweep passes through it (|swept distance| <= half a voxel) other than at its start (the
// tool standing where the previous move left it cuts nothing new: a retract does not make the
// floor it leaves). Faces no move reaches are
// the raw stock's own (uncut). An operation is the run of moves between two tool changes.
//
// Moves are found through a uniform grid of cells over their sweeps' bounding boxes, so a query
// tests the few moves near it, latest first.
#pragma once

#include <vector>

#include "voxray/mill/cutting/tool_table.h"
#include "voxray/mill/gcode/gcode.h"
#include "voxray/mill/verify/verify.h"

namespace voxray::mill {

struct CutBy {
    std::vector<int> vertex_tool;       // tool number; 0 = uncut stock face (or no stock there)
    std::vector<int> vertex_operation;  // 1-based operation; 0 = uncut
    std::vector<int> vertex_line;       // the G-code line of the move; 0 = uncut
    std::vector<int> tools;             // the tools in order of first use
};

CutBy cut_by(const VerifyResult& verify, const GcodeProgram& program, const ToolTable& tools, double chord_tolerance,
             double voxel);

}  // namespace voxray::mill
