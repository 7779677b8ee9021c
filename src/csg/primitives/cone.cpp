// Capped (truncated) cone: radius r0 at p0 to r1 at p1, linear in between; r0 or r1 may be 0.
#include "primitive.h"

namespace voxray::csg {

BoxD disc_hull(const Vec3d& p0, double r0, const Vec3d& p1, double r1);  // cylinder.cpp

void spans(const CsgCone& p, const LineD& l, PrimSpans& out) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const Vec3d p0(p.p0), p1(p.p1);
    const double h = glm::length(p1 - p0);
    const Vec3d u = (p1 - p0) / h;
    const double k = (double(p.r1) - double(p.r0)) / h;  // dr/ds along the axis
    HitD enter, exit;
    if (!slab(p0, p1, u, l, enter, exit)) return;
    // Inside the infinite double cone: f = |x_perp|^2 - (r0 + k s)^2 <= 0, s the axial
    // coordinate from p0. Between the caps r0 + k s >= 0, so there it is the cone itself.
    const Vec3d oc = l.o - p0;
    const double o_par = glm::dot(oc, u), d_par = glm::dot(l.d, u);
    const Vec3d o_perp = oc - o_par * u, d_perp = l.d - d_par * u;
    const double r_o = p.r0 + k * o_par, dr = k * d_par;  // radius at the origin, and its rate
    const double a = glm::dot(d_perp, d_perp) - dr * dr;
    const double b = glm::dot(d_perp, o_perp) - r_o * dr;
    const double c = glm::dot(o_perp, o_perp) - r_o * r_o;
    auto normal = [&](double t) {
        const Vec3d x_perp = o_perp + t * d_perp;
        const double r = r_o + t * dr;
        return x_perp - r * k * u;  // half the gradient of f
    };
    // The set f(t) <= 0 is an interval, the complement of one, or a half-line (a == 0); its
    // piece between the caps is one interval (the solid is convex), hulled if rounding near
    // the apex splits it.
    HitD lo{-inf, Vec3d(0.0)}, hi{inf, Vec3d(0.0)};
    HitD lo2 = hi, hi2 = lo;  // a second piece: (-inf, t0] and [t1, inf) when a < 0
    if (a == 0.0) {
        if (b == 0.0) {
            if (c > 0.0) return;
        } else {
            const double t = -c / (2.0 * b);
            if (b > 0.0) hi = HitD{t, normal(t)};
            else lo = HitD{t, normal(t)};
        }
    } else {
        double t0, t1;
        if (!solve_quadratic(a, b, b * b - a * c, c, t0, t1)) {
            if (a > 0.0) return;  // wholly outside (or tangent)
        } else if (a > 0.0) {
            lo = HitD{t0, normal(t0)};
            hi = HitD{t1, normal(t1)};
        } else {
            hi = HitD{t0, normal(t0)};
            lo2 = HitD{t1, normal(t1)};
            hi2 = HitD{inf, Vec3d(0.0)};
        }
    }
    HitD e1 = enter, x1 = exit, e2 = enter, x2 = exit;
    clip(e1, x1, lo, hi);
    clip(e2, x2, lo2, hi2);
    const bool first = e1.t < x1.t, second = e2.t < x2.t;
    if (first && second) out.add(e1, x2);
    else if (first) out.add(e1, x1);
    else if (second) out.add(e2, x2);
}

BoxD bounds(const CsgCone& p) { return disc_hull(Vec3d(p.p0), p.r0, Vec3d(p.p1), p.r1); }

std::optional<Invalid> validate(const CsgCone& p) {
    if (!(p.r0 >= 0.f) || !std::isfinite(p.r0)) return Invalid{"r0", "must be >= 0, got " + num(p.r0)};
    if (!(p.r1 >= 0.f) || !std::isfinite(p.r1)) return Invalid{"r1", "must be >= 0, got " + num(p.r1)};
    if (p.r0 == 0.f && p.r1 == 0.f) return Invalid{"r1", "r0 and r1 must not both be 0"};
    if (p.p0 == p.p1) return Invalid{"p1", "must differ from p0, got p0 = p1 = " + vec(p.p0)};
    return std::nullopt;
}

}  // namespace voxray::csg
