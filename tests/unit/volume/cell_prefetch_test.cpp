// CellPrefetch hints only volumes larger than the caches, and at the cell the point is in,
// clamped to the grid as the sampler clamps (a hint outside the voxels would be wasted).
#include <gtest/gtest.h>

#include "voxray/volume/cell_prefetch.h"

namespace voxray {
namespace {

Volume volume_of_bytes(const Vec3i& dims, VoxelType type) { return Volume(GridGeometry{dims, Vec3d(1.0), Vec3d(0.0)}, type); }

TEST(CellPrefetch, HintsOnlyVolumesLargerThanTheCaches) {
    // 64 MiB exactly (u16: 512 x 512 x 128) is hinted, one slice less is not.
    EXPECT_TRUE(CellPrefetch(volume_of_bytes({512, 512, 128}, VoxelType::u16)).enabled());
    EXPECT_FALSE(CellPrefetch(volume_of_bytes({512, 512, 127}, VoxelType::u16)).enabled());
    EXPECT_FALSE(CellPrefetch(volume_of_bytes({64, 64, 64}, VoxelType::f32)).enabled());
}

TEST(CellPrefetch, PointsToTheCellsFirstVoxelClampedToTheGrid) {
    const Volume v = volume_of_bytes({512, 512, 128}, VoxelType::u16);
    const CellPrefetch hint(v);
    ASSERT_TRUE(hint.enabled());
    const char* data = reinterpret_cast<const char*>(v.bytes().data());
    auto offset = [&](const Vec3f& p) { return hint.cell(p) - data; };
    EXPECT_EQ(offset({3.7f, 5.2f, 9.9f}), ptrdiff_t(v.index(3, 5, 9) * 2));
    EXPECT_EQ(offset({-4.f, -0.5f, -100.f}), 0);
    EXPECT_EQ(offset({600.f, 511.5f, 127.f}), ptrdiff_t(v.index(511, 511, 127) * 2));
    EXPECT_EQ(offset({1e9f, 1e9f, 1e9f}), ptrdiff_t(v.index(511, 511, 127) * 2));
}

}  // namespace
}  // namespace voxray
