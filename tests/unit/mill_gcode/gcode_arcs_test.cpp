// G2/G3 arcs against hand-computed centres and sweeps in the three planes, I/J/K and R forms,
// full circles, helices, inches, G90.1, the radius tolerances, and arc_points against the
// sagitta closed form.
#include "gcode_test_util.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

Move only_arc(const std::string& text) {
    const GcodeProgram p = parse_gcode(text, "arc.nc");
    EXPECT_FALSE(p.moves.empty());
    return p.moves.empty() ? Move{} : p.moves.back();
}

// 2 asin(4/5): the small angle of a chord of 8 on a circle of radius 5 (a 3-4-5 triangle).
const double kSmall345 = 2.0 * std::asin(0.8);

std::string error_of(const std::string& text) { return test::gcode_error(text, "arc.nc"); }

void expect_near(const Vec3d& got, const Vec3d& want, double tol = 1e-9) { test::expect_near(got, want, tol); }

}  // namespace

TEST(GcodeArcs, IjkInXyBothDirections) {
    // From (10, 0) about the origin: G3 to (0, 10) is a quarter turn counter-clockwise, G2 to
    // (0, -10) a quarter clockwise, G2 to (0, 10) three quarters clockwise.
    Move m = only_arc("G0 X10\nG3 X0 Y10 I-10 J0\n");
    EXPECT_EQ(m.kind, MoveKind::arc_ccw);
    EXPECT_EQ(m.plane, 17);
    expect_near(m.centre, Vec3d(0, 0, 0));
    expect_near(m.to, Vec3d(0, 10, 0));
    EXPECT_NEAR(m.sweep, kPi / 2, 1e-12);
    EXPECT_NEAR(arc_radius(m), 10.0, 1e-12);
    EXPECT_NEAR(arc_length(m), 5 * kPi, 1e-9);
    m = only_arc("G0 X10\nG2 X0 Y-10 I-10\n");  // J omitted: 0
    EXPECT_EQ(m.kind, MoveKind::arc_cw);
    expect_near(m.centre, Vec3d(0, 0, 0));
    EXPECT_NEAR(m.sweep, -kPi / 2, 1e-12);
    m = only_arc("G0 X10\nG2 X0 Y10 I-10\n");
    EXPECT_NEAR(m.sweep, -3 * kPi / 2, 1e-12);
}

TEST(GcodeArcs, RFormSmallAndLargeInXy) {
    // From (0,0) to (8,0) with |R| = 5: the centre is 3 off the chord's midpoint (4, 0); left of
    // the direction of travel (+Y) for a counter-clockwise arc under half a turn.
    Move m = only_arc("G0 X0\nG3 X8 Y0 R5\n");
    expect_near(m.centre, Vec3d(4, 3, 0));
    EXPECT_NEAR(m.sweep, kSmall345, 1e-12);
    m = only_arc("G0 X0\nG2 X8 Y0 R5\n");
    expect_near(m.centre, Vec3d(4, -3, 0));
    EXPECT_NEAR(m.sweep, -kSmall345, 1e-12);
    m = only_arc("G0 X0\nG3 X8 Y0 R-5\n");  // the large arc
    expect_near(m.centre, Vec3d(4, -3, 0));
    EXPECT_NEAR(m.sweep, 2 * kPi - kSmall345, 1e-12);
    m = only_arc("G0 X0\nG2 X8 Y0 R-5\n");
    expect_near(m.centre, Vec3d(4, 3, 0));
    EXPECT_NEAR(m.sweep, -(2 * kPi - kSmall345), 1e-12);
    EXPECT_NEAR(arc_radius(m), 5.0, 1e-12);
}

TEST(GcodeArcs, IjkAndRInZx) {
    // G18: the plane is (Z, X) and counter-clockwise turns Z towards X (positive about +Y).
    // From (X0, Z10) about the origin to (X10, Z0): a quarter turn counter-clockwise.
    Move m = only_arc("G0 Z10\nG18 G3 X10 Z0 I0 K-10\n");
    EXPECT_EQ(m.plane, 18);
    expect_near(m.centre, Vec3d(0, 0, 0));
    EXPECT_NEAR(m.sweep, kPi / 2, 1e-12);
    m = only_arc("G0 Z10\nG18 G2 X-10 Z0 K-10\n");
    EXPECT_NEAR(m.sweep, -kPi / 2, 1e-12);
    // R: from the origin to X8 along v; left of +v in (u, v) is -u (-Z), so a G2 arc under half
    // a turn has its centre at +3 Z: (X4, Z3).
    m = only_arc("G18 G2 X8 Z0 R5\n");
    expect_near(m.centre, Vec3d(4, 0, 3));
    EXPECT_NEAR(m.sweep, -kSmall345, 1e-12);
    m = only_arc("G18 G3 X8 Z0 R5\n");
    expect_near(m.centre, Vec3d(4, 0, -3));
    EXPECT_NEAR(m.sweep, kSmall345, 1e-12);
}

TEST(GcodeArcs, IjkAndRInYz) {
    // G19: the plane is (Y, Z), counter-clockwise turns Y towards Z (positive about +X).
    Move m = only_arc("G0 Y10\nG19 G2 Y0 Z-10 J-10 K0\n");
    EXPECT_EQ(m.plane, 19);
    expect_near(m.centre, Vec3d(0, 0, 0));
    EXPECT_NEAR(m.sweep, -kPi / 2, 1e-12);
    m = only_arc("G0 Y10\nG19 G3 Y0 Z10 J-10\n");
    EXPECT_NEAR(m.sweep, kPi / 2, 1e-12);
    // R: from the origin to Y8 along u; left of +u is +v (+Z): G3 centre at (Y4, Z3).
    m = only_arc("G19 G3 Y8 Z0 R5\n");
    expect_near(m.centre, Vec3d(0, 4, 3));
    EXPECT_NEAR(m.sweep, kSmall345, 1e-12);
    m = only_arc("G19 G2 Y8 Z0 R-5\n");
    expect_near(m.centre, Vec3d(0, 4, 3));
    EXPECT_NEAR(m.sweep, -(2 * kPi - kSmall345), 1e-12);
}

TEST(GcodeArcs, FullCircles) {
    // I/J/K with no axis words, or with the end at the start: a whole turn.
    Move m = only_arc("G0 X10 Y5\nG2 I-10\n");
    expect_near(m.from, Vec3d(10, 5, 0));
    expect_near(m.to, Vec3d(10, 5, 0));
    expect_near(m.centre, Vec3d(0, 5, 0));
    EXPECT_NEAR(m.sweep, -2 * kPi, 1e-12);
    const GcodeProgram p = parse_gcode("G0 X10 Y5\nG3 X10 Y5 I-10 J0\n", "arc.nc");
    EXPECT_NEAR(p.moves.back().sweep, 2 * kPi, 1e-12);
    EXPECT_NEAR(p.cut_length, 20 * kPi, 1e-9);
    // The box holds the whole circle, not only its one end point.
    expect_near(p.bounds_lo, Vec3d(-10, -5, 0));
    expect_near(p.bounds_hi, Vec3d(10, 15, 0));
    EXPECT_NE(error_of("G0 X10\nG2 X10 Y0 R5\n").find("arc.nc:2:11: an R arc cannot end where it starts"), std::string::npos);
}

TEST(GcodeArcs, BoxHoldsTheArcsExtremesInZx) {
    // G18 counter-clockwise half turn from (X0, Z10) about the origin: Z turns towards +X, so
    // the arc passes (X10, Z0) on its way to (X0, Z-10). The box is X 0..10, Z -10..10.
    const GcodeProgram p = parse_gcode("G0 Z10\nG18 G3 X0 Z-10 K-10\n", "arc.nc");
    ASSERT_EQ(p.arc_count, 1u);
    expect_near(p.bounds_lo, Vec3d(0, 0, -10));
    expect_near(p.bounds_hi, Vec3d(10, 0, 10));
    EXPECT_NEAR(p.cut_length, 10 * kPi, 1e-9);
    // Halfway along, the chords are at X10.
    const std::vector<Vec3d> points = arc_points(p.moves[1], 0.01);
    ASSERT_EQ(points.size() % 2, 0u);
    expect_near(points[points.size() / 2 - 1], Vec3d(10, 0, 0));
}

TEST(GcodeArcs, HelixMovesTheNormalAxisLinearly) {
    // Half a turn about the origin, radius 10, dropping 2 in Z.
    const Move m = only_arc("G0 X10\nG3 X-10 Y0 Z-2 I-10\n");
    expect_near(m.centre, Vec3d(0, 0, 0));  // at the start's height
    EXPECT_NEAR(m.sweep, kPi, 1e-12);
    EXPECT_NEAR(arc_length(m), std::hypot(10 * kPi, 2.0), 1e-9);
    for (const Vec3d& q : arc_points(m, 0.01)) {
        const double angle = std::atan2(q.y, q.x);
        const double t = (angle < -1e-9 ? angle + 2 * kPi : angle) / kPi;  // 0..1 along the turn
        EXPECT_NEAR(std::hypot(q.x, q.y), 10.0, 1e-9);
        EXPECT_NEAR(q.z, -2.0 * t, 1e-9);
    }
    expect_near(arc_points(m, 0.01).back(), Vec3d(-10, 0, -2), 0.0);
}

TEST(GcodeArcs, InchesIncrementalAndAbsoluteCentres) {
    Move m = only_arc("G20\nG0 X1\nG3 X0 Y1 I-1\n");
    expect_near(m.to, Vec3d(0, 25.4, 0));
    EXPECT_NEAR(arc_radius(m), 25.4, 1e-12);
    m = only_arc("G0 X10 Y5\nG91\nG3 X-10 Y10 I-10\n");  // incremental end, incremental centre
    expect_near(m.to, Vec3d(0, 15, 0));
    expect_near(m.centre, Vec3d(0, 5, 0));
    m = only_arc("G0 X10 Y5\nG90.1 G3 X0 Y15 I0 J5\n");  // absolute centre
    expect_near(m.centre, Vec3d(0, 5, 0));
    EXPECT_NEAR(m.sweep, kPi / 2, 1e-12);
    // With a work offset an absolute centre moves with the work system.
    GcodeOptions o;
    o.work_offsets[54] = Vec3d(100, 0, 0);
    m = parse_gcode("G0 X10 Y5\nG90.1 G3 X0 Y15 I0 J5\n", "arc.nc", o).moves.back();
    expect_near(m.centre, Vec3d(100, 5, 0));
    EXPECT_NE(error_of("G90.1 G0 X10\nG3 X0 Y10 I0\n").find("arc.nc:2:1: G90.1 (absolute arc centres) needs both I and J"),
              std::string::npos);
}

TEST(GcodeArcs, RadiusTooSmallAndWithinTolerance) {
    EXPECT_NE(error_of("G2 X10 Y0 R4\n").find("arc.nc:1:11: R: radius 4.0000 mm is too small for the chord of 10.0000 mm "
                                              "from start to end; it must be at least 5.0000 mm"),
              std::string::npos)
        << error_of("G2 X10 Y0 R4\n");
    // 0.0005 mm short of the half-chord is within max(0.002 mm, 1e-4 r): a half circle.
    const Move m = only_arc("G2 X10 Y0 R4.9995\n");
    expect_near(m.centre, Vec3d(5, 0, 0));
    EXPECT_NEAR(std::abs(m.sweep), kPi, 1e-12);
}

TEST(GcodeArcs, IjkStartAndEndRadiiMustAgree) {
    // r = 10: the tolerance is max(0.002, 0.001) = 0.002 mm.
    EXPECT_NE(error_of("G0 X10\nG3 X0 Y10.01 I-10\n")
                  .find("arc.nc:2:1: arc start radius 10.0000 mm and end radius 10.0100 mm differ by 0.0100 mm, more than "
                        "the tolerance max(0.002 mm, 1e-4 * radius) = 0.0020 mm"),
              std::string::npos);
    EXPECT_NO_THROW(only_arc("G0 X10\nG3 X0 Y10.0015 I-10\n"));
    // r = 100: 1e-4 r = 0.01 mm.
    EXPECT_NO_THROW(only_arc("G0 X100\nG3 X0 Y100.009 I-100\n"));
    EXPECT_NE(error_of("G0 X100\nG3 X0 Y100.011 I-100\n").find("more than the tolerance"), std::string::npos);
    // The end is reached exactly even when the radius drifts.
    const Move m = only_arc("G0 X10\nG3 X0 Y10.0015 I-10\n");
    expect_near(arc_points(m, 0.001).back(), Vec3d(0, 10.0015, 0), 0.0);
}

TEST(GcodeArcs, CentreWordsMustFitTheArc) {
    EXPECT_NE(error_of("G2 X10\n").find("arc.nc:1:1: arc without a centre: give I and J (G17 (XY)) or R"), std::string::npos);
    EXPECT_NE(error_of("G18 G2 X10\n").find("give K and I (G18 (ZX)) or R"), std::string::npos);
    EXPECT_NE(error_of("G2 X10 I5 K1\n").find("arc.nc:1:11: K is not used by a G17 (XY) arc"), std::string::npos);
    EXPECT_NE(error_of("G2 X10 I5 R5\n").find("arc.nc:1:11: give either R or I and J, not both"), std::string::npos);
    EXPECT_NE(error_of("G1 X10 I5\n").find("arc.nc:1:8: I is only read by arcs"), std::string::npos);
    EXPECT_NE(error_of("G2 X10 I0 J0\n").find("arc of radius zero"), std::string::npos);
    EXPECT_NE(error_of("G53 G2 X10 I5\n").find("G53 (machine coordinates) moves with G0 or G1 only"), std::string::npos);
}

TEST(GcodeArcs, ChordCountIsTheClosedFormAndSagittaStaysWithinTolerance) {
    struct Case {
        const char* program;
        double tolerance;
        size_t by_hand;  // ceil(|sweep| / (2 acos(1 - tol / r))), worked out on paper
    };
    // r = 10, a quarter turn, tol 0.01: 2 acos(0.999) = 0.0894502, (pi/2) / that = 17.56 -> 18.
    // r = 10, a full circle, tol 0.1: 2 acos(0.99) = 0.2830789, 2 pi / that = 22.20 -> 23.
    // r = 5, 3/4 turn, tol 0.001: 2 acos(0.9998) = 0.0400007, 4.712389 / that = 117.8 -> 118.
    // r = 1, a half turn, tol 5 (more than r): one chord per half turn -> 1.
    const Case cases[] = {{"G0 X10\nG3 X0 Y10 I-10\n", 0.01, 18},
                          {"G0 X10\nG2 I-10\n", 0.1, 23},
                          {"G0 X5\nG2 X0 Y5 I-5\n", 0.001, 118},
                          {"G0 X1\nG3 X-1 Y0 I-1\n", 5.0, 1}};
    for (const Case& c : cases) {
        const Move m = only_arc(c.program);
        const std::vector<Vec3d> points = arc_points(m, c.tolerance);
        EXPECT_EQ(points.size(), c.by_hand) << c.program;
        EXPECT_EQ(arc_chord_count(m, c.tolerance), c.by_hand);
        const double r = arc_radius(m);
        Vec3d previous = m.from;
        double worst = 0.0;
        for (const Vec3d& q : points) {
            EXPECT_NEAR(glm::length(q - m.centre), r, 1e-9);  // on the arc
            worst = std::max(worst, r - glm::length(0.5 * (previous + q) - m.centre));  // sagitta
            previous = q;
        }
        EXPECT_LE(worst, c.tolerance + 1e-12) << c.program;
        // One chord fewer would not do: the count is the least.
        if (c.by_hand > 1) {
            EXPECT_GT(r * (1 - std::cos(std::abs(m.sweep) / (2.0 * double(c.by_hand - 1)))), c.tolerance);
        }
    }
}

TEST(GcodeArcs, ArcPointsRefusesBadInput) {
    const Move m = only_arc("G0 X10\nG3 X0 Y10 I-10\n");
    EXPECT_THROW(arc_points(m, 0.0), Error);
    EXPECT_THROW(arc_points(m, -1.0), Error);
    EXPECT_THROW(arc_points(m, std::nan("")), Error);
    Move line = m;
    line.kind = MoveKind::linear;
    EXPECT_THROW(arc_points(line, 0.1), Error);
    // A tolerance so fine that the arc would need more than kMaxArcChords chords.
    try {
        arc_points(only_arc("G0 X100000\nG2 I-100000\n"), 1e-9);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("raise the tolerance"), std::string::npos);
    }
}
