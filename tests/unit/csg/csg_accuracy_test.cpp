// Accuracy against truth computed independently, in long double and by other formulas than
// the implementation's: many random rays (fixed seeds) per primitive and for CSG combinations.
// Errors are relative to the ray's t scale, max(|t|, size of the object). Prints the figures
// quoted in docs/csg.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "csg_test_util.h"

using namespace voxray;
using namespace voxray::csg_test;

namespace {

using LD = long double;

struct V {
    LD x, y, z;
};
V vd(const Vec3f& v) { return V{v.x, v.y, v.z}; }
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(LD s, V a) { return {s * a.x, s * a.y, s * a.z}; }
LD dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
LD len(V a) { return std::sqrt(dot(a, a)); }
V unit(V a) { return (1 / len(a)) * a; }

struct RefHit {
    LD t;
    V normal;  // outward unit
};
struct RefSpan {
    RefHit enter, exit;
};
// The reference spans of a line (o, d unit) and a flag: false when the ray is too close to
// tangent (or to an edge) for the count of spans to be well defined; such rays are skipped.
using Reference = std::function<bool(V o, V d, std::vector<RefSpan>& out)>;

struct Errors {
    double max_t = 0.0, max_normal = 0.0, max_unit = 0.0;
    int rays = 0, judged = 0, boundaries = 0, count_mismatch = 0;
};

void compare(const BoundaryHit& got, const RefHit& want, LD scale, Errors& e) {
    const double et = double(std::abs(LD(got.t) - want.t) / std::max(std::abs(want.t), scale));
    const V n = vd(got.normal);
    e.max_t = std::max(e.max_t, et);
    e.max_unit = std::max(e.max_unit, double(std::abs(len(n) - 1)));
    e.max_normal = std::max(e.max_normal, double(1 - dot(n, want.normal)));
    ++e.boundaries;
}

// Random rays from a cube of half-size `spread` around the object (some start inside), in
// random directions, compared with the reference.
Errors run(const char* name, const CsgSolid& solid, const Reference& ref, LD scale, float spread, uint32_t seed,
           int n = 20000) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    Errors e;
    const Vec3f c = solid.bounds().center();
    for (int i = 0; i < n; ++i) {
        Vec3f dir;
        do dir = Vec3f(u(rng), u(rng), u(rng));
        while (glm::length(dir) < 0.1f || glm::length(dir) > 1.f);
        const Ray r{c + spread * Vec3f(u(rng), u(rng), u(rng)), glm::normalize(dir)};
        ++e.rays;
        // The references take a unit direction; the float dir is unit only to rounding, and t
        // is in units of it.
        std::vector<RefSpan> want;
        const LD dlen = len(vd(r.dir));
        if (!ref(vd(r.origin), (1 / dlen) * vd(r.dir), want)) continue;
        for (RefSpan& sp : want) sp.enter.t /= dlen, sp.exit.t /= dlen;
        ++e.judged;
        SpanList got;
        solid.spans(r, -kInfinity, kInfinity, got);
        if (got.size() != want.size()) {
            if (++e.count_mismatch <= 3) {
                std::string g, w;
                for (size_t k = 0; k < got.size(); ++k)
                    g += " [" + std::to_string(got[k].enter.t) + ", " + std::to_string(got[k].exit.t) + "]";
                for (const RefSpan& sp : want)
                    w += " [" + std::to_string(double(sp.enter.t)) + ", " + std::to_string(double(sp.exit.t)) + "]";
                ADD_FAILURE() << name << " ray " << i << " from (" << r.origin.x << ", " << r.origin.y << ", "
                              << r.origin.z << ") along (" << r.dir.x << ", " << r.dir.y << ", " << r.dir.z
                              << "): spans" << g << ", reference" << w;
            }
            continue;
        }
        for (size_t k = 0; k < want.size(); ++k) {
            if (std::isfinite(double(want[k].enter.t))) compare(got[k].enter, want[k].enter, scale, e);
            if (std::isfinite(double(want[k].exit.t))) compare(got[k].exit, want[k].exit, scale, e);
        }
    }
    std::printf("[ accuracy ] %-28s %6d rays (%5d judged, %5d boundaries): max |dt|/t-scale %.2e, "
                "max 1-dot(n,n_ref) %.2e, max ||n|-1| %.2e\n",
                name, e.rays, e.judged, e.boundaries, e.max_t, e.max_normal, e.max_unit);
    EXPECT_EQ(e.count_mismatch, 0) << name;
    return e;
}

constexpr LD kInf = std::numeric_limits<LD>::infinity();

// The chord of a sphere by projection (not the quadratic formula): the foot of the centre on
// the line and the half-chord sqrt(r^2 - h^2).
bool ref_sphere(V c, LD r, V o, V d, std::vector<RefSpan>& out) {
    const LD tc = dot(c - o, d);
    const V foot = o + tc * d;
    const LD h2 = dot(foot - c, foot - c);
    const LD half2 = r * r - h2;
    if (std::abs(half2) < 1e-6L * r * r) return false;  // near tangent
    if (half2 < 0) return true;
    const LD half = std::sqrt(half2);
    auto hit = [&](LD t) { return RefHit{t, unit(o + t * d - c)}; };
    out.push_back({hit(tc - half), hit(tc + half)});
    return true;
}

// Axis-aligned box, slabs in long double; rays within 1e-6 of an edge are not judged (which
// face's normal an edge gets is a convention).
bool ref_box(V lo, V hi, V o, V d, std::vector<RefSpan>& out) {
    LD t0 = -kInf, t1 = kInf;
    int a0 = -1, a1 = -1;
    const LD los[3] = {lo.x, lo.y, lo.z}, his[3] = {hi.x, hi.y, hi.z}, os[3] = {o.x, o.y, o.z}, ds[3] = {d.x, d.y, d.z};
    LD ta[3], tb[3];
    for (int a = 0; a < 3; ++a) {
        ta[a] = (los[a] - os[a]) / ds[a];
        tb[a] = (his[a] - os[a]) / ds[a];
        if (ta[a] > tb[a]) std::swap(ta[a], tb[a]);
        if (ta[a] > t0) t0 = ta[a], a0 = a;
        if (tb[a] < t1) t1 = tb[a], a1 = a;
    }
    for (int a = 0; a < 3; ++a) {  // edges and corners: another slab within 1e-6 of the winner
        if (a != a0 && std::abs(ta[a] - t0) < 1e-6L) return false;
        if (a != a1 && std::abs(tb[a] - t1) < 1e-6L) return false;
    }
    if (std::abs(t1 - t0) < 1e-6L) return false;
    if (t0 >= t1) return true;
    V n0{0, 0, 0}, n1{0, 0, 0};
    (&n0.x)[a0] = ds[a0] > 0 ? -1 : 1;
    (&n1.x)[a1] = ds[a1] > 0 ? 1 : -1;
    out.push_back({{t0, n0}, {t1, n1}});
    return true;
}

// A capped cone or cylinder (r0 == r1), in a frame with z along the axis: the side by the
// quadratic in long double; of its roots, those between the caps; the caps by planes. The
// solid is convex, so its chord is the set of line points with z in [0, h] and rho <= r(z).
bool ref_cone(V p0, V p1, LD r0, LD r1, V o, V d, std::vector<RefSpan>& out) {
    const V w = unit(p1 - p0);
    const LD h = len(p1 - p0);
    const V helper = std::abs(w.x) < 0.9L ? V{1, 0, 0} : V{0, 1, 0};
    auto cross = [](V a, V b) { return V{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; };
    const V e1 = unit(cross(helper, w)), e2 = cross(w, e1);
    const V ol{dot(o - p0, e1), dot(o - p0, e2), dot(o - p0, w)}, dl{dot(d, e1), dot(d, e2), dot(d, w)};
    const LD k = (r1 - r0) / h;
    // rho^2 - r(z)^2 = A t^2 + B t + C
    const LD rz0 = r0 + k * ol.z, drz = k * dl.z;
    const LD A = dl.x * dl.x + dl.y * dl.y - drz * drz;
    const LD B = 2 * (ol.x * dl.x + ol.y * dl.y - rz0 * drz);
    const LD C = ol.x * ol.x + ol.y * ol.y - rz0 * rz0;
    auto inside = [&](LD t) {
        const V p = ol + t * dl;
        const LD r = r0 + k * p.z;
        return p.z >= 0 && p.z <= h && p.x * p.x + p.y * p.y <= r * r;
    };
    // Candidate boundaries: side roots, cap planes.
    std::vector<LD> ts;
    const LD disc = B * B - 4 * A * C;
    if (disc > 0 && A != 0) {
        ts.push_back((-B - std::sqrt(disc)) / (2 * A));
        ts.push_back((-B + std::sqrt(disc)) / (2 * A));
    } else if (std::abs(disc) < 1e-9L) {
        return false;
    }
    if (dl.z != 0) {
        ts.push_back(-ol.z / dl.z);
        ts.push_back((h - ol.z) / dl.z);
    }
    std::sort(ts.begin(), ts.end());
    std::vector<LD> ends;
    for (size_t i = 0; i < ts.size(); ++i) {
        const LD before = i == 0 ? ts[i] - 1 : (ts[i - 1] + ts[i]) / 2;
        const LD after = i + 1 == ts.size() ? ts[i] + 1 : (ts[i] + ts[i + 1]) / 2;
        if (inside(before) != inside(after)) ends.push_back(ts[i]);
        if (i > 0 && ts[i] - ts[i - 1] < 1e-6L) return false;  // through a rim
    }
    if (ends.size() == 0) return true;
    if (ends.size() != 2) return false;
    auto normal = [&](LD t) {
        const V p = ol + t * dl;
        V nl;
        if (std::abs(p.z) < 1e-9L) nl = {0, 0, -1};
        else if (std::abs(p.z - h) < 1e-9L) nl = {0, 0, 1};
        else {
            const LD rho = std::sqrt(p.x * p.x + p.y * p.y);
            nl = unit(V{p.x / rho, p.y / rho, -k});  // the side's outward normal
        }
        return unit(nl.x * e1 + nl.y * e2 + nl.z * w);
    };
    out.push_back({{ends[0], normal(ends[0])}, {ends[1], normal(ends[1])}});
    return true;
}

// Torus: the root is polished by Newton in long double on the signed distance
// sqrt((rho - R)^2 + z^2) - r, from a dense scan of the signed distance along the line for
// brackets — not the quartic. Rays whose minimum |distance| between brackets is below 1e-6 r
// (near tangent) are not judged.
bool ref_torus(V c, V axis, LD R, LD r, V o, V d, std::vector<RefSpan>& out) {
    const V w = unit(axis);
    auto sdf = [&](LD t) {
        const V p = o + t * d - c;
        const LD z = dot(p, w);
        const LD rho = std::sqrt(std::max(LD(0), dot(p, p) - z * z));
        return std::sqrt((rho - R) * (rho - R) + z * z) - r;
    };
    const LD tc = dot(c - o, d), half = R + r + 0.01L;
    const int steps = 4000;
    std::vector<LD> roots;
    LD prev_t = tc - half, prev = sdf(prev_t);
    for (int i = 1; i <= steps; ++i) {
        const LD t = tc - half + 2 * half * i / steps;
        const LD f = sdf(t);
        if (std::abs(f) < 1e-6L * r && ((f < 0) == (prev < 0))) return false;
        if ((f < 0) != (prev < 0)) {
            LD a = prev_t, b = t;  // bisect to the end, then polish
            for (int it = 0; it < 80; ++it) {
                const LD m = (a + b) / 2;
                if ((sdf(m) < 0) == (prev < 0)) a = m;
                else b = m;
            }
            roots.push_back((a + b) / 2);
        }
        // A local minimum of |f| close to zero between samples: near tangent.
        prev_t = t;
        prev = f;
    }
    if (roots.size() % 2) return false;
    auto normal = [&](LD t) {
        const V p = o + t * d - c;
        const LD z = dot(p, w);
        const V radial = p - z * w;
        const V ring = (R / len(radial)) * radial;
        return unit(p - ring);
    };
    for (size_t i = 0; i + 1 < roots.size(); i += 2)
        out.push_back({{roots[i], normal(roots[i])}, {roots[i + 1], normal(roots[i + 1])}});
    return true;
}

bool ref_half_space(V p, V n, V o, V d, std::vector<RefSpan>& out) {
    const V nu = unit(n);
    const LD dn = dot(nu, d);
    if (std::abs(dn) < 1e-6L) return false;
    const LD t = dot(nu, p - o) / dn;
    if (dn > 0) out.push_back({{-kInf, nu}, {t, nu}});
    else out.push_back({{t, nu}, {kInf, nu}});
    return true;
}

}  // namespace

TEST(CsgAccuracy, Sphere) {
    const CsgSphere s{Vec3f(0.3f, -0.2f, 0.1f), 1.3f};
    Errors e = run("sphere", CsgSolid(leaf(s)),
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_sphere(vd(s.center), s.radius, o, d, out); }, 1.3L,
                   4.f, 1);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_LE(e.max_unit, 3e-7);
    EXPECT_GT(e.boundaries, 3000);
    // Far away (origins 1000 sizes out): the stable discriminant keeps it.
    Errors far = run("sphere, origins 1e3 away", CsgSolid(leaf(s)),
                     [&](V o, V d, std::vector<RefSpan>& out) { return ref_sphere(vd(s.center), s.radius, o, d, out); },
                     1.3L, 2.f, 2);
    EXPECT_LE(far.max_t, 3e-7);
}

TEST(CsgAccuracy, Box) {
    const CsgBox b{Vec3f(-1.f, -0.5f, 0.2f), Vec3f(1.5f, 0.7f, 1.f)};
    Errors e = run("box", CsgSolid(leaf(b)),
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_box(vd(b.lo), vd(b.hi), o, d, out); }, 1.5L, 3.f, 3);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_GT(e.boundaries, 3000);
}

TEST(CsgAccuracy, Cylinder) {
    const CsgCylinder c{Vec3f(-0.5f, 0.2f, -1.f), Vec3f(0.7f, -0.3f, 1.2f), 0.8f};
    Errors e = run("cylinder (oblique axis)", CsgSolid(leaf(c)),
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_cone(vd(c.p0), vd(c.p1), c.radius, c.radius, o, d, out); },
                   1.5L, 3.f, 4);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_LE(e.max_unit, 3e-7);
    EXPECT_GT(e.boundaries, 5000);
}

TEST(CsgAccuracy, ConeAndTruncatedCone) {
    const CsgCone cone{Vec3f(0.1f, 0.f, -1.f), Vec3f(-0.2f, 0.3f, 1.f), 1.f, 0.f};
    Errors e = run("cone", CsgSolid(leaf(cone)),
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_cone(vd(cone.p0), vd(cone.p1), cone.r0, cone.r1, o, d, out); },
                   1.5L, 3.f, 5);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_GT(e.boundaries, 3000);
    const CsgCone frustum{Vec3f(0.f, 0.f, -1.f), Vec3f(0.5f, 0.5f, 1.f), 0.4f, 1.1f};
    Errors f = run("truncated cone", CsgSolid(leaf(frustum)),
                   [&](V o, V d, std::vector<RefSpan>& out) {
                       return ref_cone(vd(frustum.p0), vd(frustum.p1), frustum.r0, frustum.r1, o, d, out);
                   },
                   1.5L, 3.f, 6);
    EXPECT_LE(f.max_t, 3e-7);
    EXPECT_LE(f.max_normal, 3e-7);
    EXPECT_GT(f.boundaries, 4000);
}

TEST(CsgAccuracy, Torus) {
    const CsgTorus t{Vec3f(0.2f, -0.1f, 0.3f), glm::normalize(Vec3f(0.3f, 0.2f, 1.f)), 1.5f, 0.4f};
    const CsgSolid solid(leaf(t));
    Errors e = run("torus", solid,
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_torus(vd(t.center), vd(t.axis), t.major, t.minor, o, d, out); },
                   1.9L, 2.5f, 7, 5000);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_LE(e.max_unit, 3e-7);
    EXPECT_GT(e.boundaries, 2000);
    // A thin ring (r / R = 0.02) with rays from 10 sizes away.
    const CsgTorus thin{Vec3f(0.f), Vec3f(0.f, 0.f, 1.f), 2.f, 0.04f};
    Errors f = run("thin torus, origins 10x away", CsgSolid(leaf(thin)),
                   [&](V o, V d, std::vector<RefSpan>& out) { return ref_torus(vd(thin.center), vd(thin.axis), 2, 0.04L, o, d, out); },
                   2.04L, 2.1f, 8, 5000);
    EXPECT_LE(f.max_t, 3e-7);
    EXPECT_LE(f.max_normal, 1e-5);
}

TEST(CsgAccuracy, HalfSpaceIntersectedWithABox) {
    // A half-space alone is unbounded; its accuracy is checked through an intersection whose box
    // contains every judged boundary of the plane.
    const CsgHalfSpace h{Vec3f(0.1f, 0.2f, 0.3f), glm::normalize(Vec3f(1.f, -2.f, 0.5f))};
    const CsgSolid s(node(CsgOp::intersection, {leaf(h), leaf(box(Vec3f(-50.f), Vec3f(50.f)))}));
    Errors e = run("half-space (in a 100^3 box)", s,
                   [&](V o, V d, std::vector<RefSpan>& out) {
                       std::vector<RefSpan> hs, bx;
                       if (!ref_half_space(vd(h.point), vd(h.normal), o, d, hs)) return false;
                       if (!ref_box(V{-50, -50, -50}, V{50, 50, 50}, o, d, bx)) return false;
                       if (hs.empty() || bx.empty()) return true;
                       RefSpan r{hs[0].enter.t > bx[0].enter.t ? hs[0].enter : bx[0].enter,
                                 hs[0].exit.t < bx[0].exit.t ? hs[0].exit : bx[0].exit};
                       if (r.exit.t - r.enter.t < 1e-4L) return false;
                       if (r.enter.t < r.exit.t) out.push_back(r);
                       return true;
                   },
                   1.L, 3.f, 9);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
}

namespace {

// Exact classification of a CSG tree of spheres/boxes/cylinders in long double: the reference
// for combinations. Boundaries are found from the operands' own reference spans: a candidate t
// is a boundary of the combination when membership differs just before and just after it.
struct RefNode {
    enum Kind { sphere, box, cyl, op } kind;
    CsgOp o = CsgOp::union_;
    std::vector<RefNode> kids;
    V a{0, 0, 0}, b{0, 0, 0};
    LD r = 0;
    bool subtracted = false;
};

bool ref_inside(const RefNode& n, V p) {
    switch (n.kind) {
    case RefNode::sphere: return dot(p - n.a, p - n.a) <= n.r * n.r;
    case RefNode::box: return p.x >= n.a.x && p.x <= n.b.x && p.y >= n.a.y && p.y <= n.b.y && p.z >= n.a.z && p.z <= n.b.z;
    case RefNode::cyl: {
        const V w = unit(n.b - n.a);
        const LD s = dot(p - n.a, w);
        const V perp = (p - n.a) - s * w;
        return s >= 0 && s <= len(n.b - n.a) && dot(perp, perp) <= n.r * n.r;
    }
    case RefNode::op: {
        bool in = ref_inside(n.kids[0], p);
        for (size_t i = 1; i < n.kids.size(); ++i) {
            const bool k = ref_inside(n.kids[i], p);
            in = n.o == CsgOp::union_ ? (in || k) : n.o == CsgOp::intersection ? (in && k) : (in && !k);
        }
        return in;
    }
    }
    return false;
}

// Every operand's reference boundaries, with the normal the combination gives them (flipped an
// odd number of times when subtracted).
bool ref_candidates(const RefNode& n, bool flipped, V o, V d, std::vector<RefHit>& out) {
    std::vector<RefSpan> s;
    bool ok = true;
    switch (n.kind) {
    case RefNode::sphere: ok = ref_sphere(n.a, n.r, o, d, s); break;
    case RefNode::box: ok = ref_box(n.a, n.b, o, d, s); break;
    case RefNode::cyl: ok = ref_cone(n.a, n.b, n.r, n.r, o, d, s); break;
    case RefNode::op:
        for (size_t i = 0; i < n.kids.size(); ++i)
            if (!ref_candidates(n.kids[i], flipped != (n.o == CsgOp::difference && i > 0), o, d, out)) return false;
        return true;
    }
    for (RefSpan& sp : s)
        for (RefHit h : {sp.enter, sp.exit}) {
            if (flipped) h.normal = -1 * h.normal;
            out.push_back(h);
        }
    return ok;
}

CsgNode to_csg(const RefNode& n) {
    switch (n.kind) {
    case RefNode::sphere: return leaf(CsgSphere{Vec3f(n.a.x, n.a.y, n.a.z), float(n.r)});
    case RefNode::box: return leaf(box(Vec3f(n.a.x, n.a.y, n.a.z), Vec3f(n.b.x, n.b.y, n.b.z)));
    case RefNode::cyl: return leaf(CsgCylinder{Vec3f(n.a.x, n.a.y, n.a.z), Vec3f(n.b.x, n.b.y, n.b.z), float(n.r)});
    case RefNode::op: {
        std::vector<CsgNode> kids;
        for (const RefNode& k : n.kids) kids.push_back(to_csg(k));
        return node(n.o, std::move(kids));
    }
    }
    return {};
}

Reference combination_reference(const RefNode& tree) {
    return [&tree](V o, V d, std::vector<RefSpan>& out) {
        std::vector<RefHit> cand;
        if (!ref_candidates(tree, false, o, d, cand)) return false;
        std::sort(cand.begin(), cand.end(), [](const RefHit& x, const RefHit& y) { return x.t < y.t; });
        for (size_t i = 1; i < cand.size(); ++i)
            if (cand[i].t - cand[i - 1].t < 1e-5L) return false;  // coincident boundaries: not judged here
        const LD eps = 1e-9L;
        bool in = false;
        RefHit start{};
        for (const RefHit& h : cand) {
            const bool before = ref_inside(tree, o + (h.t - eps) * d), after = ref_inside(tree, o + (h.t + eps) * d);
            if (before == after) continue;
            if (after && !in) start = h;
            if (!after && in) out.push_back({start, h});
            in = after;
        }
        return !in;
    };
}

// The parameters rounded to float, as the solid gets them, so that only the solid's own errors count.
LD fl(LD x) { return LD(float(x)); }
V fl(V v) { return V{fl(v.x), fl(v.y), fl(v.z)}; }
RefNode sph(V c, LD r) { return RefNode{RefNode::sphere, CsgOp::union_, {}, fl(c), {0, 0, 0}, fl(r)}; }
RefNode bx(V lo, V hi) { return RefNode{RefNode::box, CsgOp::union_, {}, fl(lo), fl(hi), 0}; }
RefNode cy(V p0, V p1, LD r) { return RefNode{RefNode::cyl, CsgOp::union_, {}, fl(p0), fl(p1), fl(r)}; }
RefNode op(CsgOp o, std::vector<RefNode> kids) { return RefNode{RefNode::op, o, std::move(kids)}; }

}  // namespace

TEST(CsgAccuracy, Combinations) {
    // (box ∩ sphere) − cylinder − sphere, ∪ a second sphere overlapping it: every operation,
    // flipped normals, nested.
    const RefNode tree = op(CsgOp::union_,
                            {op(CsgOp::difference, {op(CsgOp::intersection, {bx({-1, -1, -1}, {1, 1, 1}), sph({0, 0, 0}, 1.3L)}),
                                                    cy({-0.25L, 0.5L, -2}, {0.5L, -0.25L, 2}, 0.4L),
                                                    sph({1, 1, 1}, 0.75L)}),
                             sph({-1.1L, 0.2L, 0.3L}, 0.6L)});
    const CsgSolid solid(to_csg(tree));
    Errors e = run("combination", solid, combination_reference(tree), 1.5L, 2.5f, 10);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_GT(e.boundaries, 5000);
}

TEST(CsgAccuracy, CombinationUnderATransform) {
    // The same boolean structure, rotated, scaled non-uniformly and moved: reference in the
    // object space (t is unchanged by the transform; normals by the inverse transpose).
    const RefNode tree = op(CsgOp::difference, {bx({-1, -1, -1}, {1, 1, 1}), sph({0.5L, 0.5L, 0}, 0.8L),
                                                cy({-0.5L, -0.5L, -2}, {-0.5L, -0.5L, 2}, 0.3L)});
    const Mat4d m = glm::translate(Mat4d(1.0), Vec3d(3, -1, 2)) * glm::rotate(Mat4d(1.0), 0.7, glm::normalize(Vec3d(1, 2, 3))) *
                    glm::scale(Mat4d(1.0), Vec3d(1.5, 0.8, 1.2));
    const CsgSolid solid(with_transform(to_csg(tree), m));
    const Mat4d inv = glm::inverse(m);
    const Reference obj = combination_reference(tree);
    const Mat3d nt = glm::transpose(Mat3d(inv));
    Reference world = [&](V o, V d, std::vector<RefSpan>& out) {
        // The object-space line in long double from the double inverse; d is not normalised.
        auto apply = [&](V p, double w) {
            V r{0, 0, 0};
            for (int i = 0; i < 3; ++i)
                (&r.x)[i] = LD(inv[0][i]) * p.x + LD(inv[1][i]) * p.y + LD(inv[2][i]) * p.z + LD(inv[3][i]) * w;
            return r;
        };
        const V oo = apply(o, 1), dd = apply(d, 0);
        const LD s = len(dd);
        std::vector<RefSpan> local;
        if (!obj(oo, (1 / s) * dd, local)) return false;
        for (RefSpan sp : local) {
            for (RefHit* h : {&sp.enter, &sp.exit}) {
                h->t /= s;
                V n{0, 0, 0};
                for (int i = 0; i < 3; ++i)
                    (&n.x)[i] = LD(nt[0][i]) * h->normal.x + LD(nt[1][i]) * h->normal.y + LD(nt[2][i]) * h->normal.z;
                h->normal = unit(n);
            }
            out.push_back(sp);
        }
        return true;
    };
    Errors e = run("combination, transformed", solid, world, 2.0L, 3.f, 11);
    EXPECT_LE(e.max_t, 3e-7);
    EXPECT_LE(e.max_normal, 3e-7);
    EXPECT_GT(e.boundaries, 3000);
}
