// Capped cylinder of radius r around the segment p0 -> p1 (POV-Ray's cylinder).
#include "primitive.h"

namespace voxray::csg {

void spans(const CsgCylinder& p, const LineD& l, PrimSpans& out) {
    const Vec3d p0(p.p0), p1(p.p1);
    const Vec3d u = glm::normalize(p1 - p0);
    const double r = p.radius;
    HitD enter, exit;
    if (!slab(p0, p1, u, l, enter, exit)) return;
    // The side: the components across the axis of the origin (from p0) and the direction.
    const Vec3d oc = l.o - p0;
    const Vec3d o_perp = oc - glm::dot(oc, u) * u;
    const Vec3d d_perp = l.d - glm::dot(l.d, u) * u;
    const double a = glm::dot(d_perp, d_perp);
    if (a == 0.0) {
        if (glm::dot(o_perp, o_perp) > r * r) return;  // parallel to the axis and outside
        out.add(enter, exit);
        return;
    }
    const double b = glm::dot(d_perp, o_perp);
    const Vec3d cr = glm::cross(d_perp, o_perp);
    const double disc = a * r * r - glm::dot(cr, cr);  // as for the sphere, without cancellation
    double t0, t1;
    if (!solve_quadratic(a, b, disc, glm::dot(o_perp, o_perp) - r * r, t0, t1)) return;
    clip(enter, exit, HitD{t0, (o_perp + t0 * d_perp) / r}, HitD{t1, (o_perp + t1 * d_perp) / r});
    out.add(enter, exit);
}

// The hull of the two cap discs: a disc of radius r normal to u reaches r sqrt(1 - u_i^2) along axis i.
BoxD disc_hull(const Vec3d& p0, double r0, const Vec3d& p1, double r1) {
    const Vec3d u = glm::normalize(p1 - p0);
    const Vec3d e = glm::sqrt(glm::max(Vec3d(0.0), 1.0 - u * u));
    return BoxD{glm::min(p0 - r0 * e, p1 - r1 * e), glm::max(p0 + r0 * e, p1 + r1 * e)};
}

BoxD bounds(const CsgCylinder& p) { return disc_hull(Vec3d(p.p0), p.radius, Vec3d(p.p1), p.radius); }

std::optional<Invalid> validate(const CsgCylinder& p) {
    if (!(p.radius > 0.f) || !std::isfinite(p.radius)) return Invalid{"radius", "must be > 0, got " + num(p.radius)};
    if (p.p0 == p.p1) return Invalid{"p1", "must differ from p0, got p0 = p1 = " + vec(p.p0)};
    return std::nullopt;
}

}  // namespace voxray::csg
