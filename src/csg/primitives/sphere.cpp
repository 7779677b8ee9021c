// Sphere: |x - center| <= radius.
#include "primitive.h"

namespace voxray::csg {

void spans(const CsgSphere& p, const LineD& l, PrimSpans& out) {
    const Vec3d c(p.center);
    const double r = p.radius;
    const Vec3d oc = l.o - c;
    const double a = glm::dot(l.d, l.d);
    const double b = glm::dot(l.d, oc);  // half the usual b
    const double cc = glm::dot(oc, oc) - r * r;
    // b^2 - a c without the cancellation of two nearly equal terms: a r^2 - |d x oc|^2
    // (pbrt-v4's sphere, after Haines et al., "Precision improvements for ray/sphere intersection").
    const Vec3d cr = glm::cross(l.d, oc);
    const double disc = a * r * r - glm::dot(cr, cr);
    double t0, t1;
    if (!solve_quadratic(a, b, disc, cc, t0, t1)) return;
    out.add(HitD{t0, (l.o + t0 * l.d - c) / r}, HitD{t1, (l.o + t1 * l.d - c) / r});
}

BoxD bounds(const CsgSphere& p) { return BoxD{Vec3d(p.center) - double(p.radius), Vec3d(p.center) + double(p.radius)}; }

std::optional<Invalid> validate(const CsgSphere& p) {
    if (!(p.radius > 0.f) || !std::isfinite(p.radius)) return Invalid{"radius", "must be > 0, got " + num(p.radius)};
    return std::nullopt;
}

}  // namespace voxray::csg
