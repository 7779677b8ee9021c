// Reading VDB files written directly with the OpenVDB API (the ground truth: known active
// voxels, background and transform), not by voxray's writer: sparse semantics, grid choice by
// name and the default, the error for a missing grid, half and double grids, and the refusal of
// a frustum transform.
#include <openvdb/io/File.h>
#include <openvdb/math/Maps.h>
#include <openvdb/openvdb.h>

#include "io_test_util.h"

namespace voxray {
namespace {

template <class GridT> typename GridT::Ptr sparse_grid(const std::string& name, typename GridT::ValueType background) {
    typename GridT::Ptr g = GridT::create(background);
    g->setName(name);
    auto acc = g->getAccessor();
    // Three active voxels spanning index (2,-1,5) .. (6,3,8); everything else inactive.
    acc.setValueOn(openvdb::Coord(2, -1, 5), 1.5);
    acc.setValueOn(openvdb::Coord(6, 3, 8), 2.25);
    acc.setValueOn(openvdb::Coord(4, 1, 6), -0.75);
    // An inactive voxel with a non-background value: a fog volume reads the background there.
    acc.setValueOff(openvdb::Coord(3, 0, 6), 9.0);
    return g;
}

void write_grids(const std::string& path, const openvdb::GridPtrVec& grids, bool half = false) {
    openvdb::initialize();
    for (const auto& g : grids) g->setSaveFloatAsHalf(half);
    openvdb::io::File f(path);
    f.write(grids);
    f.close();
}

std::string error_of(const std::string& path, const VolumeReadOptions& o = {}) {
    try {
        read_volume(path, o);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(VdbRead, SparseGridIsDenseOverTheActiveBoxWithTheBackgroundElsewhere) {
    test::TempDir dir;
    auto g = sparse_grid<openvdb::FloatGrid>("density", 0.125f);
    openvdb::Mat4d m = openvdb::Mat4d::identity();
    m[0][0] = 0.5;
    m[1][1] = 0.25;
    m[2][2] = 2.0;
    m[3][0] = 10;
    m[3][1] = -4;
    m[3][2] = 1;
    g->setTransform(openvdb::math::Transform::createLinearTransform(m));
    write_grids(dir.file("s.vdb"), {g});
    const Volume v = read_volume(dir.file("s.vdb"));
    ASSERT_EQ(v.dims(), Vec3i(5, 5, 4));
    // Voxel (0,0,0) is index (2,-1,5): world (10 + 2*0.5, -4 - 0.25, 1 + 10).
    EXPECT_EQ(v.geometry().origin, Vec3d(11.0, -4.25, 11.0));
    EXPECT_EQ(v.geometry().spacing, Vec3d(0.5, 0.25, 2.0));
    EXPECT_EQ(v.geometry().direction, Mat3d(1.0));
    EXPECT_EQ(v.value(0, 0, 0), 1.5);
    EXPECT_EQ(v.value(4, 4, 3), 2.25);
    EXPECT_EQ(v.value(2, 2, 1), -0.75);
    EXPECT_EQ(v.value(1, 1, 1), 0.125);  // inactive with a stored 9: the background
    int background = 0;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) background += v.value(i, j, k) == 0.125;
    EXPECT_EQ(background, 5 * 5 * 4 - 3);
}

TEST(VdbRead, ChoosesTheGridByNameOrDensityOrTheFirstFloatGrid) {
    test::TempDir dir;
    auto mask = openvdb::Int32Grid::create(0);
    mask->setName("labels");
    mask->tree().setValueOn(openvdb::Coord(0, 0, 0), 3);
    auto temp = sparse_grid<openvdb::FloatGrid>("temperature", 0.f);
    auto dens = sparse_grid<openvdb::FloatGrid>("density", 0.f);
    dens->tree().setValueOn(openvdb::Coord(6, 3, 8), 7.f);
    write_grids(dir.file("three.vdb"), {mask, temp, dens});
    const Volume d = read_volume(dir.file("three.vdb"));
    EXPECT_EQ(d.value(4, 4, 3), 7.0);
    EXPECT_NE(d.metadata.at("vdb_grid").find("the grid named density"), std::string::npos) << d.metadata.at("vdb_grid");
    VolumeReadOptions o;
    o.grid = "temperature";
    EXPECT_EQ(read_volume(dir.file("three.vdb"), o).value(4, 4, 3), 2.25);

    write_grids(dir.file("two.vdb"), {mask, temp});
    const Volume t = read_volume(dir.file("two.vdb"));
    EXPECT_EQ(t.name, "temperature");
    EXPECT_NE(t.metadata.at("vdb_grid").find("first float-valued"), std::string::npos);

    o.grid = "flame";
    const std::string m = error_of(dir.file("three.vdb"), o);
    EXPECT_NE(m.find("three.vdb"), std::string::npos) << m;
    EXPECT_NE(m.find("no grid named 'flame'"), std::string::npos) << m;
    for (const char* name : {"'labels'", "'temperature'", "'density'"}) EXPECT_NE(m.find(name), std::string::npos) << m;
    o.grid = "labels";
    EXPECT_NE(error_of(dir.file("three.vdb"), o).find("int32"), std::string::npos);
    write_grids(dir.file("ints.vdb"), {mask});
    EXPECT_NE(error_of(dir.file("ints.vdb")).find("no float, half or double grid"), std::string::npos);
}

TEST(VdbRead, HalfAndDoubleGridsReadAsFloat) {
    test::TempDir dir;
    write_grids(dir.file("half.vdb"), {sparse_grid<openvdb::FloatGrid>("density", 0.f)}, /*half=*/true);
    const Volume h = read_volume(dir.file("half.vdb"));
    EXPECT_NE(h.metadata.at("vdb_value_type").find("half"), std::string::npos);
    EXPECT_EQ(h.value(0, 0, 0), 1.5);  // exact in half
    EXPECT_EQ(h.value(4, 4, 3), 2.25);
    EXPECT_EQ(h.value(2, 2, 1), -0.75);
    auto dg = sparse_grid<openvdb::DoubleGrid>("density", 0.0);
    dg->tree().setValueOn(openvdb::Coord(5, 2, 7), 1.0 / 3.0);
    write_grids(dir.file("double.vdb"), {dg});
    const Volume d = read_volume(dir.file("double.vdb"));
    EXPECT_EQ(d.type(), VoxelType::f32);
    EXPECT_EQ(d.value(3, 3, 2), double(float(1.0 / 3.0)));
}

TEST(VdbRead, LevelSetKeepsItsInteriorNegative) {
    test::TempDir dir;
    auto g = openvdb::FloatGrid::create(3.f);
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    g->setName("surface");
    auto acc = g->getAccessor();
    acc.setValueOn(openvdb::Coord(0, 0, 0), 1.f);
    acc.setValueOn(openvdb::Coord(4, 0, 0), -1.f);
    acc.setValueOff(openvdb::Coord(2, 0, 0), -3.f);  // the inside beyond the band
    write_grids(dir.file("ls.vdb"), {g});
    const Volume v = read_volume(dir.file("ls.vdb"));
    ASSERT_EQ(v.dims(), Vec3i(5, 1, 1));
    EXPECT_EQ(v.value(2, 0, 0), -3.0);
    EXPECT_EQ(v.value(1, 0, 0), 3.0);
    EXPECT_EQ(v.metadata.at("vdb_grid_class"), "level set");
}

TEST(VdbRead, FrustumTransformIsRefused) {
    test::TempDir dir;
    auto g = sparse_grid<openvdb::FloatGrid>("density", 0.f);
    const openvdb::BBoxd box(openvdb::Vec3d(0, 0, 0), openvdb::Vec3d(10, 10, 10));
    g->setTransform(openvdb::math::Transform::createFrustumTransform(box, 0.5, 2.0, 1.0));
    write_grids(dir.file("frustum.vdb"), {g});
    const std::string m = error_of(dir.file("frustum.vdb"));
    EXPECT_NE(m.find("frustum.vdb"), std::string::npos) << m;
    EXPECT_NE(m.find("linear (affine) transforms only"), std::string::npos) << m;
}

}  // namespace
}  // namespace voxray
