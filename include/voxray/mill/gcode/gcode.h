// The G-code reader of `voxray mill` (issue 8): the subset CAM post-processors emit for 3-axis
// milling (LinuxCNC, Fanuc, Haas, grbl style), read into a list of moves in millimetres.
// docs/gcode.md is the user's reference: accepted words, modal rules, units, errors and the
// chord tolerance of arc_points.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray::mill {

enum class MoveKind { rapid, linear, arc_cw, arc_ccw };

const char* to_string(MoveKind kind);  // "rapid", "linear", "arc_cw", "arc_ccw"

// One motion of the tool. Positions are the programmed tool tip (the control point; no tool
// length or radius is applied) in millimetres, in the frame the work offsets are given in:
// program coordinates plus the offset of the active work system (G54..G59). With no offsets
// that frame is the program's own.
struct Move {
    MoveKind kind = MoveKind::linear;
    Vec3d from{0.0}, to{0.0};
    // Arcs only: the centre, in the arc's plane, at from's height along the plane's normal.
    Vec3d centre{0.0};
    // Arcs only: the signed angle swept, radians, positive counter-clockwise about the plane's
    // normal (+Z for G17, +Y for G18, +X for G19); 2*pi in magnitude for a full circle. The
    // coordinate along the normal goes linearly from from to to (a helix when they differ).
    double sweep = 0.0;
    int plane = 17;         // 17 (XY), 18 (ZX), 19 (YZ): the plane of an arc, the active one otherwise
    double feed = 0.0;      // mm/min (0 before any F); rapids carry it too but move at machine speed
    double spindle = 0.0;   // rpm while the spindle turns (M3 or M4), 0 when stopped (M5, start)
    int tool = 0;           // the active tool number: the T of the last M6, 0 before any
    int length_offset = 0;  // the H of the active G43 (0 without G43, or after G49); recorded only
    int line = 0;           // 1-based source line, for messages ("part.nc:120: rapid cuts material")
};

struct GcodeOptions {
    // Lines with an error become warnings ("file:line:col: ...; line skipped") and are skipped
    // whole (their modal changes too); otherwise the first error throws voxray::Error.
    bool skip_unsupported = false;
    // Work offsets by number 54..59 (G54..G59): where each work system's origin lies in the
    // output frame, mm. A work system not listed has a zero offset. G53 moves use the output
    // frame directly (machine coordinates).
    std::map<int, Vec3d> work_offsets;
    // Where the tool is before the first move, mm, output frame.
    Vec3d start{0.0};
};

// The first kGcodeMaxWarnings warnings are kept; the rest are counted (warnings_dropped).
constexpr size_t kGcodeMaxWarnings = 1000;
constexpr size_t kGcodeMaxTextBytes = size_t(64) << 20;  // 64 MiB of program text
constexpr size_t kGcodeMaxLineChars = 4096;              // characters on one line, without '\n'
constexpr size_t kGcodeMaxMoves = 10'000'000;            // about 1.3 GB of moves

struct GcodeProgram {
    std::string file;               // as given to the reader, used in every message
    std::vector<Move> moves;        // in program order; lines without motion add none
    std::vector<std::string> warnings;  // "file:line:col: what; line skipped" (skip_unsupported)
    size_t warnings_dropped = 0;    // warnings beyond kGcodeMaxWarnings, counted only
    std::vector<int> tool_changes;  // the tool number of each M6, in program order
    int lines = 0;                  // source lines read (up to and including M2/M30)
    int end_line = 0;               // the line of M2/M30, 0 when the program has none
    size_t rapid_count = 0, linear_count = 0, arc_count = 0;
    double rapid_length = 0.0;      // mm travelled by G0 moves
    double cut_length = 0.0;        // mm travelled by G1/G2/G3 moves (arcs along the helix)
    // The box around every position the tool tip passes through (arcs included, not only their
    // end points); empty (lo > hi) when there are no moves.
    Vec3d bounds_lo{std::numeric_limits<double>::infinity()};
    Vec3d bounds_hi{-std::numeric_limits<double>::infinity()};
};

// Reads program text. `file` names it in messages. Throws voxray::Error
// ("file:line:col: what is wrong") on the first error unless options.skip_unsupported.
GcodeProgram parse_gcode(const std::string& text, const std::string& file, const GcodeOptions& options = {});

// Reads a file (at most kGcodeMaxTextBytes) and parses it with `path` in messages.
GcodeProgram read_gcode_file(const std::string& path, const GcodeOptions& options = {});

// The radius of an arc move (from its start) and its length along the helix, mm.
double arc_radius(const Move& arc);
double arc_length(const Move& arc);

// An arc as chords: the points along it, from excluded, to included (exactly), evenly spaced in
// angle, as few as keep every chord within `chord_tolerance` mm of the true arc (its sagitta
// r*(1 - cos(phi/2)) <= tolerance for the angle phi each chord spans), and at least one per half
// turn. The count is ceil(|sweep| / phi_max) with phi_max = min(pi, 2*acos(1 - tolerance/r)).
// Helical arcs advance along the normal in proportion to the angle. Throws voxray::Error for a
// tolerance that is not > 0, a move that is not an arc, or more than kMaxArcChords chords.
constexpr size_t kMaxArcChords = 1'000'000;
std::vector<Vec3d> arc_points(const Move& arc, double chord_tolerance);

// The number of chords arc_points gives, without making them.
size_t arc_chord_count(const Move& arc, double chord_tolerance);

}  // namespace voxray::mill
