// The SIMD cubic batch against the scalar Sampler, for every voxel type and each of the three
// cubic reconstructions: the B-spline on raw voxels (approximating), the B-spline on the
// prefiltered coefficients prepare_sampling makes (interpolating), and Catmull-Rom. Random voxels
// over the type's whole range (negative int16 too), odd grids with 2-, 3- and 4-voxel axes (where
// the mirrored taps of both faces meet), points in the face cells, on the faces, on the last
// voxel, on voxels and outside the grid (clamped), every batch length from 1 to the capacity.
//
// The tolerance is 2^-18 of the largest |value| the filter reads (voxels, or coefficients when
// prefiltered): on a build without fused multiply-add contraction the Sampler rounds each of its
// 64 products and the weights' polynomials separately, a few ulps of that magnitude (a
// portable build measured 2.9e-7 on its AVX2 and AVX-512 targets, 0 on SSE4 and the scalar
// target, which do not fuse either); with -march=native both sides contract alike and agree to
// the bit (the test prints the figures).
// The kernel reads nothing outside the grid: under AddressSanitizer the voxel buffer's read
// padding is poisoned, and the coefficients are a std::vector of exactly one float per voxel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sampling_test_util.h"
#include "voxray/core/rng.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/tricubic_batch.h"

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/asan_interface.h>
#endif

using namespace voxray;

namespace {

constexpr int kCapacity = TricubicBatch::kCapacity;

struct Variant {
    const char* name;
    Reconstruction filter;
    bool prefilter;
};
constexpr Variant kVariants[] = {{"bspline", Reconstruction::tricubic_bspline, false},
                                 {"bspline-prefiltered", Reconstruction::tricubic_bspline, true},
                                 {"catmull-rom", Reconstruction::catmull_rom, false}};

struct Worst {
    double difference = 0.0;  // relative to the largest |value| read
    int differing = 0;        // values not bit-identical
    int points = 0;
    Vec3f p{0.f};
    float expected = 0.f, got = 0.f;
};

// One coordinate along an axis whose last voxel is `top`: the faces, the face cells, voxels,
// outside (clamped) and anywhere inside.
float coordinate(Rng& rng, float top) {
    const float u = rng.uniform();
    switch (int(rng.uniform() * 8.f)) {
    case 0: return 0.f;                                    // the low face
    case 1: return top;                                    // the last voxel: cell n-2, fraction 1
    case 2: return -2.f + u * (top + 4.f);                 // partly outside: clamped
    case 3: return std::floor(u * (top + 1.f));            // on a voxel
    case 4: return u;                                      // the low face cell
    case 5: return top - u;                                // the high face cell
    case 6: return std::nextafter(top, 0.f);               // just inside the last voxel
    default: return u * top;
    }
}

template <class T>
Worst compare(const Volume& v, const Variant& variant, uint64_t seed) {
    SamplingDesc desc;
    desc.reconstruction = variant.filter;
    desc.prefilter = variant.prefilter;
    const std::shared_ptr<const SamplingData> data = prepare_sampling(v, desc);
    const Sampler<T> sampler(v, desc, data.get());
    const float* coefficients = variant.prefilter ? data->coefficients.data() : nullptr;
    const TricubicBatch batch(v, variant.filter, coefficients);
    EXPECT_TRUE(batch.supported());
    if (!batch.supported()) return {};
    double scale = std::max({1.0, std::abs(v.min_value()), std::abs(v.max_value())});
    if (coefficients)
        for (float c : data->coefficients) scale = std::max(scale, double(std::abs(c)));
    Rng rng(seed, 1, 0);
    const Vec3f top(v.dims() - 1);
    Worst worst;
    for (int round = 0; round < 600; ++round) {
        const int n = 1 + round % kCapacity;
        float x[kCapacity], y[kCapacity], z[kCapacity], out[kCapacity];
        for (int i = 0; i < kCapacity; ++i) {
            x[i] = coordinate(rng, top.x);
            y[i] = coordinate(rng, top.y);
            z[i] = coordinate(rng, top.z);
        }
        batch(x, y, z, n, out);
        for (int i = 0; i < n; ++i) {
            const Vec3f p(x[i], y[i], z[i]);
            const float expected = sampler.value(p);
            const double d = std::abs(double(out[i]) - double(expected)) / scale;
            ++worst.points;
            if (out[i] != expected) ++worst.differing;
            if (d > worst.difference || (worst.difference == 0.0 && out[i] != expected)) {
                worst.difference = d;
                worst.p = p;
                worst.expected = expected;
                worst.got = out[i];
            }
        }
    }
    return worst;
}

// Odd grids, and axes of 2, 3 and 4 voxels along x, y and z, where one row or column holds the
// mirrored taps of both faces.
const Vec3i kGrids[] = {Vec3i(13, 7, 5), Vec3i(4, 2, 9), Vec3i(2, 5, 4), Vec3i(3, 4, 2), Vec3i(5, 3, 3)};

template <class T>
void check(VoxelType type, uint64_t seed) {
    const double tolerance = std::ldexp(1.0, -18);
    double worst[3] = {0.0, 0.0, 0.0};
    int differing = 0, points = 0;
    for (const Vec3i& dims : kGrids) {
        const Volume v = test::random_voxels(type, dims, seed++);
#ifdef __SANITIZE_ADDRESS__
        __asan_poison_memory_region(v.bytes().data() + v.size_bytes(), VoxelBuffer::kReadPadding);
#endif
        for (int f = 0; f < 3; ++f) {
            const Variant& variant = kVariants[f];
            const Worst w = compare<T>(v, variant, seed * 31 + 7);
            worst[f] = std::max(worst[f], w.difference);
            differing += w.differing;
            points += w.points;
            EXPECT_LE(w.difference, tolerance)
                << voxel_type_name(type) << " " << dims.x << "x" << dims.y << "x" << dims.z << " " << variant.name
                << ": at (" << w.p.x << ", " << w.p.y << ", " << w.p.z << ") the sampler gives " << w.expected
                << ", the batch " << w.got;
        }
#ifdef __SANITIZE_ADDRESS__
        __asan_unpoison_memory_region(v.bytes().data() + v.size_bytes(), VoxelBuffer::kReadPadding);
#endif
    }
    std::printf("%-3s worst difference over the largest |value|: %s %.3g, %s %.3g, %s %.3g; %d of %d values not bit-identical\n",
                voxel_type_name(type), kVariants[0].name, worst[0], kVariants[1].name, worst[1], kVariants[2].name,
                worst[2], differing, points);
}

}  // namespace

TEST(TricubicBatch, MatchesTheSamplerForEveryTypeAndFilter) {
    std::printf("SIMD target %s\n", TricubicBatch::target_name());
    check<uint8_t>(VoxelType::u8, 21);
    check<uint16_t>(VoxelType::u16, 41);
    check<int16_t>(VoxelType::i16, 61);
    check<float>(VoxelType::f32, 81);
}

TEST(TricubicBatch, RefusesWhatItCannotTake) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 8);
    const Volume u16(g, VoxelType::u16), i8(g, VoxelType::i8);
    EXPECT_TRUE(TricubicBatch(u16, Reconstruction::tricubic_bspline, nullptr).supported());
    EXPECT_TRUE(TricubicBatch(u16, Reconstruction::catmull_rom, nullptr).supported());
    EXPECT_FALSE(TricubicBatch(u16, Reconstruction::trilinear, nullptr).supported());
    EXPECT_FALSE(TricubicBatch(u16, Reconstruction::nearest, nullptr).supported());
    EXPECT_FALSE(TricubicBatch(i8, Reconstruction::tricubic_bspline, nullptr).supported());
    EXPECT_FALSE(TricubicBatch(Volume(g, VoxelType::u32), Reconstruction::catmull_rom, nullptr).supported());
    // The prefiltered B-spline reads only the f32 coefficients, whatever the voxels' type.
    const std::vector<float> coefficients(512, 0.f);
    EXPECT_TRUE(TricubicBatch(i8, Reconstruction::tricubic_bspline, coefficients.data()).supported());
    g.dims = Vec3i(8, 1, 8);  // one voxel along y: the Sampler's taps all read it, no cell to place
    EXPECT_FALSE(TricubicBatch(Volume(g, VoxelType::u8), Reconstruction::catmull_rom, nullptr).supported());
}
