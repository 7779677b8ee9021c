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
    double f0, g0, f1, g1;
    ramp.eval(0.0, f0, g0);
    if (g0 >= 0.0) return f0;  // convex and not decreasing at 0
    ramp.eval(1.0, f1, g1);
    if (g1 <= 0.0) return f1;
    double lo = 0.0, hi = 1.0, best = std::min(f0, f1);
    const double tol = kSweptTolerance / length;
    int side = 0;  // Illinois: which end was kept last, to halve its weight when kept twice
    for (int it = 0; it < 200 && hi - lo > tol; ++it) {
        const double width = hi - lo;
        double t = lo - g0 * (hi - lo) / (g1 - g0);
        if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
        double f, g;
        ramp.eval(t, f, g);
        best = std::min(best, f);
        if (g == 0.0) return f;
        if (g < 0.0) {
            lo = t, g0 = g;
            if (side == -1) g1 *= 0.5;
            side = -1;
        } else {
            hi = t, g1 = g;
            if (side == 1) g0 *= 0.5;
            side = 1;
        }
        // A jump in f' (a kink of f: the medial axis inside, the axis) can stall regula falsi;
        // force a bisection when a step did not shrink the bracket by a quarter.
        if (hi - lo > 0.75 * width) {
            const double m = 0.5 * (lo + hi);
            ramp.eval(m, f, g);
            best = std::min(best, f);
            if (g == 0.0) return f;
            if (g < 0.0) lo = m, g0 = g;
            else hi = m, g1 = g;
            side = 0;
        }
    }
    // The minimiser lies in [lo, hi]; f there is within |d| (hi - lo) <= tol of the minimum.
    double f, g;
    ramp.eval(0.5 * (lo + hi), f, g);
    return std::min(best, f);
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
    return ramp_min(Ramp{pr, q, p.z, e, d.z}, glm::length(d));
}

double swept_body_sdf(const Tool& tool, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    const double s = swept_profile_sdf(tool.shank(), a, b, x);
    return tool.has_holder() ? std::min(s, swept_profile_sdf(tool.holder(), a, b, x)) : s;
}

}  // namespace voxray::mill
