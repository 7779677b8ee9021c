// The tree check (src/volume/io/vdb_tree_check.cpp) against files OpenVDB itself writes in
// every layout it has: no compression, zip and blosc, with and without the active-mask flag,
// float, half and double values, tiles at the root and in the internal nodes, inactive values
// of two kinds (a level set's -background), and an instanced grid. Each must pass the check and
// read back the values OpenVDB holds -- the check may refuse nothing OpenVDB writes. The
// malformed side is tests/data/malformed-vdb (vdb_corpus_test.cpp).
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include "io_test_util.h"

namespace voxray {
namespace {

// A grid with all the node kinds: a root tile (inactive, so the dense box stays small), an
// active 128^3-aligned lower-node tile's worth filled, a partly filled leaf region, and
// inactive voxels with the negated background (a level set's interior).
template <class GridT> typename GridT::Ptr all_node_kinds(typename GridT::ValueType background) {
    using V = typename GridT::ValueType;
    typename GridT::Ptr g = GridT::create(background);
    g->setName("density");
    g->setGridClass(openvdb::GRID_LEVEL_SET);  // keeps inactive values: both kinds are read back
    auto& tree = g->tree();
    tree.fill(openvdb::CoordBBox(openvdb::Coord(8192), openvdb::Coord(8192 + 4095)), V(0.5), /*active=*/false);
    tree.fill(openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(127)), V(1.25), /*active=*/true);
    auto acc = g->getAccessor();
    for (int i = 130; i < 141; ++i) acc.setValueOn(openvdb::Coord(i, 3, 5), V(0.25 * i));
    acc.setValueOff(openvdb::Coord(133, 4, 5), -background);
    acc.setValueOff(openvdb::Coord(134, 4, 5), V(-7));
    return g;
}

struct Layout {
    uint32_t compression;
    bool half;
    const char* name;
};

template <class GridT> void check_every_layout(double background) {
    const Layout layouts[] = {
        {openvdb::io::COMPRESS_NONE, false, "none"},
        {openvdb::io::COMPRESS_ACTIVE_MASK, false, "active mask"},
        {openvdb::io::COMPRESS_ZIP, false, "zip"},
        {openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK, false, "zip + active mask"},
        {openvdb::io::COMPRESS_BLOSC, false, "blosc"},
        {openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, false, "blosc + active mask"},
        {openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, true, "blosc + active mask, half"},
        {openvdb::io::COMPRESS_NONE, true, "none, half"},
    };
    openvdb::initialize();
    test::TempDir dir;
    auto g = all_node_kinds<GridT>(typename GridT::ValueType(background));
    for (const Layout& l : layouts) {
        SCOPED_TRACE(l.name);
        g->setSaveFloatAsHalf(l.half);
        const std::string path = dir.file("g.vdb");
        openvdb::io::File f(path);
        f.setCompression(l.compression);
        f.write({g});
        f.close();
        const Volume v = read_volume(path);
        // The active box: (0,0,0) .. (140,127,127); voxel (i,j,k) is index (i,j,k).
        ASSERT_EQ(v.dims(), Vec3i(141, 128, 128));
        auto acc = g->getConstAccessor();
        for (const openvdb::Coord c : {openvdb::Coord(0), openvdb::Coord(127, 0, 64), openvdb::Coord(130, 3, 5),
                                       openvdb::Coord(140, 3, 5), openvdb::Coord(133, 4, 5), openvdb::Coord(134, 4, 5),
                                       openvdb::Coord(135, 100, 100)}) {
            double expected = double(acc.getValue(c));
            if (l.half) expected = double(openvdb::math::half(float(expected)));
            EXPECT_EQ(v.value(c.x(), c.y(), c.z()), float(expected)) << c;
        }
    }
}

TEST(VdbTreeCheck, EveryLayoutOpenVdbWritesPassesAndReadsBack) {
    check_every_layout<openvdb::FloatGrid>(3.0);
    check_every_layout<openvdb::DoubleGrid>(3.0);
}

TEST(VdbTreeCheck, AnInstancedGridReadsItsParentsTree) {
    openvdb::initialize();
    test::TempDir dir;
    auto parent = all_node_kinds<openvdb::FloatGrid>(3.f);
    parent->setName("parent");
    openvdb::GridBase::Ptr instance = parent->copyGrid();  // shares the tree: written as an instance
    instance->setName("density");
    openvdb::io::File f(dir.file("i.vdb"));
    f.write({parent, instance});
    f.close();
    const Volume v = read_volume(dir.file("i.vdb"));
    EXPECT_EQ(v.name, "density");
    EXPECT_EQ(v.value(140, 3, 5), 35.0f);
    EXPECT_EQ(v.value(64, 64, 64), 1.25f);
}

TEST(VdbTreeCheck, TheTreesMemoryCountsAgainstTheCap) {
    // 100 leaves in 100 more 5-level nodes (264 KiB each, and a 4-level node of 33 KiB), all
    // voxels inactive but one: the dense box is one voxel, the tree 29 MiB -- over a 1 MiB cap
    // with the 16 MiB allowance.
    openvdb::initialize();
    test::TempDir dir;
    auto g = openvdb::FloatGrid::create(0.f);
    g->setName("density");
    auto acc = g->getAccessor();
    acc.setValueOn(openvdb::Coord(1, 1, 1), 1.f);
    for (int n = 1; n <= 100; ++n) acc.setValueOff(openvdb::Coord(4096 * n, 0, 0), 2.f);
    openvdb::io::File f(dir.file("wide.vdb"));
    f.write({g});
    f.close();
    VolumeReadOptions o;
    EXPECT_EQ(read_volume(dir.file("wide.vdb"), o).dims(), Vec3i(1, 1, 1));  // the default cap: 16 GiB
    o.memory_cap_bytes = uint64_t(1) << 20;
    try {
        read_volume(dir.file("wide.vdb"), o);
        FAIL() << "a tree over the memory cap was read";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("wide.vdb"), std::string::npos) << m;
        EXPECT_NE(m.find("its tree would take 29 MiB"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace voxray
