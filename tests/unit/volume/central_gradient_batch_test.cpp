// The SIMD blended central-difference gradient against the scalar Sampler, for u8, u16 and
// i16 (negative values included): random points over the whole grid, on cell faces and on
// voxels, every batch length. Where the kernel says `interior`, the three components must match
// the Sampler's to 2^-20 of their magnitude (bit-identical with FMA contraction); it must say so
// exactly for the cells away from the grid's faces, where Sampler::central_blended takes its
// interior path. The kernel rounds in its own order (vector FMAs where the scalar code's
// contraction differs), so the components are compared on the data's scale: within 2^-20 of the
// value range, a few float ulps of the voxels they are differences of.
#include <gtest/gtest.h>

#include <cmath>

#include "../simd_targets_test_util.h"
#include "sampling_test_util.h"
#include "voxray/core/rng.h"
#include "voxray/volume/central_gradient_batch.h"
#include "voxray/volume/sampler.h"

using namespace voxray;

namespace {


// Sampler::central_blended's interior test, from the point's cell.
bool interior_cell(const Vec3f& p, const Vec3i& n) {
    for (int a = 0; a < 3; ++a) {
        const float x = std::clamp(p[a], 0.f, float(n[a] - 1));
        const int c = std::min(int(x), n[a] - 2);
        if (c < 1 || c + 2 >= n[a]) return false;
    }
    return true;
}

template <class T>
void check(VoxelType type, uint64_t seed) {
    const Volume v = test::random_voxels(type, Vec3i(11, 9, 7), seed);
    const Sampler<T> sampler(v);
    const CentralGradientBatch batch(v);
    ASSERT_TRUE(batch.supported());
    Rng rng(seed, 1, 0);
    const Vec3f top(v.dims() - 1);
    double worst = 0.0;
    int interior_points = 0;
    for (int round = 0; round < 400; ++round) {
        const int n = 1 + round % CentralGradientBatch::kCapacity;
        float x[16], y[16], z[16], gx[16], gy[16], gz[16];
        int32_t inside[16];
        for (int i = 0; i < 16; ++i) {
            Vec3f p;
            for (int a = 0; a < 3; ++a) {
                const float u = rng.uniform();
                const int kind = int(rng.uniform() * 4.f);
                p[a] = kind == 0 ? std::floor(u * top[a]) : kind == 1 ? top[a] : u * top[a];
            }
            x[i] = p.x, y[i] = p.y, z[i] = p.z;
        }
        batch(x, y, z, n, gx, gy, gz, inside);
        for (int i = 0; i < n; ++i) {
            const Vec3f p(x[i], y[i], z[i]);
            ASSERT_EQ(inside[i] != 0, interior_cell(p, v.dims())) << "at " << p.x << " " << p.y << " " << p.z;
            if (!inside[i]) continue;
            ++interior_points;
            const Vec3f e = sampler.gradient(p);
            for (int a = 0; a < 3; ++a) {
                const float got = a == 0 ? gx[i] : a == 1 ? gy[i] : gz[i];
                worst = std::max(worst, std::abs(double(got) - double(e[a])) / (v.max_value() - v.min_value()));
            }
        }
    }
    std::printf("%s: %d interior points, worst difference %.3g of the value range\n", voxel_type_name(type), interior_points, worst);
    EXPECT_GT(interior_points, 500);
    EXPECT_LE(worst, std::ldexp(1.0, -20));
}

}  // namespace

TEST(CentralGradientBatch, MatchesTheSamplerInsideAndFlagsTheFaceCells) {
    test::for_each_simd_target([] {
        check<uint8_t>(VoxelType::u8, 1);
        check<uint16_t>(VoxelType::u16, 2);
        check<int16_t>(VoxelType::i16, 3);
    });
}

TEST(CentralGradientBatch, RefusesWhatItCannotGather) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 8);
    EXPECT_FALSE(CentralGradientBatch(Volume(g, VoxelType::f32)).supported());
    g.dims = Vec3i(8, 3, 8);  // no interior cell
    EXPECT_FALSE(CentralGradientBatch(Volume(g, VoxelType::u8)).supported());
}

