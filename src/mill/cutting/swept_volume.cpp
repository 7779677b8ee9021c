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

// Flat and bull-nose ramps: the minimiser's likely places, each taken only with a certificate
// that it is the minimum; none certified, the caller takes ramp_min. In the move's frame the point
// relative to the tip at t is (s, b, hz): s = qx - t E along the move (E = |d.xy|), b across it,
// hz = h - t dz, so rho = sqrt(s^2 + b^2). f is convex, so t0 is the minimum on [0, 1] when a
// subgradient there is 0, or >= 0 at t0 = 0, or <= 0 at t0 = 1. The places, cheapest first:
//   the lower end, when the bottom face is nearest there: f = h0 - hz, slope dz, pointing on.
//   the side: s = 0 (the axis's nearest approach), when the straight side is the nearest face
//     there (rho - R has slope 0; inside, the other faces' slopes do not matter where it is the
//     largest).
//   the kink (flat, inside): where the side's rho - R meets the bottom's h0 - hz, a quadratic in
//     t. Both are lower bounds of f (the cutter lies inside the cylinder and above the tip); where
//     they meet with slopes of opposite signs their max is at least the smaller of the two, so
//     that is a bound on min f, and f there is their max when the point is inside.
//   the corner: in the zone rho > rc = R - r, hz < hc = h0 + r, f is the distance to the corner
//     circle (radius rc at height hc) less r, and its minimum over t that of the line the point
//     traces in the tool's frame to the circle: G(s) = (sqrt(s^2 + b^2) - rc)^2 + (w + k s)^2,
//     k = dz / E, w + k s = hz - hc. Newton on G' from where the line crosses the cylinder rho =
//     rc (a flat end mill's floor behind a ramp is its rim swept: the common case), or from s = 0
//     beside it. With f'(t) = -E G'(s) / (2 sqrt(G)) the tangent bound f >= f(t0) + f'(t0) (t - t0)
//     certifies t0 once |f'(t0)| (t0 or 1 - t0, the way f falls) <= kSweptTolerance.
//   the ends by evaluation, with the same tangent bound.
bool ramp_closed(const Ramp& ramp, double& out) {
    const Profile& pr = ramp.pr;
    const double R = pr.radius, r = pr.corner_radius, rc = R - r, hc = pr.h0 + r;
    const double E = glm::length(ramp.e);
    const Vec2d ex = ramp.e / E;
    const double qx = glm::dot(ramp.q, ex), b = ex.x * ramp.q.y - ex.y * ramp.q.x, b2 = b * b;
    const double h = ramp.h, dz = ramp.dz;
    // The lower end (t = 1 descending, 0 ascending) on the bottom face.
    const double t_low = dz < 0.0 ? 1.0 : 0.0, k = dz / E, w = h - hc - k * qx;
    // An end in the corner zone: f = sqrt(G) - r with f' = -E G'(s) / (2 sqrt(G)) pointing on.
    auto corner_end = [&](double t, double s, double rho, double& value) {
        const double v = w + k * s;
        if (!(rho > rc && v < 0.0)) return false;
        const double g1 = (rho - rc) * s / rho + k * v;
        if (t == 0.0 ? g1 > 0.0 : g1 < 0.0) return false;
        value = std::sqrt((rho - rc) * (rho - rc) + v * v) - r;
        return true;
    };
    {
        const double s = qx - t_low * E, rho = std::sqrt(s * s + b2), hz = h - t_low * dz, bottom = pr.h0 - hz;
        if ((rho <= rc || hz >= hc) && bottom >= rho - R && bottom >= hz - pr.h1) return out = bottom, true;
        if (corner_end(t_low, s, rho, out)) return true;
    }
    // The side.
    if (const double t = qx / E; t >= 0.0 && t <= 1.0) {
        const double hz = h - t * dz, side = std::abs(b) - R;
        if (hz >= hc && hz <= pr.h1 && (side > 0.0 || side >= std::max(pr.h0 - hz, hz - pr.h1))) return out = side, true;
    }
    // The kink: (qx - t E)^2 + b^2 = (al + dz t)^2, al = R - h + h0, al + dz t >= 0.
    if (r == 0.0) {
        const double al = R - h + pr.h0;
        const double A = E * E - dz * dz, B = qx * E + al * dz, C = qx * qx + b2 - al * al;
        const double disc = B * B - A * C;
        if (A > 0.0 && disc >= 0.0) {
            const double sq = std::sqrt(disc);
            for (const double t : {(B - sq) / A, (B + sq) / A}) {
                if (!(t >= 0.0 && t <= 1.0) || al + dz * t < 0.0) continue;
                const double s = qx - t * E, rho = std::sqrt(s * s + b2), hz = h - t * dz;
                const double f1 = rho - R, f2 = pr.h0 - hz, top = hz - pr.h1;
                // Slopes: d rho/dt = -s E / rho, d(h0 - hz)/dt = dz.
                if (-s * E * dz > 0.0 || f1 > 0.0 || f2 > 0.0 || top > std::min(f1, f2)) continue;
                if (std::abs(f1 - f2) <= kSweptTolerance) return out = std::max(f1, f2), true;
            }
        }
    }
    // The corner: Newton on G'(s) / 2 = (rho - rc) s / rho + k (w + k s), with G''(s) / 2 =
    // s^2 / rho^2 + (rho - rc) b^2 / rho^3 + k^2. From the crossing rho = rc the first step is
    // -k v / (s^2 / rc^2 + k^2).
    double s = 0.0;
    if (b2 < rc * rc) {
        const double s0 = std::sqrt(rc * rc - b2), v0 = std::abs(w + k * s0) < std::abs(w - k * s0) ? w + k * s0 : w - k * s0;
        s = (v0 - w) / k;
        s -= k * v0 / (s * s / (rc * rc) + k * k);
    } else {
        // Beside the cylinder G'(s) / 2 ~ k w + (1 - rc / |b| + k^2) s + s^3 / (2 b^2): the linear
        // and the cubic term alone each put the root further out than both, so the nearer of the
        // two (for |b| just above rc the linear one alone would step far past it).
        const double linear = -k * w / (1.0 - rc / std::abs(b) + k * k), cubic = std::cbrt(-2.0 * k * w * b2);
        s = std::abs(linear) < std::abs(cubic) ? linear : cubic;
    }
    for (int it = 0; it < 4; ++it) {
        const double rho = std::sqrt(s * s + b2);
        if (rho == 0.0) break;
        const double v = w + k * s, inv = 1.0 / rho, g1 = (rho - rc) * s * inv + k * v;
        const double t = (qx - s) / E;
        if (it > 0 && !(t >= 0.0 && t <= 1.0)) {
            // Heading past an end: the minimum is there if the corner's slope there points on.
            const double te = t < 0.0 ? 0.0 : 1.0, se = qx - te * E;
            if (corner_end(te, se, std::sqrt(se * se + b2), out)) return true;
            break;
        }
        if (t >= 0.0 && t <= 1.0) {
            const double G = (rho - rc) * (rho - rc) + v * v, span = g1 < 0.0 ? t : 1.0 - t;
            if (E * E * g1 * g1 * span * span <= kSweptTolerance * kSweptTolerance * G) {
                if (!(rho > rc && v < 0.0)) break;  // out of the zone: not the corner's minimum
                out = std::sqrt(G) - r;
                return true;
            }
        }
        const double g2 = s * s * inv * inv + (rho - rc) * b2 * inv * inv * inv + k * k;
        if (!(g2 > 0.0)) break;
        s -= g1 / g2;
    }
    // The ends by evaluation.
    auto end = [&](double t) {
        double f, g;
        ramp.eval(t, f, g);
        if (t == 0.0 ? g < 0.0 : g > 0.0) return false;
        out = f;
        return true;
    };
    return end(t_low) || end(1.0 - t_low);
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
    const Ramp ramp{pr, q, p.z, e, d.z};
    double closed;
    if (ramp_closed(ramp, closed)) return closed;
    return ramp_min(ramp, glm::length(d));
}

double swept_body_sdf(const Tool& tool, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    const double s = swept_profile_sdf(tool.shank(), a, b, x);
    return tool.has_holder() ? std::min(s, swept_profile_sdf(tool.holder(), a, b, x)) : s;
}

}  // namespace voxray::mill
