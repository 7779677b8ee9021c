// Ring torus around `axis` through `center`: (|x|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) = 0 in a
// frame with z along the axis; minor radius r < major radius R.
//
// The quartic is solved by bracketing, not by Ferrari's formulas (whose cancellations cost
// digits near tangency): with the origin moved to the line's point closest to the centre and
// the direction made unit, the quartic has no cubic term and its roots lie within the bounding
// sphere, |s| <= S. Its derivative is a depressed cubic, solved in closed form and polished by
// Newton; between consecutive critical points the quartic is monotone, so each sign change
// brackets exactly one root, found by Newton safeguarded with bisection to full double
// precision. A double root (a tangent line) makes no sign change and is no hit.
#include "primitive.h"

#include <algorithm>

namespace voxray::csg {

namespace {

struct Quartic {
    double c2, c1, c0;  // s^4 + c2 s^2 + c1 s + c0
    double f(double s) const { return ((s * s + c2) * s + c1) * s + c0; }
    double df(double s) const { return (4.0 * s * s + 2.0 * c2) * s + c1; }
};

// Real roots of 4 s^3 + 2 c2 s + c1 (the quartic's critical points), ascending; returns the count.
int critical_points(const Quartic& q, double out[3]) {
    const double p = q.c2 / 2.0, r = q.c1 / 4.0;  // s^3 + p s + r
    int n = 0;
    const double disc = r * r / 4.0 + p * p * p / 27.0;
    if (disc < 0.0) {  // three real roots (p < 0): the trigonometric form
        const double m = 2.0 * std::sqrt(-p / 3.0);
        const double arg = std::clamp(3.0 * r / (p * m), -1.0, 1.0);
        const double theta = std::acos(arg) / 3.0;
        for (int k = 0; k < 3; ++k) out[n++] = m * std::cos(theta - 2.0 * kPi * k / 3.0);
    } else {  // one real root: Cardano, in the form that does not cancel
        const double A = -std::copysign(std::cbrt(std::abs(r) / 2.0 + std::sqrt(disc)), r);
        out[n++] = A == 0.0 ? 0.0 : A - p / (3.0 * A);
    }
    for (int i = 0; i < n; ++i)  // Newton on the cubic
        for (int it = 0; it < 4; ++it) {
            const double s = out[i];
            const double g = (s * s + p) * s + r, dg = 3.0 * s * s + p;
            if (dg == 0.0) break;
            out[i] = s - g / dg;
        }
    std::sort(out, out + n);
    return n;
}

// The one root of q in [a, b], where q(a) and q(b) have opposite signs and q is monotone.
double bracketed_root(const Quartic& q, double a, double b) {
    double fa = q.f(a);
    double s = 0.5 * (a + b);
    for (int it = 0; it < 100; ++it) {
        const double fs = q.f(s);
        if (fs == 0.0) return s;
        if ((fs < 0.0) == (fa < 0.0)) {
            a = s;
            fa = fs;
        } else {
            b = s;
        }
        const double d = q.df(s);
        double next = d != 0.0 ? s - fs / d : 0.5 * (a + b);
        if (!(next > a && next < b)) next = 0.5 * (a + b);  // Newton left the bracket: bisect
        if (next == s || b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)))
            return next;
        s = next;
    }
    return s;
}

}  // namespace

void spans(const CsgTorus& p, const LineD& l, PrimSpans& out) {
    const double R = p.major, r = p.minor;
    // An orthonormal frame (e1, e2, w) with w along the axis.
    const Vec3d w = glm::normalize(Vec3d(p.axis));
    const Vec3d helper = std::abs(w.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    const Vec3d e1 = glm::normalize(glm::cross(helper, w)), e2 = glm::cross(w, e1);
    const double len = glm::length(l.d);
    const Vec3d dw = l.d / len;
    const Vec3d oc = l.o - Vec3d(p.center);
    const double s_mid = -glm::dot(oc, dw);  // the line's point closest to the centre
    const Vec3d om = oc + s_mid * dw;
    const double rb = R + r;
    const double h2 = rb * rb - glm::dot(om, om);
    if (!(h2 > 0.0)) return;  // misses the bounding sphere
    const Vec3d o(glm::dot(om, e1), glm::dot(om, e2), glm::dot(om, w));
    const Vec3d d(glm::dot(dw, e1), glm::dot(dw, e2), glm::dot(dw, w));
    // With |d| = 1 and o.d = 0: |x|^2 = s^2 + |o|^2.
    const double K = glm::dot(o, o) + R * R - r * r;
    const double R2 = 4.0 * R * R;
    const Quartic q{2.0 * K - R2 * (d.x * d.x + d.y * d.y), -2.0 * R2 * (o.x * d.x + o.y * d.y),
                    K * K - R2 * (o.x * o.x + o.y * o.y)};
    // The quartic is > 0 outside the torus, so at the padded bounding sphere's ends.
    const double S = std::sqrt(h2) * (1.0 + 1e-9) + 1e-12 * rb;
    double knots[5];
    int n = 0;
    knots[n++] = -S;
    double cp[3];
    const int ncp = critical_points(q, cp);
    for (int i = 0; i < ncp; ++i)
        if (cp[i] > -S && cp[i] < S) knots[n++] = cp[i];
    knots[n++] = S;
    double roots[4];
    int nr = 0;
    bool inside = false;  // f(-S) > 0; zero counts as outside, so a double root crosses nothing
    for (int i = 0; i + 1 < n && nr < 4; ++i) {
        const bool in_b = q.f(knots[i + 1]) < 0.0;
        if (in_b != inside) roots[nr++] = bracketed_root(q, knots[i], knots[i + 1]);
        inside = in_b;
    }
    auto hit = [&](double s) {
        const double t = (s + s_mid) / len;
        const Vec3d x = o + s * d;  // local frame
        const double g = glm::dot(x, x) + R * R - r * r;
        const Vec3d nl = g * x - 2.0 * R * R * Vec3d(x.x, x.y, 0.0);  // a quarter of the gradient
        return HitD{t, nl.x * e1 + nl.y * e2 + nl.z * w};
    };
    for (int i = 0; i + 1 < nr; i += 2) out.add(hit(roots[i]), hit(roots[i + 1]));
}

BoxD bounds(const CsgTorus& p) {
    const Vec3d w = glm::normalize(Vec3d(p.axis));
    const Vec3d e = double(p.major) * glm::sqrt(glm::max(Vec3d(0.0), 1.0 - w * w)) + double(p.minor);
    return BoxD{Vec3d(p.center) - e, Vec3d(p.center) + e};
}

std::optional<Invalid> validate(const CsgTorus& p) {
    if (!(p.major > 0.f) || !std::isfinite(p.major)) return Invalid{"major", "must be > 0, got " + num(p.major)};
    if (!(p.minor > 0.f) || !(p.minor < p.major))
        return Invalid{"minor", "must be in (0, major) = (0, " + num(p.major) + "), got " + num(p.minor) +
                                    " (spindle and horn tori are not supported)"};
    if (glm::length(p.axis) == 0.f || !std::isfinite(glm::length(p.axis)))
        return Invalid{"axis", "must be a non-zero vector, got " + vec(p.axis)};
    return std::nullopt;
}

}  // namespace voxray::csg
