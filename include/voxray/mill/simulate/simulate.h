// Runs a G-code program on a voxel stock (issue 8 "Simulation"): every move removes the swept
// volume of the active tool's cutter (linear moves in closed form, arcs as chords within the
// job's chord tolerance); before it cuts, the move's shank and holder sweeps are tested against
// the material, and a rapid (G0) that removes material is reported -- each with its G-code line.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/tool_table.h"
#include "voxray/mill/gcode/gcode.h"

namespace voxray::mill {

// Something the machine operator must hear about, at its G-code line.
struct MillEvent {
    enum class Kind { rapid_cut, collision };  // collision: the shank or holder overlaps material
    Kind kind;
    int line = 0;
    int tool = 0;
    double volume_mm3 = 0.0;  // material removed by the rapid / overlapped by the shank or holder
};
const char* to_string(MillEvent::Kind kind);  // "rapid cuts material", "shank or holder touches material"

struct SimulateOptions {
    double chord_tolerance = 0.01;      // mm
    bool quiet = false;                 // no progress line
    const std::atomic<bool>* cancel = nullptr;  // stops between moves (Ctrl-C): the stock keeps what was cut
    // A rapid removing less than this (mm^3) is numerical contact, not a cut.
    double rapid_cut_threshold_mm3 = 1e-3;
};

struct ToolUse {
    int tool = 0;
    size_t moves = 0;
    double removed_mm3 = 0.0;
};

struct SimulateResult {
    size_t moves_done = 0, moves_total = 0;  // program moves (an arc counts once)
    size_t segments = 0;                     // linear cuts made (arcs as chords)
    bool cancelled = false;
    int last_line = 0;                       // the G-code line of the last move simulated
    double seconds = 0.0;
    double removed_mm3 = 0.0;
    CutStats work;                           // summed over all cuts
    std::vector<MillEvent> events;
    std::vector<ToolUse> tools;              // per tool, in order of first use
};

// Throws voxray::Error "gcode:line: T<n> is not in the tool table" for a move with an unknown
// tool. Moves before the first M6 use the tool the program loads first (or the only tool of a
// one-tool table).
SimulateResult simulate(const GcodeProgram& program, const ToolTable& tools, Stock& stock, const SimulateOptions& options);

}  // namespace voxray::mill
