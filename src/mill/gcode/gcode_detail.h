// Internal to the G-code reader: the axes of the arc planes, the table of G and M codes, and the
// summary of a program's moves.
#pragma once

#include <string>

#include "voxray/mill/gcode/gcode.h"

namespace voxray::mill::gcode_detail {

// (u, v) span the plane and n = u x v is its normal, so counter-clockwise (G3) is a positive
// turn about n as RS274/NGC defines it: G17 (X, Y; Z), G18 (Z, X; Y), G19 (Y, Z; X).
struct PlaneAxes {
    int u, v, n;  // indices into Vec3d
};

inline PlaneAxes plane_axes(int plane) {
    if (plane == 18) return {2, 0, 1};
    if (plane == 19) return {1, 2, 0};
    return {0, 1, 2};
}

// Codes are ten times their number, so G90.1 is 901 and G0 and G00 are both 0.
// The modal group of an accepted G code (two codes of one group may not share a line), or -1.
int g_group(int code10);
// The group of an accepted M code, or -1.
int m_group(int code10);
// "G41 is not supported (cutter radius compensation); accepted: G0 G1 ..." for a code with no
// group.
std::string unsupported_g(int code10);
std::string unsupported_m(int code10);
// "G90.1", "M30".
std::string code_name(char letter, int code10);

// The distance of an arc's end from its centre, in the plane (arc_radius is the start's).
double arc_end_radius(const Move& arc);

// Fills the counts, lengths and bounds of a program from its moves.
void summarize(GcodeProgram& program);

}  // namespace voxray::mill::gcode_detail
