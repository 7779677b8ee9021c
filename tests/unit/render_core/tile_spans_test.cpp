// TileSpans on a grid whose answer is known: a row of 2-voxel cells along x with two occupied
// cells far apart, a probe along the row. Expected: with margin m, the spans start one probe step
// before the first point whose cell is within m cells of an occupied one and end at the first
// point beyond m cells after it; a gap shorter than kMinGap points is kept inside a span; after
// the last span nothing is left.
#include <gtest/gtest.h>

#include "integrator/tile_spans.h"

namespace voxray {
namespace {

// 201 voxels along x (100 cells of 2), 3 along y and z; cells `occupied` set.
OccupiedSamples row_of_cells(std::initializer_list<int> occupied) {
    std::vector<uint8_t> cells(100, 0);
    for (int c : occupied) cells[size_t(c)] = 1;
    return OccupiedSamples(cells, Vec3i(100, 1, 1), 2, Vec3i(201, 3, 3));
}

// The probe along the row's middle from x = 0, a point per voxel: point k is at x = k, in cell
// k / 2 (199 and 200 read cell 99: the reconstruction cell stops at n - 2).
OccupiedSamples::Ray probe() { return OccupiedSamples::Ray{Vec3f(0.f, 1.f, 1.f), Vec3f(1.f, 0.f, 0.f), 1.f, 0.f, 200.f}; }

TEST(TileSpans, SpansAroundTheOccupiedCellsWithTheMargin) {
    const OccupiedSamples scan = row_of_cells({20, 70});
    TileSpans spans(scan, probe(), 0, 1);
    // Cell 20 (points 40, 41) with margin 1: cells 19 to 21 are near, points 38 to 43. The span
    // starts a step before 38 and ends at the first far point, 44.
    const Interval first = spans.next_after(-1e9f);
    EXPECT_EQ(first.t0, 37.f);
    EXPECT_EQ(first.t1, 44.f);
    EXPECT_EQ(spans.next_after(10.f).t0, 37.f) << "the span holding t = 10's successor";
    // Cell 70: near points 138 to 143.
    const Interval second = spans.next_after(44.f);
    EXPECT_EQ(second.t0, 137.f);
    EXPECT_EQ(second.t1, 144.f);
    EXPECT_TRUE(spans.next_after(144.f).empty()) << "nothing after the last span";
}

TEST(TileSpans, ShortGapsStayInsideASpan) {
    // Near points 38-43 and 58-63 (cells 19-21 and 29-31): a gap of 14 points, under kMinGap.
    static_assert(TileSpans::kMinGap > 14, "the gap must count as short");
    const OccupiedSamples scan = row_of_cells({20, 30});
    TileSpans spans(scan, probe(), 0, 1);
    const Interval one = spans.next_after(-1e9f);
    EXPECT_EQ(one.t0, 37.f);
    EXPECT_EQ(one.t1, 64.f);
    EXPECT_TRUE(spans.next_after(64.f).empty());
}

TEST(TileSpans, NearFromTheStartAndToTheEnd) {
    // Cell 0 is near the probe's first point: the span starts at -infinity; cell 99 holds the
    // last points: the span runs to the end.
    const OccupiedSamples scan = row_of_cells({0, 99});
    TileSpans spans(scan, probe(), 0, 2);
    const Interval first = spans.next_after(-1e9f);
    EXPECT_EQ(first.t0, -kInfinity);
    EXPECT_EQ(first.t1, 6.f);  // cells 0-2 near: points 0-5
    const Interval last = spans.next_after(6.f);
    EXPECT_EQ(last.t0, 193.f);  // cells 97-99 near: points 194-200
    EXPECT_EQ(last.t1, kInfinity);
    // Nothing occupied: no span at all.
    const OccupiedSamples none = row_of_cells({});
    TileSpans empty(none, probe(), 0, 2);
    EXPECT_TRUE(empty.next_after(-1e9f).empty());
    EXPECT_FALSE(TileSpans().active());
}

}  // namespace
}  // namespace voxray
