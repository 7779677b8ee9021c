// Axis-aligned box [lo, hi] (closed: a line in a face's plane is inside).
#include "primitive.h"

namespace voxray::csg {

void spans(const CsgBox& p, const LineD& l, PrimSpans& out) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    HitD enter{-inf, Vec3d(0.0)}, exit{inf, Vec3d(0.0)};
    for (int a = 0; a < 3; ++a) {
        Vec3d u(0.0);
        u[a] = 1.0;
        HitD e, x;
        if (!slab(Vec3d(p.lo), Vec3d(p.hi), u, l, e, x)) return;
        clip(enter, exit, e, x);
    }
    out.add(enter, exit);
}

BoxD bounds(const CsgBox& p) { return BoxD{Vec3d(p.lo), Vec3d(p.hi)}; }

std::optional<Invalid> validate(const CsgBox& p) {
    for (int a = 0; a < 3; ++a)
        if (!(p.lo[a] < p.hi[a]))
            return Invalid{"max", "must be > min on every axis, got min = " + vec(p.lo) + ", max = " + vec(p.hi)};
    return std::nullopt;
}

}  // namespace voxray::csg
