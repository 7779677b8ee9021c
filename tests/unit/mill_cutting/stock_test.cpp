// The voxel stock: initial shapes against their closed-form distances and volumes, sparse
// storage, the memory cap, removed volumes, determinism over thread counts, collisions.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cstring>

#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/swept_volume.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(MillStock, BoxIsItsClampedDistanceAndVolume) {
    const Vec3d lo(0, 0, -5), hi(10, 8, 0.03);
    const Stock s = Stock::box(lo, hi, 0.1);
    const GridGeometry& g = s.geometry();
    EXPECT_NEAR(s.band(), 0.3, 1e-15);
    const double q = s.band() / 32767.0;  // quantisation step
    double worst = 0.0;
    for (int k = 0; k < g.dims.z; k += 3)
        for (int j = 0; j < g.dims.y; j += 5)
            for (int i = 0; i < g.dims.x; i += 7) {
                const double ref = std::clamp(box_sdf(g.world_from_index(Vec3d(i, j, k)), lo, hi), -s.band(), s.band());
                worst = std::max(worst, std::abs(s.sdf(i, j, k) - ref));
            }
    EXPECT_LE(worst, 0.5 * q + 1e-12);
    // Occupancy sums to the volume: exact for the faces, the edges and corners cost a little.
    EXPECT_NEAR(s.material_volume(), 10 * 8 * 5.03, 1e-3 * 10 * 8 * 5.03);
    // Trilinear between voxel centres through the top face (at z = 0.03, on a voxel centre's
    // plane ... 0.05 is the first centre above 0): the distance is linear there.
    EXPECT_NEAR(s.sample(Vec3d(5.02, 4.01, 0.0)), -0.03, 1e-4);
    EXPECT_NEAR(s.sample(Vec3d(5.02, 4.01, 0.1)), 0.07, 1e-4);
    EXPECT_DOUBLE_EQ(s.sdf(-1, 0, 0), s.band());  // outside the grid: air
}

TEST(MillStock, StorageIsSparse) {
    // 20 voxels of air around the block, so that some bricks are all air; like the default
    // margin it puts the low faces mid-brick, where the band fits in one brick.
    const Vec3d lo(0), hi(40, 40, 10);
    const Stock s(Stock::grid_around(lo, hi, 0.1, 20), [&](const Vec3d& p) { return box_sdf(p, lo, hi); });
    const BrickCounts c = s.brick_counts();
    const Vec3i bd = s.brick_dims();
    EXPECT_EQ(c.material + c.air + c.allocated, uint64_t(bd.x) * bd.y * bd.z);
    EXPECT_GT(c.material, 0u);
    EXPECT_GT(c.air, 0u);
    // Only the bricks at the six faces hold voxels: the surface area / brick face, times one or
    // two layers (two where the band of a face straddles a brick boundary).
    const double face_bricks = 2.0 * (40 * 40 + 2 * 40 * 10) / (0.8 * 0.8);
    EXPECT_LT(double(c.allocated), 2.0 * face_bricks);
    EXPECT_GT(double(c.allocated), 0.9 * face_bricks);
    EXPECT_EQ(s.memory_bytes(), size_t(c.allocated) * 1024 + size_t(c.material + c.air + c.allocated) * 9);
    // A thin 10 mm plate: a quarter of a dense int16 grid; a cube would need far less.
    const double dense = 2.0 * double(s.geometry().voxel_count());
    EXPECT_LT(double(s.memory_bytes()), 0.25 * dense);
}

TEST(MillStock, CylinderMatchesItsClosedForm) {
    const Stock s = Stock::cylinder(Vec3d(1, 2, -3), 4.0, 3.0, 0.1);
    EXPECT_NEAR(s.material_volume(), kPi * 16 * 3, 2e-3 * kPi * 16 * 3);
    const GridGeometry& g = s.geometry();
    for (int k = 0; k < g.dims.z; k += 4)
        for (int j = 0; j < g.dims.y; j += 3)
            for (int i = 0; i < g.dims.x; i += 3) {
                const double ref = std::clamp(cylinder_z_sdf(g.world_from_index(Vec3d(i, j, k)), Vec3d(1, 2, -3), 4.0, 3.0),
                                              -s.band(), s.band());
                ASSERT_NEAR(s.sdf(i, j, k), ref, 1e-4 * s.band());
            }
}

TEST(MillStock, RefusesWhatWouldExceedTheCapOrIsNotCubic) {
    StockOptions small;
    small.memory_cap_bytes = 1 << 20;
    // 1000 x 1000 x 1000 voxels: a brick grid of 1.9M bricks does not fit in 1 MiB.
    EXPECT_NE(error_of([&] { Stock::box(Vec3d(0), Vec3d(100), 0.1, small); }).find("more than the memory cap of 1 MiB"),
              std::string::npos);
    // Sizes that would overflow an int are refused before anything is allocated.
    EXPECT_NE(error_of([] { Stock::box(Vec3d(0), Vec3d(1e9, 1, 1), 1e-3); }).find("is too many"), std::string::npos);
    GridGeometry g;
    g.dims = Vec3i(10);
    g.spacing = Vec3d(0.1, 0.1, 0.2);
    EXPECT_NE(error_of([&] { Stock(g, [](const Vec3d&) { return -1.0; }); }).find("voxels must be cubes"), std::string::npos);
    g.spacing = Vec3d(0.1);
    StockOptions thin;
    thin.band_voxels = 1.0;
    EXPECT_NE(error_of([&] { Stock(g, [](const Vec3d&) { return -1.0; }, thin); }).find("band_voxels must be in [1.5, 16]"),
              std::string::npos);
    // The dense copy is checked too.
    StockOptions cap;
    cap.memory_cap_bytes = 150000;  // the dense copy needs 48 x 48 x 18 x 4 = 166 kB
    const Stock s = Stock::box(Vec3d(0), Vec3d(4, 4, 1), 0.1, cap);
    EXPECT_NE(error_of([&] { s.to_volume(); }).find("a dense copy needs"), std::string::npos);
}

TEST(MillStock, ACutNeedingMoreThanTheCapIsRefusedBeforeItStarts) {
    StockOptions cap;
    const Stock probe = Stock::box(Vec3d(0), Vec3d(20, 20, 5), 0.1);
    cap.memory_cap_bytes = probe.memory_bytes() + 20 * 1024;  // room for 20 more bricks
    Stock s = Stock::box(Vec3d(0), Vec3d(20, 20, 5), 0.1, cap);
    const Tool flat = flat_end_mill(10, 20);
    const std::string e = error_of([&] { s.cut(flat, Vec3d(5, 5, 2), Vec3d(15, 15, 2)); });
    EXPECT_NE(e.find("more than the memory cap"), std::string::npos) << e;
    EXPECT_DOUBLE_EQ(s.material_volume(), probe.material_volume());  // nothing was cut
}

TEST(MillStock, DenseCopyIsTheSignedDistance) {
    Stock s = Stock::box(Vec3d(0), Vec3d(6, 5, 3), 0.1);
    s.cut(ball_end_mill(4, 10), Vec3d(1, 1, 2), Vec3d(5, 4, 1.5));
    const Volume v = s.to_volume();
    ASSERT_EQ(v.type(), VoxelType::f32);
    EXPECT_EQ(v.dims(), s.geometry().dims);
    EXPECT_EQ(v.geometry().origin, s.geometry().origin);
    const Vec3i d = v.dims();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) ASSERT_EQ(v.value(i, j, k), float(s.sdf(i, j, k)));
    EXPECT_NEAR(v.min_value(), -s.band(), 1e-6);
    EXPECT_NEAR(v.max_value(), s.band(), 1e-6);
}

TEST(MillStock, RemovedVolumeIsTheSlotVolume) {
    Stock s = Stock::box(Vec3d(0), Vec3d(30, 12, 6), 0.1);
    const double before = s.material_volume();
    // A flat 4 mm end mill 1.5 mm deep from (5, 6.03) to (25, 6.03): a stadium 20 x 4 plus a disc.
    const CutStats st = s.cut(flat_end_mill(4, 10), Vec3d(5, 6.03, 4.5), Vec3d(25, 6.03, 4.5));
    const double expected = (20 * 4 + kPi * 4) * 1.5;
    EXPECT_NEAR(st.removed_mm3, expected, 3e-3 * expected);
    EXPECT_NEAR(before - s.material_volume(), st.removed_mm3, 1e-6 * expected);
    EXPECT_GT(st.voxels_changed, 0u);
    EXPECT_LE(st.voxels_evaluated, st.voxels_visited);
    // The same move again removes nothing and evaluates nothing: its voxels are air or decided.
    const CutStats again = s.cut(flat_end_mill(4, 10), Vec3d(5, 6.03, 4.5), Vec3d(25, 6.03, 4.5));
    EXPECT_EQ(again.voxels_changed, 0u);
    EXPECT_DOUBLE_EQ(again.removed_mm3, 0.0);
}

TEST(MillStock, BricksClearedByACutAreFreed) {
    Stock s = Stock::box(Vec3d(0), Vec3d(20, 20, 10), 0.1);
    const BrickCounts before = s.brick_counts();
    // A 16 mm flat end mill plunged 8 mm clears whole bricks.
    const CutStats st = s.cut(flat_end_mill(16, 20), Vec3d(10, 10, 15), Vec3d(10, 10, 2));
    EXPECT_GT(st.bricks_freed, 100u);
    const BrickCounts after = s.brick_counts();
    EXPECT_GT(after.air, before.air + 100);
    EXPECT_EQ(after.allocated, before.allocated + st.bricks_allocated - st.bricks_freed);
    const double expected = kPi * 64 * 8;
    EXPECT_NEAR(st.removed_mm3, expected, 2e-3 * expected);
}

TEST(MillStock, ResultsDoNotDependOnTheThreadCount) {
    const Tool ball = ball_end_mill(6, 12);
    auto run = [&](int threads, bool parallel) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        StockOptions o;
        o.parallel = parallel;
        Stock s = Stock::box(Vec3d(0), Vec3d(30, 30, 10), 0.1, o);
        CutStats total;
        total.add(s.cut(ball, Vec3d(2, 3, 9), Vec3d(28, 25, 4)));   // a ramp down
        total.add(s.cut(ball, Vec3d(28, 25, 4), Vec3d(28, 25, 2)));  // a plunge
        total.add(s.cut(ball, Vec3d(28, 25, 2), Vec3d(3, 20, 2)));   // horizontal
        return std::make_pair(total, s.to_volume());
    };
    const auto [st1, v1] = run(1, true);
    const auto [st2, v2] = run(2, true);
    const auto [st0, v0] = run(2, false);
    EXPECT_EQ(st1.removed_mm3, st2.removed_mm3);
    EXPECT_EQ(st1.removed_mm3, st0.removed_mm3);
    EXPECT_EQ(st1.voxels_changed, st2.voxels_changed);
    ASSERT_EQ(v1.size_bytes(), v2.size_bytes());
    EXPECT_EQ(std::memcmp(v1.bytes().data(), v2.bytes().data(), v1.size_bytes()), 0);
    EXPECT_EQ(std::memcmp(v1.bytes().data(), v0.bytes().data(), v1.size_bytes()), 0);
}

TEST(MillStock, ShankBelowTheTopCollides) {
    Tool t = flat_end_mill(6, 5);
    t.shank_diameter = 8;
    t.shank_length = 30;
    Stock s = Stock::box(Vec3d(0), Vec3d(20, 20, 10), 0.1);
    // Flutes 5 mm long, plunging 7 mm: the shank (radius 4) enters 2 mm of material.
    const CollisionStats deep = s.collision(t, Vec3d(10, 10, 12), Vec3d(10, 10, 3));
    EXPECT_TRUE(deep.any());
    EXPECT_NEAR(deep.volume_mm3, kPi * 16 * 2, 0.02 * kPi * 16 * 2);
    // 4 mm deep: the shank stays above the top.
    EXPECT_FALSE(s.collision(t, Vec3d(10, 10, 12), Vec3d(10, 10, 6)).any());
    // After the flutes have cut a 6 mm hole 7 mm deep, the wider shank still collides ...
    s.cut(t, Vec3d(10, 10, 12), Vec3d(10, 10, 3));
    const CollisionStats after = s.collision(t, Vec3d(10, 10, 12), Vec3d(10, 10, 3));
    EXPECT_NEAR(after.volume_mm3, kPi * (16 - 9) * 2, 0.05 * kPi * 7 * 2);
    // ... a holder too, when it reaches down into material.
    t.holder_diameter = 30, t.holder_length = 10;
    t.shank_length = 1;
    EXPECT_GT(s.collision(t, Vec3d(10, 10, 12), Vec3d(10, 10, 3)).volume_mm3, after.volume_mm3);
}

TEST(MillStock, MoveInAirTouchesNothing) {
    Stock s = Stock::box(Vec3d(0), Vec3d(40, 40, 10), 0.1);
    const BrickCounts before = s.brick_counts();
    const Tool ball = ball_end_mill(6, 20);
    // A rapid 5 mm above the top, across the whole stock.
    const CutStats st = s.cut(ball, Vec3d(-5, -5, 15), Vec3d(45, 45, 15));
    EXPECT_EQ(st.voxels_visited, 0u);
    EXPECT_EQ(st.voxels_changed, 0u);
    EXPECT_DOUBLE_EQ(st.removed_mm3, 0.0);
    const BrickCounts after = s.brick_counts();
    EXPECT_EQ(after.allocated, before.allocated);
    // A move entirely outside the grid is a no-op too; a non-finite one an error.
    const Vec3d nan(std::numeric_limits<double>::quiet_NaN());
    EXPECT_NE(error_of([&] { s.cut(ball, nan, Vec3d(0)); }).find("must be finite"), std::string::npos);
    EXPECT_NE(error_of([&] { s.collision(ball, Vec3d(0), Vec3d(1, 0, kInfinity)); }).find("must be finite"), std::string::npos);
    EXPECT_EQ(s.cut(ball, Vec3d(-100, -100, -100), Vec3d(-90, -100, -100)).voxels_visited, 0u);
}
