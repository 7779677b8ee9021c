// The analytic CSG primitives, in their object space and in double: each gives the spans of a
// line o + t d (d not normalised: t is the caller's world t) over the whole line, -inf..inf.
// Normals are outward and not necessarily unit (CsgSolid transforms and normalises them).
// One file per primitive: <name>.cpp holds its spans, bounds and validation.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "voxray/csg/csg_tree.h"

namespace voxray::csg {

struct LineD {
    Vec3d o{0.0};
    Vec3d d{0.0, 0.0, 1.0};
};

struct HitD {
    double t = 0.0;
    Vec3d normal{0.0};
};

struct SpanD {
    HitD enter, exit;
};

// At most two spans: every primitive is convex except the torus, which a line crosses twice.
struct PrimSpans {
    SpanD s[2];
    int n = 0;
    void add(const HitD& enter, const HitD& exit) {
        if (n < 2 && enter.t < exit.t) s[n++] = SpanD{enter, exit};  // the tangent rule: empty spans are no hit
    }
};

struct BoxD {
    Vec3d lo{-std::numeric_limits<double>::infinity()};
    Vec3d hi{std::numeric_limits<double>::infinity()};
};

// A primitive's parameter that is out of range: which key (as the scene spells it) and why,
// with the value, e.g. {"radius", "must be > 0, got -1"}.
struct Invalid {
    const char* key;
    std::string message;
};

void spans(const CsgSphere& p, const LineD& l, PrimSpans& out);
void spans(const CsgBox& p, const LineD& l, PrimSpans& out);
void spans(const CsgCylinder& p, const LineD& l, PrimSpans& out);
void spans(const CsgCone& p, const LineD& l, PrimSpans& out);
void spans(const CsgTorus& p, const LineD& l, PrimSpans& out);
void spans(const CsgHalfSpace& p, const LineD& l, PrimSpans& out);

BoxD bounds(const CsgSphere& p);
BoxD bounds(const CsgBox& p);
BoxD bounds(const CsgCylinder& p);
BoxD bounds(const CsgCone& p);
BoxD bounds(const CsgTorus& p);
BoxD bounds(const CsgHalfSpace& p);  // the whole space

std::optional<Invalid> validate(const CsgSphere& p);
std::optional<Invalid> validate(const CsgBox& p);
std::optional<Invalid> validate(const CsgCylinder& p);
std::optional<Invalid> validate(const CsgCone& p);
std::optional<Invalid> validate(const CsgTorus& p);
std::optional<Invalid> validate(const CsgHalfSpace& p);

// The roots of a t^2 + 2 b t + c in ascending order, by the cancellation-free form
// q = -(b + sign(b) sqrt(disc)); false when disc <= 0 (a tangent line is no hit) or a == 0.
inline bool solve_quadratic(double a, double b, double disc, double c, double& t0, double& t1) {
    if (!(disc > 0.0) || a == 0.0) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    t0 = q / a;
    t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// The part of the line between the planes through p0 and p1 normal to u (unit, pointing from
// p0's plane to p1's): [enter, exit] with the normals -u and +u of the plane each end lies on.
// Each end is measured from its own plane, so a cap and a box face in the same plane give the
// same t. False when the line is parallel and outside (parallel and inside gives -inf..inf).
inline bool slab(const Vec3d& p0, const Vec3d& p1, const Vec3d& u, const LineD& l, HitD& enter, HitD& exit) {
    const double dn = glm::dot(l.d, u);
    const double s0 = glm::dot(p0 - l.o, u), s1 = glm::dot(p1 - l.o, u);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (dn == 0.0) {
        enter = HitD{-inf, Vec3d(0.0)};
        exit = HitD{inf, Vec3d(0.0)};
        return s0 <= 0.0 && s1 >= 0.0;  // a line in a face's plane counts as inside (closed solids)
    }
    const double ta = s0 / dn, tb = s1 / dn;
    enter = dn > 0.0 ? HitD{ta, -u} : HitD{tb, u};
    exit = dn > 0.0 ? HitD{tb, u} : HitD{ta, -u};
    return true;
}

// Narrows [enter, exit] to its overlap with [e, x]; the later entry and the earlier exit win
// (on a tie, the one already there: an edge takes the first face's normal).
inline void clip(HitD& enter, HitD& exit, const HitD& e, const HitD& x) {
    if (e.t > enter.t) enter = e;
    if (x.t < exit.t) exit = x;
}

inline std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
inline std::string vec(const Vec3f& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

}  // namespace voxray::csg
