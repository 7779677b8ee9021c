// The closed-form checks for the cutting core: scallops, a slot, an arc cut by chords,
// plunges, the work per move, and the band's distance against the swept solid's own distance.
// Surfaces are located sub-voxel: the zero of phi by linear interpolation between voxel centres
// along an axis, or of the trilinear sample along a ray. Each test prints its measured worst
// error in voxels ("[ figure ]") so that the numbers can be quoted.
#include <gtest/gtest.h>

#include <cstdio>

#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/swept_volume.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

constexpr double kH = 0.1;  // voxel, mm

// Height of the top of the material in column (i, j): the highest k with phi < 0 below a voxel
// with phi >= 0, interpolated linearly.
double surface_z(const Stock& s, int i, int j) {
    const GridGeometry& g = s.geometry();
    for (int k = g.dims.z - 2; k >= 0; --k) {
        const double p0 = s.sdf(i, j, k), p1 = s.sdf(i, j, k + 1);
        if (p0 < 0.0 && p1 >= 0.0) return g.world_from_index(Vec3d(i, j, k)).z + kH * p0 / (p0 - p1);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

// Along a row in y at (i, k): the first y from j0 going in direction dir where phi changes sign.
double crossing_y(const Stock& s, int i, int j0, int dir, int k) {
    for (int j = j0; j + dir >= 0 && j + dir < s.geometry().dims.y; j += dir) {
        const double p0 = s.sdf(i, j, k), p1 = s.sdf(i, j + dir, k);
        if ((p0 < 0.0) != (p1 < 0.0)) return s.geometry().world_from_index(Vec3d(i, j, k)).y + dir * kH * p0 / (p0 - p1);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

// The zero of f on [r0, r1] (f(r0), f(r1) of opposite signs) by bisection.
template <class F>
double bisect(F f, double r0, double r1) {
    const bool neg0 = f(r0) < 0.0;
    for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (r0 + r1);
        ((f(m) < 0.0) == neg0 ? r0 : r1) = m;
    }
    return 0.5 * (r0 + r1);
}

int index_of(const Stock& s, int axis, double world) {
    return int(std::lround((world - s.geometry().origin[axis]) / kH));
}

void figure(const char* what, double worst_mm) { std::printf("[ figure ] %s: worst %.2g voxel\n", what, worst_mm / kH); }

double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
    const Vec3d d = b - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(p - a - t * d);
}

}  // namespace

TEST(MillClosedForm, BallScallopsOnAFlatFloor) {
    const Tool ball = ball_end_mill(6, 12);
    const double R = 3.0, z_tip = -1.017;
    for (double step : {1.2, 2.0}) {
        Stock s = Stock::box(Vec3d(0, 0, -4), Vec3d(20, 16, 0), kH);
        // Pass centrelines and the crests between them on voxel-centre columns (y = 0.05 + 0.1 n).
        const int passes = 7;
        for (int n = 0; n < passes; ++n) {
            const double y = 2.05 + n * step;
            s.cut(ball, Vec3d(-4, y, z_tip), Vec3d(24, y, z_tip));
        }
        const double scallop = R - std::sqrt(R * R - step * step / 4);
        double worst_floor = 0.0, worst_crest = 0.0, worst_height = 0.0;
        for (int n = 1; n + 1 < passes; ++n) {
            const int j_line = index_of(s, 1, 2.05 + n * step), j_crest = index_of(s, 1, 2.05 + (n + 0.5) * step);
            for (int i = index_of(s, 0, 5.0); i <= index_of(s, 0, 15.0); ++i) {
                const double floor = surface_z(s, i, j_line), crest = surface_z(s, i, j_crest);
                worst_floor = std::max(worst_floor, std::abs(floor - z_tip));
                worst_crest = std::max(worst_crest, std::abs(crest - (z_tip + scallop)));
                worst_height = std::max(worst_height, std::abs((crest - floor) - scallop));
            }
        }
        std::printf("[ figure ] stepover %.1f mm: scallop %.4f mm expected\n", step, scallop);
        figure("scallop height", worst_height);
        figure("scallop floor", worst_floor);
        figure("scallop crest", worst_crest);
        EXPECT_LE(worst_height, 0.1 * kH) << "stepover " << step;
        EXPECT_LE(worst_floor, 0.1 * kH);
        EXPECT_LE(worst_crest, 0.1 * kH);
    }
}

TEST(MillClosedForm, FlatSlotWidthAndDepth) {
    Stock s = Stock::box(Vec3d(0, 0, -4), Vec3d(20, 12, 0), kH);
    const Tool flat = flat_end_mill(4, 10);
    const double yc = 6.013, z_tip = -1.537;
    s.cut(flat, Vec3d(-3, yc, z_tip), Vec3d(23, yc, z_tip));
    const int k = index_of(s, 2, -0.75), jc = index_of(s, 1, yc);
    double worst_width = 0.0, worst_depth = 0.0;
    for (int i = index_of(s, 0, 5.0); i <= index_of(s, 0, 15.0); ++i) {
        const double y_lo = crossing_y(s, i, jc, -1, k), y_hi = crossing_y(s, i, jc, +1, k);
        worst_width = std::max(worst_width, std::abs((y_hi - y_lo) - 4.0));
        for (int j = index_of(s, 1, yc - 1.5); j <= index_of(s, 1, yc + 1.5); ++j)
            worst_depth = std::max(worst_depth, std::abs(surface_z(s, i, j) - z_tip));
    }
    figure("slot width", worst_width);
    figure("slot depth", worst_depth);
    EXPECT_LE(worst_width, 0.1 * kH);
    EXPECT_LE(worst_depth, 0.1 * kH);
}

TEST(MillClosedForm, ArcByChordsHasItsRadius) {
    Stock s = Stock::box(Vec3d(0, 0, -4), Vec3d(20, 14, 0), kH);
    const Tool flat = flat_end_mill(2, 10);
    const Vec2d c(10.0, 7.0);
    const double Rc = 5.0, R = 1.0, z_tip = -1.0;
    const int N = 48;  // chords
    auto vertex = [&](int n) {
        const double a = 2.0 * kPi * n / N;
        return Vec3d(c.x + Rc * std::cos(a), c.y + Rc * std::sin(a), z_tip);
    };
    for (int n = 0; n < N; ++n) s.cut(flat, vertex(n), vertex(n + 1));
    const double sagitta = Rc * (1.0 - std::cos(kPi / N));
    // The exact cut: the union of the chords' stadiums of radius R, in the plane.
    auto groove = [&](const Vec2d& p) {
        double d = 1e300;
        for (int n = 0; n < N; ++n) d = std::min(d, segment_distance(Vec3d(p, 0), vertex(n) * Vec3d(1, 1, 0), vertex(n + 1) * Vec3d(1, 1, 0)));
        return d - R;
    };
    const double z = -0.45;  // a voxel-centre plane inside the groove
    double worst_exact = 0.0, worst_nominal = 0.0;
    for (int m = 0; m < 90; ++m) {
        const double a = 2.0 * kPi * (m + 0.37) / 90;
        const Vec2d dir(std::cos(a), std::sin(a));
        auto phi = [&](double r) { return s.sample(Vec3d(c + r * dir, z)); };
        auto cut = [&](double r) { return groove(c + r * dir); };
        for (int wall = 0; wall < 2; ++wall) {
            // Outer wall between Rc and Rc + R + 0.5, inner between Rc - R - 0.5 and Rc.
            const double r0 = wall ? Rc : Rc - R - 0.5, r1 = wall ? Rc + R + 0.5 : Rc;
            const double r_sim = bisect(phi, r0, r1), r_exact = bisect(cut, r0, r1);
            const double nominal = wall ? Rc + R : Rc - R;
            worst_exact = std::max(worst_exact, std::abs(r_sim - r_exact));
            worst_nominal = std::max(worst_nominal, std::abs(r_sim - nominal) - sagitta);
        }
    }
    std::printf("[ figure ] %d chords of a %.0f mm arc: sagitta %.4f mm = %.3f voxel\n", N, Rc, sagitta, sagitta / kH);
    figure("arc wall radius vs the chords' exact cut", worst_exact);
    figure("arc wall radius vs nominal, beyond the sagitta", std::max(worst_nominal, 0.0));
    EXPECT_LE(worst_exact, 0.1 * kH);
    EXPECT_LE(worst_nominal, 0.1 * kH);
}

TEST(MillClosedForm, PlungesLeaveTheToolsShape) {
    Stock s = Stock::box(Vec3d(0, 0, -5), Vec3d(24, 12, 0), kH);
    const double z_tip = -2.337;
    // Flat: a flat floor of radius 2 at the programmed depth, a wall of radius 2.
    const Vec2d cf(6.013, 6.021);
    s.cut(flat_end_mill(4, 10), Vec3d(cf, 2.0), Vec3d(cf, z_tip));
    // Ball: the hemisphere z = tip + R - sqrt(R^2 - rho^2).
    const Vec2d cb(16.5, 6.0);
    s.cut(ball_end_mill(6, 10), Vec3d(cb, 2.0), Vec3d(cb, z_tip));
    double worst_floor = 0.0, worst_wall = 0.0, worst_ball = 0.0;
    const GridGeometry& g = s.geometry();
    for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i) {
            const Vec3d p = g.world_from_index(Vec3d(i, j, 0));
            const double rf = glm::length(Vec2d(p) - cf), rb = glm::length(Vec2d(p) - cb);
            if (rf < 1.8) worst_floor = std::max(worst_floor, std::abs(surface_z(s, i, j) - z_tip));
            if (rb < 2.5)
                worst_ball = std::max(worst_ball, std::abs(surface_z(s, i, j) - (z_tip + 3.0 - std::sqrt(9.0 - rb * rb))));
        }
    for (int m = 0; m < 60; ++m) {
        const double a = 2.0 * kPi * (m + 0.5) / 60;
        const Vec2d dir(std::cos(a), std::sin(a));
        const double r = bisect([&](double r) { return s.sample(Vec3d(cf + r * dir, -1.05)); }, 1.0, 3.0);
        worst_wall = std::max(worst_wall, std::abs(r - 2.0));
    }
    figure("flat plunge floor", worst_floor);
    figure("flat plunge wall radius", worst_wall);
    figure("ball plunge hemisphere", worst_ball);
    EXPECT_LE(worst_floor, 0.1 * kH);
    EXPECT_LE(worst_wall, 0.1 * kH);
    EXPECT_LE(worst_ball, 0.1 * kH);
}

TEST(MillClosedForm, WorkGrowsWithTheSweptVolume) {
    const Vec3d lo(0, 0, -5), hi(40, 40, 0);
    const Tool ball = ball_end_mill(6, 20);
    struct Case {
        Vec3d a, b;
    };
    for (const Case& m : {Case{Vec3d(3, 3, -2), Vec3d(37, 37, -2)}, Case{Vec3d(3, 37, -0.5), Vec3d(37, 3, -3)}}) {
        Stock s = Stock::box(lo, hi, kH);
        const CutStats st = s.cut(ball, m.a, m.b);
        // Truth: voxels of the stock inside the swept solid, counted over the move's box.
        const GridGeometry& g = s.geometry();
        uint64_t inside = 0, box_voxels = 0;
        const Vec3d blo = glm::min(m.a, m.b) - Vec3d(3, 3, 0), bhi = glm::max(m.a, m.b) + Vec3d(3, 3, 20);
        for (int k = 0; k < g.dims.z; ++k)
            for (int j = 0; j < g.dims.y; ++j)
                for (int i = 0; i < g.dims.x; ++i) {
                    const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                    if (glm::any(glm::lessThan(p, blo)) || glm::any(glm::greaterThan(p, bhi))) continue;
                    ++box_voxels;
                    inside += box_sdf(p, lo, hi) < 0.0 && swept_sdf(ball, m.a, m.b, p) < 0.0;
                }
        std::printf("[ figure ] diagonal move: %llu voxels visited, %llu evaluated, %llu swept in stock, %llu in its box\n",
                    (unsigned long long)st.voxels_visited, (unsigned long long)st.voxels_evaluated,
                    (unsigned long long)inside, (unsigned long long)box_voxels);
        EXPECT_GE(st.voxels_visited, inside);
        EXPECT_LE(st.voxels_visited, 4 * inside);
        EXPECT_LE(st.voxels_evaluated, st.voxels_visited);
        EXPECT_LT(st.voxels_visited * 3, box_voxels);  // a scan of the move's box would visit more
        EXPECT_NEAR(st.removed_mm3, double(inside) * kH * kH * kH, 0.02 * double(inside) * kH * kH * kH);
    }
}

TEST(MillClosedForm, BandHoldsTheDistanceToTheCut) {
    // A ball's sweep below its centres is the capsule about the centre segment, horizontal or
    // ramped: near the groove phi must be R - |x - segment| (clamped to the band).
    const Tool ball = ball_end_mill(6, 20);
    struct Case {
        Vec3d a, b;
        const char* name;
    };
    for (const Case& m : {Case{Vec3d(2, 6.03, -2.21), Vec3d(18, 6.03, -2.21), "horizontal cut"},
                          Case{Vec3d(2, 4.0, -1.2), Vec3d(18, 8.1, -2.9), "ramp cut"}}) {
        Stock s = Stock::box(Vec3d(0, 0, -6), Vec3d(20, 12, 0), kH);
        s.cut(ball, m.a, m.b);
        const Vec3d ca = m.a + Vec3d(0, 0, 3), cb = m.b + Vec3d(0, 0, 3);
        const double z_max = std::min(m.a.z, m.b.z) + 3.0;
        const GridGeometry& g = s.geometry();
        double worst = 0.0;
        uint64_t checked = 0;
        for (int k = 0; k < g.dims.z; ++k)
            for (int j = 0; j < g.dims.y; ++j)
                for (int i = index_of(s, 0, 6.0); i <= index_of(s, 0, 14.0); ++i) {
                    const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                    // Below the centres, and off the stock's faces (their own distance is there).
                    if (p.z > z_max || p.z > -0.6 || p.z < -5.4 || p.y < 0.6 || p.y > 11.4) continue;
                    const double phi = s.sdf(i, j, k);
                    if (std::abs(phi) >= s.band() - kH) continue;
                    worst = std::max(worst, std::abs(phi - (3.0 - segment_distance(p, ca, cb))));
                    ++checked;
                }
        figure(m.name, worst);
        EXPECT_GT(checked, 10000u);
        EXPECT_LE(worst, 0.05 * kH) << m.name;
    }
}

TEST(MillClosedForm, BullRampBandHoldsTheMinimisersDistance) {
    // No closed form for a bull-nose ramp: the band must hold minus the minimum over t of the
    // cutter's distance, found here by brute force (t sampled every 1/2000, then refined).
    const Tool bull = bull_nose_mill(6, 1, 12);
    const Vec3d a(2, 4.0, -1.2), b(18, 8.1, -2.9);
    Stock s = Stock::box(Vec3d(0, 0, -6), Vec3d(20, 12, 0), kH);
    s.cut(bull, a, b);
    auto brute = [&](const Vec3d& x) {
        auto f = [&](double t) { return cutter_sdf(bull, x - a - t * (b - a)); };
        int best = 0;
        double fb = f(0.0);
        for (int i = 1; i <= 2000; ++i)
            if (double v = f(i / 2000.0); v < fb) fb = v, best = i;
        for (int i = 0; i <= 200; ++i) fb = std::min(fb, f(std::clamp((best - 1 + i / 100.0) / 2000.0, 0.0, 1.0)));
        return fb;
    };
    const GridGeometry& g = s.geometry();
    double worst = 0.0;
    int checked = 0;
    for (int k = 0; k < g.dims.z; k += 2)
        for (int j = 0; j < g.dims.y; j += 3)
            for (int i = index_of(s, 0, 8.0); i <= index_of(s, 0, 12.0); i += 3) {
                const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                if (p.z > -0.6 || p.z < -5.4 || p.y < 0.6 || p.y > 11.4) continue;  // off the stock's faces
                const double phi = s.sdf(i, j, k);
                if (std::abs(phi) >= s.band() - kH) continue;
                worst = std::max(worst, std::abs(phi + brute(p)));
                ++checked;
            }
    figure("bull-nose ramp band vs brute force", worst);
    EXPECT_GT(checked, 300);
    EXPECT_LE(worst, 0.05 * kH);
}
