// The real CT volumes in /work/shared/data (detached NRRD over .raw.gz). Optional: skipped
// cleanly when that folder is absent, since the repository does not ship the data.
#include <gtest/gtest.h>

#include <filesystem>

#include "voxray/volume/io/read_volume.h"

namespace voxray {
namespace {

const char* kDir = "/work/shared/data/volumes";

struct SharedCase {
    const char* file;
    Vec3i dims;
    VoxelType type;
    double lo, hi;
    Vec3d spacing, origin;
};

TEST(IoSharedData, ReadsAllFourNhdrVolumes) {
    if (!std::filesystem::exists(kDir)) GTEST_SKIP() << kDir << " not present";
    const SharedCase cases[] = {
        {"invesalius_cranium_ct_256x256x108_int16le.nhdr", {256, 256, 108}, VoxelType::i16, -1024, 2986,
         {0.9570312, 0.9570312, 1.5}, {0, 0, 0}},
        {"invesalius_cranium_mask_bone_257x257x109_uint8.nhdr", {257, 257, 109}, VoxelType::u8, 0, 255,
         {0.9570312, 0.9570312, 1.5}, {-0.9570312, -0.9570312, -1.5}},
        {"invesalius_cranium_mask_skin_257x257x109_uint8.nhdr", {257, 257, 109}, VoxelType::u8, 0, 255,
         {0.9570312, 0.9570312, 1.5}, {-0.9570312, -0.9570312, -1.5}},
        {"vtk_headsq_quarter_64x64x93_int16le.nhdr", {64, 64, 93}, VoxelType::i16, 0, 3926, {3.2, 3.2, 1.5}, {0, 0, 0}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.file);
        Volume v = read_volume(std::string(kDir) + "/" + c.file);
        EXPECT_EQ(v.dims(), c.dims);
        EXPECT_EQ(v.type(), c.type);
        EXPECT_EQ(v.min_value(), c.lo);
        EXPECT_EQ(v.max_value(), c.hi);
        for (int a = 0; a < 3; ++a) {
            EXPECT_DOUBLE_EQ(v.geometry().spacing[a], c.spacing[a]);
            EXPECT_DOUBLE_EQ(v.geometry().origin[a], c.origin[a]);
        }
        EXPECT_EQ(v.geometry().direction, Mat3d(1.0));
    }
}

}  // namespace
}  // namespace voxray
