// OpenVDB through voxray's own writer and reader: NRRD -> VDB -> NRRD keeps every voxel and the
// geometry exactly (background-valued borders, a rotated direction matrix, non-uniform
// spacing, an integer volume converted to float); a voxelized sphere's level set reads back as
// the analytic signed distance; the memory cap refuses before allocating; the cranium VDB of
// the Cycles peer (/work/shared, optional) matches its NRRD source through the same formula.
#include <cmath>
#include <cstdlib>

#include "../surface/test_meshes.h"
#include "io_test_util.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/volume/io/write_vdb.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray {
namespace {

// A blob of known values in the middle, the background (0) around it: the file is sparse, and
// the border must still come back.
Volume blob(const GridGeometry& geo, VoxelType type) {
    Volume v(geo, type);
    const Vec3i d = geo.dims;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const bool inside = i > 1 && j > 1 && k > 1 && i < d.x - 2 && j < d.y - 3 && k < d.z - 2;
                v.set_value(i, j, k, inside ? 1 + ((i * 7 + j * 13 + k * 5) % 23) - (type == VoxelType::f32 ? 0.37 : 0.0) : 0.0);
            }
    v.update_range();
    return v;
}

void expect_same(const Volume& a, const Volume& b) {
    ASSERT_EQ(a.dims(), b.dims());
    const GridGeometry &ga = a.geometry(), &gb = b.geometry();
    for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(ga.origin[r], gb.origin[r]) << "origin " << r;
        EXPECT_EQ(ga.spacing[r], gb.spacing[r]) << "spacing " << r;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(ga.direction[c][r], gb.direction[c][r]) << "direction " << c << "," << r;
    }
    uint64_t differ = 0;
    for (int k = 0; k < a.dims().z; ++k)
        for (int j = 0; j < a.dims().y; ++j)
            for (int i = 0; i < a.dims().x; ++i) differ += a.value(i, j, k) != b.value(i, j, k);
    EXPECT_EQ(differ, 0u);
}

// NRRD (the existing writer) -> our VDB -> NRRD again, compared with the NRRD source.
void round_trip(const Volume& original, const test::TempDir& dir) {
    write_nrrd(original, dir.file("in.nrrd"));
    const Volume from_nrrd = read_volume(dir.file("in.nrrd"));
    write_vdb(from_nrrd, dir.file("mid.vdb"));
    const Volume from_vdb = read_volume(dir.file("mid.vdb"));
    EXPECT_EQ(from_vdb.type(), VoxelType::f32);
    EXPECT_EQ(from_vdb.metadata.at("vdb_grid_class"), "fog volume");
    write_nrrd(from_vdb, dir.file("out.nrrd"));
    expect_same(from_nrrd, read_volume(dir.file("out.nrrd")));
}

GridGeometry grid(Vec3i dims, Vec3d spacing, Vec3d origin = Vec3d(0.0)) {
    GridGeometry g;
    g.dims = dims;
    g.spacing = spacing;
    g.origin = origin;
    return g;
}

TEST(VdbRoundTrip, FloatWithBackgroundBorderIsExact) {
    test::TempDir dir;
    const GridGeometry g = grid({12, 9, 7}, {0.5, 0.5, 0.5}, {-3.25, 10.0, 0.125});
    round_trip(blob(g, VoxelType::f32), dir);
}

TEST(VdbRoundTrip, RotatedDirectionsAndNonUniformSpacingAreExact) {
    test::TempDir dir;
    GridGeometry g = grid({10, 8, 6}, {0.9570312, 0.7, 1.5}, {12.5, -7.3, 101.1});
    // A rotation by 30 degrees about z then 10 about x: no axis is a coordinate axis.
    const double a = kPi / 6, b = kPi / 18;
    const Mat3d rz(Vec3d(std::cos(a), std::sin(a), 0), Vec3d(-std::sin(a), std::cos(a), 0), Vec3d(0, 0, 1));
    const Mat3d rx(Vec3d(1, 0, 0), Vec3d(0, std::cos(b), std::sin(b)), Vec3d(0, -std::sin(b), std::cos(b)));
    g.direction = rx * rz;
    round_trip(blob(g, VoxelType::f32), dir);
}

TEST(VdbRoundTrip, IntegerVolumeBecomesFloatWithTheSameValues) {
    test::TempDir dir;
    const GridGeometry g = grid({9, 9, 9}, {1.0, 2.0, 3.0});
    Volume v = blob(g, VoxelType::i16);
    v.set_value(4, 4, 4, -1024);
    v.set_value(5, 4, 4, 30000);
    v.update_range();
    write_vdb(v, dir.file("i16.vdb"));
    const Volume back = read_volume(dir.file("i16.vdb"));
    EXPECT_EQ(back.type(), VoxelType::f32);
    expect_same(v, back);
}

TEST(VdbRoundTrip, DetectedByContentWhateverTheName) {
    test::TempDir dir;
    GridGeometry g;
    g.dims = {4, 4, 4};
    write_vdb(blob(g, VoxelType::f32), dir.file("a.vdb"));
    std::filesystem::copy_file(dir.file("a.vdb"), dir.file("a.data"));
    EXPECT_EQ(detect_volume_format(dir.file("a.data"), {}), VolumeFormat::vdb);
    EXPECT_EQ(read_volume(dir.file("a.data")).dims(), g.dims);
}

TEST(VdbRoundTrip, MemoryCapRefusesBeforeAllocating) {
    test::TempDir dir;
    GridGeometry g;
    g.dims = {40, 40, 40};  // 256000 bytes as f32
    write_vdb(blob(g, VoxelType::u8), dir.file("big.vdb"));
    VolumeReadOptions o;
    o.memory_cap_bytes = 100000;
    try {
        read_volume(dir.file("big.vdb"), o);
        FAIL() << "read above the memory cap";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("big.vdb"), std::string::npos) << m;
        EXPECT_NE(m.find("memory cap"), std::string::npos) << m;
    }
    o.memory_cap_bytes = 256000;
    EXPECT_EQ(read_volume(dir.file("big.vdb"), o).dims(), g.dims);
}

TEST(VdbRoundTrip, WriteIsAtomicAndNamesTheFile) {
    test::TempDir dir;
    test::write_file(dir.file("keep.vdb"), "old");
    Volume empty;
    EXPECT_THROW(write_vdb(empty, dir.file("keep.vdb")), Error);
    std::ifstream in(dir.file("keep.vdb"));
    std::string s;
    in >> s;
    EXPECT_EQ(s, "old");
    EXPECT_THROW(write_vdb(blob(GridGeometry{{2, 2, 2}}, VoxelType::u8), dir.file("no/such/dir/x.vdb")), Error);
}

// The voxelizer's signed distance (negative inside, clamped to +-band) as a level set: read
// back, it is the analytic distance to within the voxelizer's accuracy (the icosphere's chord
// error, as tests/unit/voxelize checks), inside and out, and the interior beyond the band is
// -band (OpenVDB's inactive interior).
TEST(VdbLevelSet, VoxelizedSphereReadsBackAsTheSignedDistance) {
    test::TempDir dir;
    const float r = 6.f, band = 2.f;
    const Vec3f c(0.3f, 0.2f, -0.1f);
    auto mesh = test::icosphere_mesh(c, r, 5);
    const double chord = test::chord_error(*mesh, c, r);
    MeshBvh bvh(mesh);
    VoxelizeOptions o;
    o.spacing = 0.5;
    o.mode = VoxelizeMode::sdf;
    o.sdf_band = band;
    o.quiet = true;
    const Volume sdf = voxelize_mesh(bvh, o);
    VdbWriteOptions wo;
    wo.grid_class = VdbGridClass::level_set;
    wo.grid_name = "surface";
    write_vdb(sdf, dir.file("sphere.vdb"), wo);
    const Volume back = read_volume(dir.file("sphere.vdb"));
    EXPECT_EQ(back.metadata.at("vdb_grid_class"), "level set");
    EXPECT_EQ(back.metadata.count("signed_distance"), 1u);
    ASSERT_EQ(back.dims(), sdf.dims());
    double max_err = 0;
    int inside_deep = 0;
    for (int k = 0; k < back.dims().z; ++k)
        for (int j = 0; j < back.dims().y; ++j)
            for (int i = 0; i < back.dims().x; ++i) {
                const Vec3d p = back.geometry().world_from_index(Vec3d(i, j, k));
                const double truth = std::clamp(glm::length(p - Vec3d(c)) - double(r), -double(band), double(band));
                max_err = std::max(max_err, std::abs(back.value(i, j, k) - truth));
                inside_deep += truth == -band && back.value(i, j, k) == -band;
            }
    std::printf("level set sphere r=%g h=0.5 band=%g: max |error| %.5f mm (chord %.5f mm), %d deep interior voxels at -band\n",
                r, band, max_err, chord, inside_deep);
    EXPECT_LT(max_err, chord + 1e-3);
    EXPECT_GT(inside_deep, 100);
}

// The Cycles peer's cranium (tools/cycles_peer/make_vdb.py through python3-openvdb): the VDB's
// voxels are clamp((HU - 150) / 1350, 0, 1) of the NRRD at the same world positions.
TEST(VdbSharedData, CraniumFromMakeVdbMatchesItsNrrdSource) {
    const std::string tool = "/work/shared/tools/cycles_peer/make_vdb.py";
    const std::string src = "/work/shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr";
    if (!std::filesystem::exists(tool) || !std::filesystem::exists(src)) GTEST_SKIP() << "/work/shared not present";
    if (std::system("/usr/bin/python3 -c 'import pyopenvdb, numpy' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3-openvdb / python3-numpy not installed";
    test::TempDir dir;
    const std::string out = dir.file("cranium.vdb");
    ASSERT_EQ(std::system(("/usr/bin/python3 " + tool + " " + out + " >/dev/null").c_str()), 0);
    const Volume ct = read_volume(src);
    const Volume vdb = read_volume(out);
    EXPECT_EQ(vdb.metadata.at("vdb_grid").substr(0, 7), "density");
    // The VDB covers the active box only: map each of its voxels to the CT's index by world position.
    uint64_t compared = 0, differ = 0;
    double max_pos_err = 0;
    for (int k = 0; k < vdb.dims().z; ++k)
        for (int j = 0; j < vdb.dims().y; ++j)
            for (int i = 0; i < vdb.dims().x; ++i) {
                const Vec3d w = vdb.geometry().world_from_index(Vec3d(i, j, k));
                const Vec3d x = ct.geometry().index_from_world(w);
                const Vec3d n = glm::round(x);
                max_pos_err = std::max(max_pos_err, glm::length(x - n));
                const float expect = std::clamp((float(ct.value(int(n.x), int(n.y), int(n.z))) - 150.f) / 1350.f, 0.f, 1.f);
                differ += std::abs(float(vdb.value(i, j, k)) - expect) > 1e-6f;
                ++compared;
            }
    // Outside the active box the density is 0: the CT must be below 150 HU there.
    const Vec3d lo = glm::round(ct.geometry().index_from_world(vdb.geometry().origin));
    uint64_t outside_dense = 0;
    for (int k = 0; k < ct.dims().z; ++k)
        for (int j = 0; j < ct.dims().y; ++j)
            for (int i = 0; i < ct.dims().x; ++i) {
                const bool in = i >= lo.x && j >= lo.y && k >= lo.z && i < lo.x + vdb.dims().x && j < lo.y + vdb.dims().y &&
                                k < lo.z + vdb.dims().z;
                if (!in) outside_dense += ct.value(i, j, k) > 150;
            }
    std::printf("cranium VDB: %dx%dx%d active box at index %g,%g,%g; %llu voxels compared, %llu differ; position error %.2g voxels\n",
                vdb.dims().x, vdb.dims().y, vdb.dims().z, lo.x, lo.y, lo.z, (unsigned long long)compared,
                (unsigned long long)differ, max_pos_err);
    EXPECT_GT(compared, 1000000u);
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(outside_dense, 0u);
    EXPECT_LT(max_pos_err, 1e-4);
}

}  // namespace
}  // namespace voxray
