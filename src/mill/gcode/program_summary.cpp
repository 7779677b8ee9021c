// Counts, path lengths and the bounding box of a program's moves. An arc's box holds the points
// where it crosses the plane's axis directions, not only its end points.
#include <cmath>

#include "gcode_detail.h"

namespace voxray::mill::gcode_detail {
namespace {

void expand(GcodeProgram& program, const Vec3d& q) {
    program.bounds_lo = glm::min(program.bounds_lo, q);
    program.bounds_hi = glm::max(program.bounds_hi, q);
}

// The quarter-turn points (angle 0, pi/2, pi, 3 pi/2 about the centre) the arc passes.
void expand_by_arc_extremes(GcodeProgram& program, const Move& arc) {
    const PlaneAxes p = plane_axes(arc.plane);
    const double r0 = arc_radius(arc);
    const double r1 = arc_end_radius(arc);
    const double a0 = std::atan2(arc.from[p.v] - arc.centre[p.v], arc.from[p.u] - arc.centre[p.u]);
    const double turn = std::abs(arc.sweep);
    if (!(turn > 0.0)) return;
    for (int k = 0; k < 4; ++k) {
        const double quarter = 0.5 * kPi * k;
        double d = arc.sweep > 0 ? quarter - a0 : a0 - quarter;  // the angle to it along the arc
        d = std::fmod(d, 2.0 * kPi);
        if (d < 0) d += 2.0 * kPi;
        if (d > turn) continue;
        const double t = d / turn, r = r0 + (r1 - r0) * t;
        Vec3d q;
        q[p.u] = arc.centre[p.u] + r * std::cos(quarter);
        q[p.v] = arc.centre[p.v] + r * std::sin(quarter);
        q[p.n] = arc.from[p.n] + (arc.to[p.n] - arc.from[p.n]) * t;
        expand(program, q);
    }
}

}  // namespace

void summarize(GcodeProgram& program) {
    for (const Move& m : program.moves) {
        expand(program, m.from);
        expand(program, m.to);
        switch (m.kind) {
            case MoveKind::rapid:
                ++program.rapid_count;
                program.rapid_length += glm::length(m.to - m.from);
                break;
            case MoveKind::linear:
                ++program.linear_count;
                program.cut_length += glm::length(m.to - m.from);
                break;
            case MoveKind::arc_cw:
            case MoveKind::arc_ccw:
                ++program.arc_count;
                program.cut_length += arc_length(m);
                expand_by_arc_extremes(program, m);
                break;
        }
    }
}

}  // namespace voxray::mill::gcode_detail
