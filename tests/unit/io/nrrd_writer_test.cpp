// write_nrrd round trips: every voxel type, gzip and raw, a rotated direction, exact geometry.
#include <glm/gtc/quaternion.hpp>

#include "io_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

Volume make_volume(VoxelType type) {
    GridGeometry g;
    g.dims = Vec3i(5, 4, 3);
    g.spacing = Vec3d(0.3, 1.0 / 3.0, 2.5);
    g.origin = Vec3d(-12.125, 7.1, 1e-3);
    // Rotation about (1,2,3) by 0.7 rad: no component is a round number.
    g.direction = Mat3d(glm::mat3_cast(glm::angleAxis(0.7, glm::normalize(Vec3d(1, 2, 3)))));
    Volume v(g, type);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) v.set_value(i, j, k, (i + 5 * j + 20 * k) * (type == VoxelType::i8 ? -1 : 1));
    v.space = "left-posterior-superior";
    return v;
}

class NrrdWriterRoundTrip : public testing::TestWithParam<std::tuple<VoxelType, bool>> {};

TEST_P(NrrdWriterRoundTrip, GivesBackTheSameVolume) {
    auto [type, gzip] = GetParam();
    TempDir dir;
    Volume v = make_volume(type);
    write_nrrd(v, dir.file("out.nrrd"), gzip);
    Volume r = read_volume(dir.file("out.nrrd"));
    EXPECT_EQ(r.type(), type);
    EXPECT_EQ(r.dims(), v.dims());
    EXPECT_EQ(r.space, v.space);
    // Exact, not near: a half-ulp drift would still show up here.
    EXPECT_EQ(r.geometry().spacing, v.geometry().spacing);
    EXPECT_EQ(r.geometry().origin, v.geometry().origin);
    EXPECT_EQ(r.geometry().direction, v.geometry().direction);
    ASSERT_EQ(r.size_bytes(), v.size_bytes());
    EXPECT_EQ(0, std::memcmp(r.bytes().data(), v.bytes().data(), v.size_bytes()));
}

INSTANTIATE_TEST_SUITE_P(AllTypes, NrrdWriterRoundTrip,
                         testing::Combine(testing::Values(VoxelType::u8, VoxelType::i8, VoxelType::u16, VoxelType::i16,
                                                          VoxelType::u32, VoxelType::i32, VoxelType::f32),
                                          testing::Bool()));

TEST(NrrdWriter, StandardFieldsAloneGiveTheGeometry) {
    // Strip voxray's exact-geometry pairs: what other tools read must mean the same geometry.
    TempDir dir;
    Volume v = make_volume(VoxelType::u8);
    write_nrrd(v, dir.file("a.nrrd"), false);
    std::ifstream in(dir.file("a.nrrd"), std::ios::binary);
    std::string s((std::istreambuf_iterator<char>(in)), {});
    for (const char* key : {"voxray_spacing:=", "voxray_direction:="}) {
        size_t a = s.find(key);
        ASSERT_NE(a, std::string::npos);
        s.erase(a, s.find('\n', a) + 1 - a);
    }
    test::write_file(dir.file("b.nrrd"), s);
    Volume r = read_volume(dir.file("b.nrrd"));
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(r.geometry().spacing[a], v.geometry().spacing[a], 1e-14);
        test::expect_vec_near(r.geometry().direction[a], v.geometry().direction[a], 1e-14);
    }
    test::expect_vec_near(r.geometry().world_from_index({4, 3, 2}), v.geometry().world_from_index({4, 3, 2}), 1e-12);
}

TEST(NrrdWriter, EmptySpaceBecomesRightHanded) {
    TempDir dir;
    Volume v = make_volume(VoxelType::u8);
    v.space.clear();
    write_nrrd(v, dir.file("a.nrrd"));
    EXPECT_EQ(read_volume(dir.file("a.nrrd")).space, "3D-right-handed");
}

TEST(NrrdWriter, FailureLeavesNoTemporaryAndKeepsTheOldFile) {
    TempDir dir;
    Volume v = make_volume(VoxelType::u8);
    EXPECT_THROW(write_nrrd(v, dir.file("missing/sub/x.nrrd")), Error);
    // Overwrite works and leaves only the target.
    test::write_file(dir.file("x.nrrd"), "old");
    write_nrrd(v, dir.file("x.nrrd"));
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path())) { (void)e; ++files; }
    EXPECT_EQ(files, 1);
    // Renaming onto a directory fails after the data is written: the temp file must go.
    std::filesystem::create_directory(dir.file("d.nrrd"));
    std::filesystem::create_directory(dir.file("d.nrrd/keep"));
    EXPECT_THROW(write_nrrd(v, dir.file("d.nrrd")), Error);
    EXPECT_TRUE(std::filesystem::exists(dir.file("d.nrrd/keep")));
    files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path())) { (void)e; ++files; }
    EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace voxray
