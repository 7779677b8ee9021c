// Arcs as chords for the cutting simulation: the fewest points, evenly spaced in angle, that keep
// each chord's sagitta within the tolerance. An I/J/K arc may end up to its radius tolerance off
// the start radius; the radius then goes linearly from start to end, so the last point is the
// programmed end exactly.
#include <cmath>

#include "gcode_detail.h"
#include "voxray/core/error.h"

namespace voxray::mill {
using namespace gcode_detail;

namespace {

bool is_arc(const Move& m) { return m.kind == MoveKind::arc_cw || m.kind == MoveKind::arc_ccw; }

void check_arc(const Move& arc, double chord_tolerance) {
    const std::string where = "line " + std::to_string(arc.line) + ": ";
    if (!is_arc(arc)) throw Error(where + "arc_points needs an arc, got a " + to_string(arc.kind) + " move");
    if (!(chord_tolerance > 0.0) || !std::isfinite(chord_tolerance))
        throw Error(where + "the chord tolerance must be a number > 0 mm, got " + std::to_string(chord_tolerance));
    if (!std::isfinite(arc.sweep)) throw Error(where + "the arc's sweep is not a number");
}

}  // namespace

double gcode_detail::arc_end_radius(const Move& arc) {
    const PlaneAxes p = plane_axes(arc.plane);
    return std::hypot(arc.to[p.u] - arc.centre[p.u], arc.to[p.v] - arc.centre[p.v]);
}

double arc_radius(const Move& arc) {
    const PlaneAxes p = plane_axes(arc.plane);
    return std::hypot(arc.from[p.u] - arc.centre[p.u], arc.from[p.v] - arc.centre[p.v]);
}

double arc_length(const Move& arc) {
    const PlaneAxes p = plane_axes(arc.plane);
    const double around = 0.5 * (arc_radius(arc) + arc_end_radius(arc)) * std::abs(arc.sweep);
    return std::hypot(around, arc.to[p.n] - arc.from[p.n]);
}

size_t arc_chord_count(const Move& arc, double chord_tolerance) {
    check_arc(arc, chord_tolerance);
    const double r = std::max(arc_radius(arc), arc_end_radius(arc));
    if (!(r > 0.0)) return 1;
    const double phi_max = std::min(kPi, 2.0 * std::acos(std::max(-1.0, 1.0 - chord_tolerance / r)));
    const double count = std::max(1.0, std::ceil(std::abs(arc.sweep) / phi_max));
    if (!(count <= double(kMaxArcChords)))
        throw Error("line " + std::to_string(arc.line) + ": the arc of radius " + std::to_string(r) + " mm needs " +
                    std::to_string(count) + " chords at a tolerance of " + std::to_string(chord_tolerance) +
                    " mm; at most " + std::to_string(kMaxArcChords) + " are made (raise the tolerance)");
    return size_t(count);
}

std::vector<Vec3d> arc_points(const Move& arc, double chord_tolerance) {
    const size_t n = arc_chord_count(arc, chord_tolerance);
    const PlaneAxes p = plane_axes(arc.plane);
    const double r0 = arc_radius(arc), r1 = arc_end_radius(arc);
    const double a0 = std::atan2(arc.from[p.v] - arc.centre[p.v], arc.from[p.u] - arc.centre[p.u]);
    std::vector<Vec3d> points(n);
    for (size_t i = 1; i < n; ++i) {
        const double t = double(i) / double(n);
        const double angle = a0 + arc.sweep * t, r = r0 + (r1 - r0) * t;
        Vec3d& q = points[i - 1];
        q[p.u] = arc.centre[p.u] + r * std::cos(angle);
        q[p.v] = arc.centre[p.v] + r * std::sin(angle);
        q[p.n] = arc.from[p.n] + (arc.to[p.n] - arc.from[p.n]) * t;
    }
    points[n - 1] = arc.to;
    return points;
}

}  // namespace voxray::mill
