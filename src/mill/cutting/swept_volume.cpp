#include "voxray/mill/cutting/swept_volume.h"

namespace voxray::mill {

namespace {

// f(t) and f'(t) for a ramp, sharing one profile evaluation.
struct Ramp {
    const Profile& pr;
    Vec2d q;   // (x - a).xy
    double h;  // (x - a).z
    Vec2d e;   // d.xy
    double dz;

    void eval(double t, double& f, double& df) const {
        const Vec2d r = q - t * e;
        const double rho = glm::length(r);
        const ProfileDistance pd = profile_distance(pr, rho, h - t * dz);
        // d rho/dt = -(r . e) / rho; on the axis rho has a kink and 0 is a subgradient.
        const double drho = rho > 0.0 ? -glm::dot(r, e) / rho : 0.0;
        f = pd.value;
        df = pd.gradient.x * drho - pd.gradient.y * dz;
    }
};

double ramp_min(const Ramp& ramp, double length) {
    double f_lo, g_lo, f_hi, g_hi;
    ramp.eval(0.0, f_lo, g_lo);
    if (g_lo >= 0.0) return f_lo;  // convex and not decreasing at 0
    ramp.eval(1.0, f_hi, g_hi);
    if (g_hi <= 0.0) return f_hi;
    // Now g_lo < 0 < g_hi. The tangents at lo and hi lie below the convex f; where they cross,
    // t_x, they bound its minimum from below. Stop when the best value found is within the
    // tolerance of that bound (or the bracket is so short that f cannot vary by more); else
    // evaluate at t_x (a cutting-plane step), bisecting when a step keeps 3/4 of the bracket.
    double lo = 0.0, hi = 1.0, best = std::min(f_lo, f_hi);
    const double tol_t = kSweptTolerance / length;
    bool bisect = false;
    for (int it = 0; it < 100 && hi - lo > tol_t; ++it) {
        const double tx = (f_hi - f_lo + g_lo * lo - g_hi * hi) / (g_lo - g_hi);
        const double bound = f_lo + g_lo * (tx - lo);
        if (best - bound <= kSweptTolerance) break;
        const double width = hi - lo;
        double t = bisect || !(tx > lo && tx < hi) ? 0.5 * (lo + hi) : tx;
        double f, g;
        ramp.eval(t, f, g);
        best = std::min(best, f);
        if (g == 0.0) return f;
        if (g < 0.0) lo = t, f_lo = f, g_lo = g;
        else hi = t, f_hi = f, g_hi = g;
        bisect = hi - lo > 0.75 * width;
    }
    return best;
}

double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b, double& t) {
    const Vec3d d = b - a;
    const double dd = glm::dot(d, d);
    t = dd > 0.0 ? std::clamp(glm::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
    return glm::length(p - a - t * d);
}

// A ball end mill lies inside the solid C of points within R of its axis segment of sphere
// centres (h from h0 + R to h1): C is the cutter with a rounded instead of a flat top. The sweep
// of C is the set within R of the parallelogram {c0 + t d + s v}, c0 = a + (0, 0, h0 + R),
// v = (0, 0, h1 - h0 - R), so min_t f_C(t) = dist(x, parallelogram) - R, at the parallelogram's
// closest point's t*. The cutter lies inside C, so f(t) >= f_C(t) and min_t f >= that value;
// when f(t*) equals it, it is the minimum. It fails only where the flat top is nearer than the
// rounded one (points near the top of the flutes); those take the general minimiser.
bool ball_ramp(const Profile& pr, const Vec3d& a, const Vec3d& d, const Vec3d& x, double& out) {
    const double R = pr.radius, len = pr.h1 - pr.h0 - R;
    const Vec3d y = x - (a + Vec3d(0.0, 0.0, pr.h0 + R));
    double best = 1e300, t_best = 0.0;
    auto edge = [&](const Vec3d& p0, const Vec3d& p1, double t0, double t1) {
        double u;
        const double dist = segment_distance(y, p0, p1, u);
        if (dist < best) best = dist, t_best = t0 + u * (t1 - t0);
    };
    const Vec3d v(0.0, 0.0, len);
    if (len > 0.0) {
        // Interior: y = t d + s v + n with n perpendicular to d and v; d.xy != 0 on a ramp.
        const double dd = glm::dot(d, d), dv = d.z * len, vv = len * len, yd = glm::dot(y, d), yv = y.z * len;
        const double det = dd * vv - dv * dv;
        const double t = (yd * vv - yv * dv) / det, s = (yv * dd - yd * dv) / det;
        if (t >= 0.0 && t <= 1.0 && s >= 0.0 && s <= 1.0) best = glm::length(y - t * d - s * v), t_best = t;
        edge(Vec3d(0.0), v, 0.0, 0.0);
        edge(d, d + v, 1.0, 1.0);
        edge(v, d + v, 0.0, 1.0);
    }
    edge(Vec3d(0.0), d, 0.0, 1.0);
    const double bound = best - R;
    const Vec3d p = x - a - t_best * d;
    const double f = profile_sdf(pr, std::sqrt(p.x * p.x + p.y * p.y), p.z);
    if (f > bound + 1e-12 * (1.0 + std::abs(bound))) return false;
    out = f;
    return true;
}

}  // namespace

double swept_profile_sdf(const Profile& pr, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    const Vec3d d = b - a;
    const Vec3d p = x - a;
    const Vec2d e(d.x, d.y), q(p.x, p.y);
    const double e2 = glm::dot(e, e);
    if (e2 == 0.0) {
        if (d.z == 0.0) return profile_sdf(pr, glm::length(q), p.z);
        // Vertical: the part at the lower end, its top raised by |dz|.
        Profile tall = pr;
        tall.h1 += std::abs(d.z);
        return profile_sdf(tall, glm::length(q), d.z < 0.0 ? p.z - d.z : p.z);
    }
    if (d.z == 0.0) {
        const double t = std::clamp(glm::dot(q, e) / e2, 0.0, 1.0);
        return profile_sdf(pr, glm::length(q - t * e), p.z);
    }
    double ball;
    if (pr.corner_radius == pr.radius && ball_ramp(pr, a, d, x, ball)) return ball;
    return ramp_min(Ramp{pr, q, p.z, e, d.z}, glm::length(d));
}

double swept_body_sdf(const Tool& tool, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    const double s = swept_profile_sdf(tool.shank(), a, b, x);
    return tool.has_holder() ? std::min(s, swept_profile_sdf(tool.holder(), a, b, x)) : s;
}

}  // namespace voxray::mill
