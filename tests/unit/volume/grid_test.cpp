// index <-> world: the one mapping every deviation figure depends on (DESIGN "Coordinates").
#include <gtest/gtest.h>

#include "voxray/volume/volume.h"

using namespace voxray;

TEST(GridGeometry, OriginIsTheCentreOfTheFirstVoxel) {
    GridGeometry g;
    g.dims = {4, 5, 6};
    g.spacing = {0.5, 2.0, 1.5};
    g.origin = {10.0, -3.0, 7.0};
    EXPECT_EQ(g.world_from_index({0, 0, 0}), Vec3d(10.0, -3.0, 7.0));
    EXPECT_EQ(g.world_from_index({1, 1, 1}), Vec3d(10.5, -1.0, 8.5));
    EXPECT_EQ(g.world_from_index({3, 4, 5}), Vec3d(11.5, 5.0, 14.5));
    Bounds3f b = g.world_bounds();
    EXPECT_FLOAT_EQ(b.lo.x, 10.f);
    EXPECT_FLOAT_EQ(b.hi.z, 14.5f);
}

TEST(GridGeometry, DirectionMatrixRotatesAxesAndInverts) {
    GridGeometry g;
    g.dims = {3, 3, 3};
    g.spacing = {0.9570312, 0.9570312, 1.5};
    // InVesalius' convention for its STL: x = i*sx, y = -j*sy, z = k*sz.
    g.direction = Mat3d(Vec3d(1, 0, 0), Vec3d(0, -1, 0), Vec3d(0, 0, 1));
    Vec3d w = g.world_from_index({2, 1, 1});
    EXPECT_NEAR(w.x, 2 * 0.9570312, 1e-12);
    EXPECT_NEAR(w.y, -0.9570312, 1e-12);
    EXPECT_NEAR(w.z, 1.5, 1e-12);
    Vec3d back = g.index_from_world(w);
    EXPECT_NEAR(back.x, 2.0, 1e-12);
    EXPECT_NEAR(back.y, 1.0, 1e-12);
    EXPECT_NEAR(back.z, 1.0, 1e-12);
    // An oblique (non-axis) direction round-trips too.
    double c = std::cos(0.3), s = std::sin(0.3);
    g.direction = Mat3d(Vec3d(c, s, 0), Vec3d(-s, c, 0), Vec3d(0, 0, 1));
    Vec3d p = g.index_from_world(g.world_from_index({1.25, 0.5, 2.0}));
    EXPECT_NEAR(p.x, 1.25, 1e-12);
    EXPECT_NEAR(p.y, 0.5, 1e-12);
}

TEST(Volume, KeepsNativeTypeAndMeasuresRange) {
    GridGeometry g;
    g.dims = {2, 2, 2};
    Volume v(g, VoxelType::i16);
    EXPECT_EQ(v.size_bytes(), 16u);
    v.set_value(1, 1, 1, -1024.4);
    v.set_value(0, 1, 0, 70000);  // clamps to i16 max
    v.update_range();
    EXPECT_EQ(v.min_value(), -1024);
    EXPECT_EQ(v.max_value(), 32767);
    EXPECT_EQ(v.data<int16_t>()[v.index(1, 1, 1)], -1024);
}

TEST(Volume, NanVoxelsAreCountedNotRanged) {
    GridGeometry g;
    g.dims = {3, 1, 1};
    Volume v(g, VoxelType::f32);
    v.data<float>()[0] = 1.f;
    v.data<float>()[1] = std::nanf("");
    v.data<float>()[2] = 5.f;
    v.update_range();
    EXPECT_EQ(v.nan_count(), 1u);
    EXPECT_EQ(v.min_value(), 1.0);
    EXPECT_EQ(v.max_value(), 5.0);
}

TEST(VoxelType, ParsesCommonSpellings) {
    EXPECT_EQ(parse_voxel_type("MET_USHORT"), VoxelType::u16);
    EXPECT_EQ(parse_voxel_type("short"), VoxelType::i16);
    EXPECT_EQ(parse_voxel_type("uchar"), VoxelType::u8);
    EXPECT_EQ(parse_voxel_type("float"), VoxelType::f32);
    EXPECT_FALSE(parse_voxel_type("double").has_value());
    EXPECT_EQ(voxel_size(VoxelType::i32), 4u);
}
