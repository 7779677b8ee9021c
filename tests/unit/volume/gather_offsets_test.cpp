// The SIMD kernels that gather at 32-bit offsets refuse volumes whose offsets would overflow
// them (the caller then samples point by point). 1024 x 1024 x 1100 is 1.15e9 voxels, under
// 2^31, but 2.3e9 bytes as u16: the 16-bit kernels gathered at byte offsets and crashed there.
// Checked on the dims alone, so no 2.3 GB volume is allocated. The tricubic and voxel-gradient
// kernels copy rows or gather at 64-bit offsets and have no such limit.
#include <gtest/gtest.h>

#include "voxray/volume/central_gradient_batch.h"
#include "voxray/volume/trilinear_batch.h"

namespace voxray {
namespace {

template <class Kernel>
class GatherOffsets : public ::testing::Test {};

using KernelsWith32BitOffsets = ::testing::Types<TrilinearBatch, CentralGradientBatch>;
TYPED_TEST_SUITE(GatherOffsets, KernelsWith32BitOffsets);

TYPED_TEST(GatherOffsets, RefusesVolumesWhoseByteOffsetsOverflow32Bits) {
    const Vec3i big(1024, 1024, 1100);
    EXPECT_FALSE(TypeParam::takes(big, VoxelType::u16));
    EXPECT_FALSE(TypeParam::takes(big, VoxelType::i16));
    EXPECT_TRUE(TypeParam::takes(big, VoxelType::u8));
    EXPECT_TRUE(TypeParam::takes(Vec3i(1024, 1024, 1000), VoxelType::u16));  // 2.1e9 bytes: fits
    EXPECT_FALSE(TypeParam::takes(Vec3i(2048, 1024, 1024), VoxelType::u8));  // 2^31 bytes
}

}  // namespace
}  // namespace voxray
