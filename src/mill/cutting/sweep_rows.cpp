#include "sweep_rows.h"

namespace voxray::mill {

RowSpan sweep_row_span(const Profile& part, const Vec3d& a, const Vec3d& b, double pad, double y, double z) {
    RowSpan out;
    const double dz = b.z - a.z, hz = z - a.z;  // the row's height above the tip is hz - t dz
    const double hlo = part.h0 - pad, hhi = part.h1 + pad;
    double t0 = 0.0, t1 = 1.0;
    if (dz == 0.0) {
        if (hz < hlo || hz > hhi) return out;
    } else {
        double ta = (hz - hhi) / dz, tb = (hz - hlo) / dz;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        if (t0 > t1) return out;
    }
    const Vec2d e(b.x - a.x, b.y - a.y);
    const Vec2d p0 = Vec2d(a.x, a.y) + t0 * e, p1 = Vec2d(a.x, a.y) + t1 * e;
    const double rho = part.radius + pad;
    auto disc = [&](const Vec2d& c) {
        const double w2 = rho * rho - (y - c.y) * (y - c.y);
        if (w2 < 0.0) return;
        const double w = std::sqrt(w2);
        out.x0 = std::min(out.x0, c.x - w), out.x1 = std::max(out.x1, c.x + w);
    };
    disc(p0);
    disc(p1);
    const Vec2d s = p1 - p0;
    const double len = glm::length(s);
    if (len > 0.0) {
        const Vec2d u = s / len, n(-u.y, u.x);
        double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
        bool none = false;
        // vmin <= slope * X + offset <= vmax, X = x - p0.x
        auto clip = [&](double slope, double offset, double vmin, double vmax) {
            if (slope == 0.0) {
                none |= offset < vmin || offset > vmax;
                return;
            }
            double xa = (vmin - offset) / slope, xb = (vmax - offset) / slope;
            if (xa > xb) std::swap(xa, xb);
            lo = std::max(lo, xa), hi = std::min(hi, xb);
        };
        clip(u.x, (y - p0.y) * u.y, 0.0, len);
        clip(n.x, (y - p0.y) * n.y, -rho, rho);
        if (!none && lo <= hi) out.x0 = std::min(out.x0, p0.x + lo), out.x1 = std::max(out.x1, p0.x + hi);
    }
    return out;
}

void sweep_bounds(const Profile& part, const Vec3d& a, const Vec3d& b, double pad, Vec3d& lo, Vec3d& hi) {
    const double rho = part.radius + pad;
    lo = glm::min(a, b) + Vec3d(-rho, -rho, part.h0 - pad);
    hi = glm::max(a, b) + Vec3d(rho, rho, part.h1 + pad);
}

}  // namespace voxray::mill
