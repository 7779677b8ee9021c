// The SIMD blended Sobel and intermediate-difference gradients against the scalar Sampler
// (gradient with that estimator, no gradient cache), for u8, u16, i16 (negative values
// included) and f32, on every instruction set the build compiled and the CPU has: random
// volumes of odd sizes, random points over the whole grid and beyond it (clamped), on cell faces
// and on voxels, every batch length. `interior` must be 1 exactly for the cells whose stencil
// stays off the grid's faces, checked at those points and at every voxel and cell centre of the
// grid, so the caller neither gets a wrong gradient nor falls back to the Sampler needlessly.
//
// Where it is 1 the components must match the Sampler's within 2^-20 of the data's largest
// |voxel|. The blend can differ by an ulp of the gradient: the Sampler's glm::mix has two
// products, and which one GCC fuses with the sum depends on where it is inlined. At a voxel the
// blend returns a corner exactly, so there the kernel's voxel gradients must equal the
// Sampler's bit for bit: exact integer sums and a correctly rounded division for Sobel on
// integer voxels, one subtraction for intermediate differences (f32 Sobel sums only where both
// sides fuse their multiply-adds alike, so it is counted, not required).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "../simd_targets_test_util.h"
#include "sampling_test_util.h"
#include "voxray/core/rng.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/voxel_gradient_batch.h"

using namespace voxray;

namespace {

constexpr int kCap = VoxelGradientBatch::kCapacity;

// The estimator's interior cells: Sobel needs cells 1 .. n-3 along every axis (no clamped
// neighbour, no one-sided difference at the corners), intermediate differences 0 .. n-3.
bool interior_cell(const Vec3f& p, const Vec3i& n, GradientEstimator e) {
    const int lo = e == GradientEstimator::sobel ? 1 : 0;
    for (int a = 0; a < 3; ++a) {
        const float x = std::clamp(p[a], 0.f, float(n[a] - 1));
        const int c = std::min(int(x), n[a] - 2);
        if (c < lo || c + 2 >= n[a]) return false;
    }
    return true;
}

struct Worst {
    double diff = 0.0;  // |kernel - Sampler| / largest |voxel|
    Vec3f p{0.f};
    int axis = 0;
    float got = 0.f, expected = 0.f;
};

struct Tally {
    int interior = 0, identical = 0;
    int at_voxels = 0, identical_at_voxels = 0;  // interior points on a voxel
};

bool on_voxel(const Vec3f& p, const Vec3i& n) {
    for (int a = 0; a < 3; ++a)
        if (p[a] < 0.f || p[a] > float(n[a] - 1) || p[a] != std::floor(p[a])) return false;
    return true;
}

// Runs the points through the kernel n at a time and compares lane by lane.
template <class T>
void compare(const Volume& v, const Sampler<T>& sampler, const VoxelGradientBatch& batch, const Vec3f* points, int n,
             double scale, Worst& worst, Tally& tally) {
    float x[kCap], y[kCap], z[kCap], gx[kCap], gy[kCap], gz[kCap];
    int32_t inside[kCap];
    for (int i = 0; i < kCap; ++i) {
        const Vec3f p = points[std::min(i, n - 1)];
        x[i] = p.x, y[i] = p.y, z[i] = p.z;
    }
    batch(x, y, z, n, gx, gy, gz, inside);
    for (int i = 0; i < n; ++i) {
        const Vec3f p(x[i], y[i], z[i]);
        ASSERT_EQ(inside[i], interior_cell(p, v.dims(), batch.estimator()) ? 1 : 0)
            << name_of(batch.estimator()) << " " << voxel_type_name(v.type()) << " at " << p.x << " " << p.y << " " << p.z;
        if (!inside[i]) continue;
        const Vec3f e = sampler.gradient(p);
        const float got[3] = {gx[i], gy[i], gz[i]};
        bool same = true;
        for (int a = 0; a < 3; ++a) {
            same = same && got[a] == e[a];
            const double d = std::abs(double(got[a]) - double(e[a])) / scale;
            if (d > worst.diff) worst = {d, p, a, got[a], e[a]};
        }
        ++tally.interior;
        tally.identical += same;
        if (on_voxel(p, v.dims())) {
            ++tally.at_voxels;
            tally.identical_at_voxels += same;
        }
    }
}

template <class T>
void check(VoxelType type, GradientEstimator estimator, Vec3i dims, uint64_t seed) {
    SCOPED_TRACE(testing::Message() << name_of(estimator) << " " << voxel_type_name(type) << " " << dims.x << "x"
                                    << dims.y << "x" << dims.z << " seed " << seed);
    const Volume v = test::random_voxels(type, dims, seed);
    SamplingDesc desc;
    desc.gradient = estimator;
    const Sampler<T> sampler(v, desc);
    const VoxelGradientBatch batch(v, estimator);
    ASSERT_TRUE(batch.supported());
    const double scale = std::max(std::abs(v.min_value()), std::abs(v.max_value()));
    Worst worst;
    Tally tally;
    // Every cell's centre and every voxel: `interior` exactly where the stencil stays inside.
    std::vector<Vec3f> sweep;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                sweep.push_back(Vec3f(float(i), float(j), float(k)));
                sweep.push_back(Vec3f(i + 0.5f, j + 0.5f, k + 0.5f));
            }
    for (size_t s = 0; s < sweep.size(); s += kCap)
        compare(v, sampler, batch, &sweep[s], int(std::min<size_t>(kCap, sweep.size() - s)), scale, worst, tally);
    if (testing::Test::HasFatalFailure()) return;
    const int swept = tally.interior;
    // Random points: on voxels, on the top face, anywhere, beyond the grid; every batch length.
    Rng rng(seed, 1, 0);
    const Vec3f top(dims - 1);
    for (int round = 0; round < 1000; ++round) {
        const int n = 1 + round % kCap;
        Vec3f points[kCap];
        for (Vec3f& p : points)
            for (int a = 0; a < 3; ++a) {
                const float u = rng.uniform();
                const int kind = int(rng.uniform() * 5.f);
                p[a] = kind == 0 ? std::floor(u * top[a]) : kind == 1 ? top[a] : kind == 2 ? (u - 0.1f) * 1.2f * top[a] : u * top[a];
            }
        compare(v, sampler, batch, points, n, scale, worst, tally);
        if (testing::Test::HasFatalFailure()) return;
    }
    std::printf("  %-12s %-3s %2dx%2dx%2d: %5d interior points (%4d swept), %5d bit-identical, on voxels %4d of %4d; "
                "worst difference %.3g of the largest |voxel|\n",
                name_of(estimator), voxel_type_name(type), dims.x, dims.y, dims.z, tally.interior, swept,
                tally.identical, tally.identical_at_voxels, tally.at_voxels, worst.diff);
    EXPECT_GT(tally.interior - swept, 500);  // random points, besides the sweep's
    EXPECT_GT(tally.at_voxels, 30);
    if (type != VoxelType::f32 || estimator == GradientEstimator::intermediate) {
        EXPECT_EQ(tally.identical_at_voxels, tally.at_voxels) << "voxel gradients differ from the Sampler's";
    }
    EXPECT_LE(worst.diff, std::ldexp(1.0, -20))
        << "worst at (" << worst.p.x << ", " << worst.p.y << ", " << worst.p.z << ") axis " << "xyz"[worst.axis]
        << ": kernel " << worst.got << ", Sampler " << worst.expected;
}

template <class T>
void check_type(VoxelType type, uint64_t seed) {
    for (GradientEstimator e : {GradientEstimator::sobel, GradientEstimator::intermediate}) {
        check<T>(type, e, Vec3i(11, 9, 7), seed);
        check<T>(type, e, Vec3i(5, 13, 5), seed + 100);
    }
}

}  // namespace

TEST(VoxelGradientBatch, MatchesTheSamplerInsideAndFlagsTheFaceCells) {
    test::for_each_simd_target([] {
        std::printf("VoxelGradientBatch on %s:\n", VoxelGradientBatch::target_name());
        check_type<uint8_t>(VoxelType::u8, 1);
        check_type<uint16_t>(VoxelType::u16, 2);
        check_type<int16_t>(VoxelType::i16, 3);
        check_type<float>(VoxelType::f32, 4);
    });
}

// What Over52 in the kernel relies on: with fused multiply-add, s hi + RN(s lo), the reciprocal
// of 52 split into two floats, is s / 52 correctly rounded for every significand, and so for
// every normal float (a power of 2 scales both sides alike).
TEST(VoxelGradientBatch, TwoTermReciprocalOf52RoundsLikeTheDivision) {
    const float hi = float(1.0 / 52.0), lo = float(1.0 / 52.0 - double(hi));
    int wrong = 0;
    float first_wrong = 0.f;
    for (uint32_t m = 0; m < (1u << 23); ++m) {
        const float s = std::ldexp(1.f + float(m) * 0x1p-23f, 3);
        if (std::fma(s, hi, s * lo) != s / 52.f && wrong++ == 0) first_wrong = s;
    }
    EXPECT_EQ(wrong, 0) << "first at " << first_wrong;
}

TEST(VoxelGradientBatch, RefusesWhatItCannotDo) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 8);
    const Volume u8(g, VoxelType::u8);
    EXPECT_TRUE(VoxelGradientBatch(u8, GradientEstimator::sobel).supported());
    EXPECT_TRUE(VoxelGradientBatch(u8, GradientEstimator::intermediate).supported());
    EXPECT_FALSE(VoxelGradientBatch(u8, GradientEstimator::central).supported());  // CentralGradientBatch's
    EXPECT_FALSE(VoxelGradientBatch(u8, GradientEstimator::filter_derivative).supported());
    EXPECT_FALSE(VoxelGradientBatch(Volume(g, VoxelType::i32), GradientEstimator::sobel).supported());
    g.dims = Vec3i(8, 3, 8);  // no interior cell for Sobel, one layer for intermediate differences
    EXPECT_FALSE(VoxelGradientBatch(Volume(g, VoxelType::u8), GradientEstimator::sobel).supported());
    EXPECT_TRUE(VoxelGradientBatch(Volume(g, VoxelType::u8), GradientEstimator::intermediate).supported());
    g.dims = Vec3i(8, 2, 8);
    EXPECT_FALSE(VoxelGradientBatch(Volume(g, VoxelType::u8), GradientEstimator::intermediate).supported());
}
