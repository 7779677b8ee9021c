// Half-space dot(normal, x - point) <= 0: unbounded, so only useful intersected with or
// subtracted from bounded operands.
#include "primitive.h"

namespace voxray::csg {

void spans(const CsgHalfSpace& p, const LineD& l, PrimSpans& out) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const Vec3d n(p.normal);
    const double dn = glm::dot(n, l.d);
    const double s = glm::dot(n, Vec3d(p.point) - l.o);  // > 0 where the origin is inside
    const HitD minus_inf{-inf, Vec3d(0.0)}, plus_inf{inf, Vec3d(0.0)};
    if (dn == 0.0) {
        if (s >= 0.0) out.add(minus_inf, plus_inf);
        return;
    }
    const double t = s / dn;
    if (dn > 0.0) out.add(minus_inf, HitD{t, n});
    else out.add(HitD{t, n}, plus_inf);
}

BoxD bounds(const CsgHalfSpace&) { return BoxD{}; }

std::optional<Invalid> validate(const CsgHalfSpace& p) {
    if (glm::length(p.normal) == 0.f || !std::isfinite(glm::length(p.normal)))
        return Invalid{"normal", "must be a non-zero vector, got " + vec(p.normal)};
    return std::nullopt;
}

}  // namespace voxray::csg
