// The SIMD trilinear batch against the scalar Sampler, for every voxel type it takes: random
// voxels over the type's whole range (negative int16 included, so a lost sign extension shows),
// random points inside, on the faces, on the last voxel and outside the grid (clamped), and every
// batch length from 1 to the capacity. The tolerance is 2^-20 of the data's magnitude, the
// largest |voxel| (a build that does not contract a + t (b - a) into a fused multiply-add rounds
// the scalar side differently, by an ulp of the corners: relative to the value itself that is
// unbounded where corners of opposite sign cancel, as the portable ASan build showed for i16 and
// f32); with -march=native both agree to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../simd_targets_test_util.h"
#include "sampling_test_util.h"
#include "voxray/core/rng.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/trilinear_batch.h"

using namespace voxray;

namespace {


template <class T>
double worst_relative_difference(const Volume& v, uint64_t seed) {
    const Sampler<T> sampler(v);
    const TrilinearBatch batch(v);
    EXPECT_TRUE(batch.supported());
    Rng rng(seed, 1, 0);
    const Vec3f top(v.dims() - 1);
    const double scale = std::max({1.0, std::abs(v.min_value()), std::abs(v.max_value())});
    double worst = 0.0;
    for (int round = 0; round < 400; ++round) {
        const int n = 1 + round % TrilinearBatch::kCapacity;
        float x[TrilinearBatch::kCapacity], y[TrilinearBatch::kCapacity], z[TrilinearBatch::kCapacity];
        float out[TrilinearBatch::kCapacity];
        for (int i = 0; i < TrilinearBatch::kCapacity; ++i) {
            Vec3f p;
            for (int a = 0; a < 3; ++a) {
                const float u = rng.uniform();
                switch (int(rng.uniform() * 5.f)) {
                case 0: p[a] = 0.f; break;                            // the low face
                case 1: p[a] = top[a]; break;                         // the last voxel
                case 2: p[a] = -2.f + u * (top[a] + 4.f); break;      // partly outside: clamped
                case 3: p[a] = std::floor(u * top[a]); break;         // on a voxel
                default: p[a] = u * top[a]; break;
                }
            }
            x[i] = p.x;
            y[i] = p.y;
            z[i] = p.z;
        }
        batch(x, y, z, n, out);
        for (int i = 0; i < n; ++i) {
            const float expected = sampler.value(Vec3f(x[i], y[i], z[i]));
            const double d = std::abs(double(out[i]) - double(expected)) / scale;
            worst = std::max(worst, d);
        }
    }
    return worst;
}

}  // namespace

TEST(TrilinearBatch, MatchesTheSamplerForEveryTypeItTakes) {
    test::for_each_simd_target([&] {
        // Odd dims: rows do not end on a vector boundary, and the last voxel's word reaches into
        // the buffer's padding.
        const Vec3i dims(13, 7, 5);
        const double tolerance = std::ldexp(1.0, -20);
        const double u8 = worst_relative_difference<uint8_t>(test::random_voxels(VoxelType::u8, dims, 1), 11);
        const double u16 = worst_relative_difference<uint16_t>(test::random_voxels(VoxelType::u16, dims, 2), 12);
        const double i16 = worst_relative_difference<int16_t>(test::random_voxels(VoxelType::i16, dims, 3), 13);
        const double f32 = worst_relative_difference<float>(test::random_voxels(VoxelType::f32, dims, 4), 14);
        std::printf("SIMD target %s; worst difference to the sampler over the largest |voxel|: u8 %.3g, u16 %.3g, i16 %.3g, f32 %.3g\n",
                    TrilinearBatch::target_name(), u8, u16, i16, f32);
        EXPECT_LE(u8, tolerance);
        EXPECT_LE(u16, tolerance);
        EXPECT_LE(i16, tolerance);
        EXPECT_LE(f32, tolerance);
    });
}

TEST(TrilinearBatch, RefusesWhatItCannotGather) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 8);
    EXPECT_FALSE(TrilinearBatch(Volume(g, VoxelType::i8)).supported());
    EXPECT_FALSE(TrilinearBatch(Volume(g, VoxelType::u32)).supported());
    EXPECT_TRUE(TrilinearBatch(Volume(g, VoxelType::u16)).supported());
    g.dims = Vec3i(8, 1, 8);  // a one-voxel axis has no +1 neighbour to gather
    EXPECT_FALSE(TrilinearBatch(Volume(g, VoxelType::u8)).supported());
}

