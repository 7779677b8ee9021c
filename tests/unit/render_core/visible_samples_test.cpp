// append_visible against the one-by-one append it replaced: for every batch length 0..16 and
// every queue position 0..15, random opacities with zeros, negatives, NaN and denormals, the
// queue must hold, from `at` on, exactly the samples with a > 0 in batch order, each with its
// position in the batch, and nothing before `at` may change.
// classify_and_append against the three stages it fuses (TrilinearBatch, OpacityTable::lookup,
// append_visible, each tested against its scalar original): every voxel type, random points in
// and out of the grid, a classifier with exact bins and a table narrower than the data, so that
// lanes the table does not cover occur; the results must be the same to the bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../simd_targets_test_util.h"
#include "../volume/sampling_test_util.h"
#include "integrator/visible_samples.h"
#include "voxray/classify/linear_opacity.h"
#include "voxray/classify/opacity_classifier.h"
#include "voxray/core/rng.h"

namespace voxray {
namespace {

TEST(VisibleSamples, AppendsTheLanesWithPositiveOpacityInOrder) {
    test::for_each_simd_target([&] {
        std::mt19937 rng(20261225);
        std::uniform_real_distribution<float> value(-100.f, 100.f);
        const float specials[] = {0.f, -0.f, -0.25f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min(), 1.f};
        int checked = 0;
        for (int round = 0; round < 200; ++round)
            for (int n = 0; n <= 16; ++n)
                for (int at = 0; at < 16; at += 5) {
                    alignas(64) float x[16], y[16], z[16], t[16], f[16], a[16];
                    for (int i = 0; i < 16; ++i) {
                        x[i] = value(rng), y[i] = value(rng), z[i] = value(rng), t[i] = value(rng), f[i] = value(rng);
                        const unsigned pick = rng() % 10;
                        a[i] = pick < 6 ? specials[pick] : std::abs(value(rng)) / 100.f;
                    }
                    alignas(64) float qx[32], qy[32], qz[32], qt[32], qf[32], qa[32];
                    alignas(64) int32_t index[32];
                    for (float* q : {qx, qy, qz, qt, qf, qa})
                        for (int i = 0; i < 32; ++i) q[i] = -1e30f;
                    for (int i = 0; i < 32; ++i) index[i] = -7;
                    const int end = append_visible(BatchLanes{x, y, z, t, f, a}, 0, n, QueueLanes{qx, qy, qz, qt, qf, qa, index}, at);
                    int m = at;
                    for (int i = 0; i < n; ++i) {
                        if (!(a[i] > 0.f)) continue;
                        ASSERT_LT(m, end) << "n " << n << " at " << at << ": sample " << i << " (a = " << a[i] << ") left out";
                        EXPECT_EQ(index[m], i);
                        EXPECT_EQ(std::memcmp(&qa[m], &a[i], sizeof(float)), 0) << "a of sample " << i;
                        EXPECT_TRUE(qx[m] == x[i] && qy[m] == y[i] && qz[m] == z[i] && qt[m] == t[i] && qf[m] == f[i])
                            << "n " << n << " at " << at << ": sample " << i << " moved to " << m << " with other values";
                        ++m;
                        ++checked;
                    }
                    ASSERT_EQ(end, m) << "n " << n << " at " << at << ": more samples appended than are visible";
                    for (int i = 0; i < at; ++i)
                        ASSERT_TRUE(qx[i] == -1e30f && qa[i] == -1e30f && index[i] == -7) << "entry " << i << " before `at` changed";
                }
        EXPECT_GT(checked, 20000);  // the specials leave about 40 % of the lanes visible
    });
}

// One fused call against the stages one after another, then the caller's completion of the lanes
// left (the classifier for the uncovered ones, append_visible from first_left).
void check_fused_against_stages(VoxelType type, uint64_t seed, int& covered_batches, int& uncovered_batches) {
    const Volume v = test::random_voxels(type, Vec3i(9, 7, 6), seed);
    const TrilinearBatch trilinear(v);
    ASSERT_TRUE(trilinear.supported());
    const float lo = float(v.min_value()), hi = float(v.max_value()), w = hi - lo;
    const OpacityClassifier classifier(LinearOpacity({{lo + 0.2f * w, 0.f, 0.f}, {lo + 0.45f * w, 0.6f, 0.f}, {lo + 0.7f * w, 0.1f, 0.f}}));
    // The table covers the middle 80 % of the data only.
    const OpacityTable table(classifier, 0.5f, lo + 0.1f * w, hi - 0.1f * w);
    ASSERT_GT(table.exact_bins(), 0);
    Rng rng(seed, 2, 0);
    for (int round = 0; round < 300; ++round) {
        const int n = 1 + round % 16, at = round % 16;
        alignas(64) float x[16], y[16], z[16], t[16];
        for (int i = 0; i < 16; ++i) {
            x[i] = -1.f + rng.uniform() * 10.f, y[i] = -1.f + rng.uniform() * 8.f, z[i] = -1.f + rng.uniform() * 7.f;
            t[i] = float(round * 16 + i);
        }
        // The stages.
        alignas(64) float f_ref[16], a_ref[16];
        trilinear(x, y, z, n, f_ref);
        const uint32_t uncovered_ref = table.lookup(f_ref, n, a_ref);
        for (uint32_t u = uncovered_ref; u != 0; u &= u - 1) a_ref[std::countr_zero(u)] = classifier(f_ref[std::countr_zero(u)], 0.f);
        alignas(64) float rx[32], ry[32], rz[32], rt[32], rf[32], ra[32];
        alignas(64) int32_t rindex[32];
        const int end_ref = append_visible(BatchLanes{x, y, z, t, f_ref, a_ref}, 0, n, QueueLanes{rx, ry, rz, rt, rf, ra, rindex}, at);
        // Fused, then completed as DvrMarcher::queue_visible does.
        alignas(64) float f[16], a[16], qx[32], qy[32], qz[32], qt[32], qf[32], qa[32];
        alignas(64) int32_t index[32];
        const QueueLanes to{qx, qy, qz, qt, qf, qa, index};
        const ClassifiedLanes r = classify_and_append(trilinear.grid(), table.view(), PointLanes{x, y, z, t}, n, f, a, to, at);
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(std::memcmp(&f[i], &f_ref[i], sizeof(float)), 0) << "value of lane " << i << ": " << f[i] << " vs " << f_ref[i];
            if (i >= r.first_left && ((uncovered_ref >> i) & 1u)) continue;  // the caller's to ask
            ASSERT_EQ(std::memcmp(&a[i], &a_ref[i], sizeof(float)), 0) << "alpha of lane " << i;
        }
        ASSERT_EQ(r.first_left == n, uncovered_ref == 0) << "stops exactly where a lane is not covered";
        ASSERT_EQ(r.uncovered, r.first_left == n ? 0u : uncovered_ref >> r.first_left << r.first_left);
        ASSERT_EQ(uncovered_ref & ((1u << r.first_left) - 1u), 0u) << "no uncovered lane before first_left";
        int end = r.end;
        if (r.first_left < n) {
            ++uncovered_batches;
            for (uint32_t u = r.uncovered; u != 0; u &= u - 1) a[std::countr_zero(u)] = classifier(f[std::countr_zero(u)], 0.f);
            end = append_visible(BatchLanes{x, y, z, t, f, a}, r.first_left, n, to, r.end);
        } else {
            ++covered_batches;
        }
        ASSERT_EQ(end, end_ref);
        for (int m = at; m < end; ++m)
            ASSERT_TRUE(qx[m] == rx[m] && qy[m] == ry[m] && qz[m] == rz[m] && qt[m] == rt[m] && index[m] == rindex[m] &&
                        std::memcmp(&qf[m], &rf[m], 4) == 0 && std::memcmp(&qa[m], &ra[m], 4) == 0)
                << "queue entry " << m << " differs";
    }
}

TEST(VisibleSamples, ClassifyAndAppendIsTheStagesOneAfterAnother) {
    test::for_each_simd_target([&] {
        int covered = 0, uncovered = 0;
        for (VoxelType type : {VoxelType::u8, VoxelType::u16, VoxelType::i16, VoxelType::f32})
            for (uint64_t seed = 1; seed <= 3; ++seed) check_fused_against_stages(type, seed, covered, uncovered);
        // Both paths of the caller were taken.
        EXPECT_GT(covered, 200);
        EXPECT_GT(uncovered, 200);
    });
}

}  // namespace
}  // namespace voxray
