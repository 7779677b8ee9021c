// Running a program on the stock: see voxray/mill/simulate/simulate.h.
#include "voxray/mill/simulate/simulate.h"

#include <chrono>

#include "voxray/core/error.h"
#include "voxray/core/progress.h"

namespace voxray::mill {

const char* to_string(MillEvent::Kind kind) {
    switch (kind) {
    case MillEvent::Kind::rapid_cut: return "rapid cuts material";
    case MillEvent::Kind::collision: return "shank or holder touches material";
    }
    return "?";
}

namespace {

// Moves before the first M6 use the tool the program loads first (it is in the spindle when
// the program starts: the usual set-up); a table of one tool serves every move.
const Tool& tool_of(const GcodeProgram& program, const ToolTable& tools, const Move& m) {
    if (tools.tools.size() == 1 && (m.tool == 0 || m.tool == tools.tools.front().number)) return tools.tools.front();
    const int number = m.tool != 0 ? m.tool : program.tool_changes.empty() ? 0 : program.tool_changes.front();
    if (const Tool* t = tools.find(number)) return *t;
    if (number == 0)
        throw Error(program.file + ":" + std::to_string(m.line) + ": the program changes no tool (T.. M6) and the tool table has " +
                    std::to_string(tools.tools.size()) + " tools: which one is in the spindle?");
    throw Error(program.file + ":" + std::to_string(m.line) + ": T" + std::to_string(number) + " is not in the tool table");
}

ToolUse& use_of(SimulateResult& r, int tool) {
    for (ToolUse& u : r.tools)
        if (u.tool == tool) return u;
    r.tools.push_back(ToolUse{tool, 0, 0.0});
    return r.tools.back();
}

}  // namespace

SimulateResult simulate(const GcodeProgram& program, const ToolTable& tools, Stock& stock, const SimulateOptions& options) {
    SimulateResult result;
    result.moves_total = program.moves.size();
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress("mill", program.moves.size(), "moves", options.quiet);
    std::vector<Vec3d> points;
    for (const Move& m : program.moves) {
        if (options.cancel && options.cancel->load()) {
            result.cancelled = true;
            break;
        }
        const Tool& tool = tool_of(program, tools, m);
        points.clear();
        if (m.kind == MoveKind::arc_cw || m.kind == MoveKind::arc_ccw) points = arc_points(m, options.chord_tolerance);
        else points.push_back(m.to);
        double removed = 0.0;
        CollisionStats shank;  // the shank's and holder's overlap with material, summed over the chords
        Vec3d a = m.from;
        for (const Vec3d& b : points) {
            const CollisionStats c = stock.collision(tool, a, b);
            shank.volume_mm3 += c.volume_mm3;
            shank.voxels += c.voxels;
            const CutStats cut = stock.cut(tool, a, b);
            result.work.add(cut);
            removed += cut.removed_mm3;
            ++result.segments;
            a = b;
        }
        if (shank.any())
            result.events.push_back(MillEvent{MillEvent::Kind::collision, m.line, tool.number, shank.volume_mm3});
        if (m.kind == MoveKind::rapid && removed > options.rapid_cut_threshold_mm3)
            result.events.push_back(MillEvent{MillEvent::Kind::rapid_cut, m.line, tool.number, removed});
        ToolUse& use = use_of(result, tool.number);
        ++use.moves;
        use.removed_mm3 += removed;
        result.removed_mm3 += removed;
        result.last_line = m.line;
        ++result.moves_done;
        progress.advance();
    }
    progress.finish();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace voxray::mill
