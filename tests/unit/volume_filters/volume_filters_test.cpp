// Manipulation-stage filters (seed 003 §3.2) against hand-computed small volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <tbb/task_arena.h>

#include "voxray/core/error.h"
#include "voxray/volume/filters/volume_filters.h"

using namespace voxray;

namespace {

Volume make(Vec3i dims, VoxelType type, double fill = 0.0) {
    GridGeometry g;
    g.dims = dims;
    Volume v(g, type);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.set_value(i, j, k, fill);
    v.update_range();
    return v;
}

// v(i,j,k) = i + 3j + 9k on a 3x3x3 u8 grid: 0..26.
Volume ramp27() {
    Volume v = make(Vec3i(3), VoxelType::u8);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) v.set_value(i, j, k, i + 3 * j + 9 * k);
    return v;
}

}  // namespace

TEST(MedianFilter, ThreeCubedOfAKnownVolume) {
    Volume m = median_filter(ramp27(), 1);
    EXPECT_EQ(m.type(), VoxelType::u8);
    // The centre sees all 27 values 0..26: the median is 13.
    EXPECT_EQ(m.value(1, 1, 1), 13.0);
    // Corner (0,0,0), edges replicated: i, j, k each in {0, 0, 1} -> values i + 3j + 9k with
    // eight 0s, four 1s, four 3s, two 4s, four 9s, two 10s, two 12s, one 13; the 14th is 3.
    EXPECT_EQ(m.value(0, 0, 0), 3.0);
    // (2,1,0): i in {1,2,2}, j in {0,1,2}, k in {0,0,1}; sorted, the 14th of the 27 is 7.
    EXPECT_EQ(m.value(2, 1, 0), 7.0);
    // The top corner mirrors the bottom: 26 - 3.
    EXPECT_EQ(m.value(2, 2, 2), 23.0);
}

TEST(MedianFilter, RemovesASpikeAndKeepsAStep) {
    Volume v = make(Vec3i(5), VoxelType::u16, 100.0);
    v.set_value(2, 2, 2, 60000.0);
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 5; ++j) v.set_value(4, j, k, 900.0);  // a one-voxel wall on the border
    for (int r : {1, 2}) {
        Volume m = median_filter(v, r);
        EXPECT_EQ(m.value(2, 2, 2), 100.0) << r;
        // Edge replication makes the border wall a majority of its own neighbourhood: kept.
        EXPECT_EQ(m.value(4, 2, 2), 900.0) << r;
        EXPECT_EQ(m.value(3, 2, 2), 100.0) << r;
        EXPECT_EQ(m.max_value(), 900.0) << r;
    }
    // A half-space step stays exactly where it was.
    Volume step = make(Vec3i(6, 4, 4), VoxelType::i16, -50.0);
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 3; i < 6; ++i) step.set_value(i, j, k, 50.0);
    Volume m = median_filter(step, 2);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(m.value(i, 1, 2), i < 3 ? -50.0 : 50.0) << i;
}

TEST(MedianFilter, IgnoresNaNVoxels) {
    Volume v = make(Vec3i(3), VoxelType::f32, 2.0);
    v.set_value(1, 1, 1, std::nan(""));
    Volume m = median_filter(v, 1);
    EXPECT_EQ(m.value(1, 1, 1), 2.0);
    Volume all = make(Vec3i(1), VoxelType::f32, std::nan(""));
    EXPECT_TRUE(std::isnan(median_filter(all, 1).value(0, 0, 0)));
}

TEST(GaussianFilter, WeightsAreTheNormalisedSampledGaussianTruncatedAtThreeSigma) {
    const auto w = gaussian_weights(1.0);
    ASSERT_EQ(w.size(), 7u);  // taps -3..3
    double total = 0.0;
    for (int t = -3; t <= 3; ++t) total += std::exp(-0.5 * t * t);
    for (int t = -3; t <= 3; ++t) EXPECT_NEAR(w[size_t(t + 3)], std::exp(-0.5 * t * t) / total, 1e-15);
    EXPECT_EQ(gaussian_weights(1.5).size(), 9u);  // floor(4.5) = 4
    EXPECT_EQ(gaussian_weights(0.2).size(), 3u);  // at least one tap each side
    EXPECT_THROW(gaussian_weights(0.0), Error);
    EXPECT_THROW(gaussian_weights(17.0), Error);
}

TEST(GaussianFilter, DeltaGivesTheSampledGaussianAndKeepsItsMass) {
    Volume v = make(Vec3i(11), VoxelType::f32);
    v.set_value(5, 5, 5, 1.0);
    Volume g = gaussian_filter(v, 1.0);
    EXPECT_EQ(g.type(), VoxelType::f32);
    double total = 0.0;
    for (int t = -3; t <= 3; ++t) total += std::exp(-0.5 * t * t);
    auto w = [&](int t) { return std::abs(t) > 3 ? 0.0 : std::exp(-0.5 * t * t) / total; };
    double sum = 0.0;
    for (int k = 0; k < 11; ++k)
        for (int j = 0; j < 11; ++j)
            for (int i = 0; i < 11; ++i) {
                sum += g.value(i, j, k);
                ASSERT_NEAR(g.value(i, j, k), w(i - 5) * w(j - 5) * w(k - 5), 1e-7) << i << " " << j << " " << k;
            }
    EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(GaussianFilter, ConstantVolumesAndSingleVoxelsAreUnchanged) {
    for (VoxelType t : {VoxelType::u8, VoxelType::i16, VoxelType::f32}) {
        Volume c = make(Vec3i(4, 3, 5), t, 77.0);
        Volume g = gaussian_filter(c, 2.0);
        Volume m = median_filter(c, 2);
        for (int k = 0; k < 5; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 4; ++i) {
                    ASSERT_NEAR(g.value(i, j, k), 77.0, 1e-4) << voxel_type_name(t);
                    ASSERT_EQ(m.value(i, j, k), 77.0) << voxel_type_name(t);
                }
        Volume one = make(Vec3i(1), t, 5.0);
        EXPECT_NEAR(gaussian_filter(one, 1.0).value(0, 0, 0), 5.0, 1e-5);
        EXPECT_EQ(median_filter(one, 1).value(0, 0, 0), 5.0);
        EXPECT_EQ(apply_filters(one, {{FilterDesc::Kind::gaussian, 1, 3.0}}).dims(), Vec3i(1));
    }
}

TEST(GaussianFilter, IntegerTypesRoundAndClamp) {
    // At the type's maximum the weights' rounding must not wrap 255 to 0.
    Volume full = make(Vec3i(3), VoxelType::u8, 255.0);
    EXPECT_EQ(gaussian_filter(full, 1.3).value(1, 1, 1), 255.0);
    Volume low = make(Vec3i(3), VoxelType::i8, -128.0);
    EXPECT_EQ(gaussian_filter(low, 0.7).value(0, 0, 0), -128.0);
    // A spike in a row: 255 w_0 w_0' ... along one axis only (the others are 1 voxel thick,
    // so edge replication gives them weight 1): 255 * w_0 = 101.76 -> 102.
    Volume row = make(Vec3i(7, 1, 1), VoxelType::u8);
    row.set_value(3, 0, 0, 255.0);
    Volume g = gaussian_filter(row, 1.0);
    const auto w = gaussian_weights(1.0);
    EXPECT_EQ(g.value(3, 0, 0), std::round(255.0 * w[3]));
    EXPECT_EQ(g.value(3, 0, 0), 102.0);
    EXPECT_EQ(g.value(1, 0, 0), std::round(255.0 * w[1]));
    EXPECT_EQ(g.value(0, 0, 0), std::round(255.0 * w[0]));
}

TEST(VolumeFilters, ChainKeepsTypeGeometryAndMetadataAndIsDeterministic) {
    Volume v = make(Vec3i(9, 8, 7), VoxelType::u16);
    v.geometry().spacing = Vec3d(0.5, 0.5, 2.0);
    v.name = "ct";
    v.value_unit = "HU";
    v.metadata["content"] = "test";
    for (int k = 0; k < 7; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 9; ++i) v.set_value(i, j, k, double((i * 7919 + j * 104729 + k * 1299709) % 4096));
    v.update_range();
    const std::vector<FilterDesc> chain{{FilterDesc::Kind::median, 1, 1.0}, {FilterDesc::Kind::gaussian, 1, 1.5}};
    Volume a = apply_filters(v, chain);
    EXPECT_EQ(a.type(), VoxelType::u16);
    EXPECT_EQ(a.geometry().spacing, v.geometry().spacing);
    EXPECT_EQ(a.name, "ct");
    EXPECT_EQ(a.value_unit, "HU");
    EXPECT_EQ(a.metadata.at("content"), "test");
    EXPECT_LE(a.max_value(), v.max_value());
    // The same bytes on one thread as on all of them.
    Volume b;
    tbb::task_arena(1).execute([&] { b = apply_filters(v, chain); });
    ASSERT_EQ(a.size_bytes(), b.size_bytes());
    EXPECT_EQ(std::memcmp(a.bytes().data(), b.bytes().data(), a.size_bytes()), 0);
    // Order matters and is kept: median then Gaussian differs from Gaussian then median.
    Volume c = apply_filters(v, {chain[1], chain[0]});
    EXPECT_NE(std::memcmp(a.bytes().data(), c.bytes().data(), a.size_bytes()), 0);
    // No filters: an identical copy.
    Volume d = apply_filters(v, {});
    EXPECT_EQ(std::memcmp(d.bytes().data(), v.bytes().data(), v.size_bytes()), 0);
    EXPECT_THROW(median_filter(v, 3), Error);
}
