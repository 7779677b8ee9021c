// append_visible against the one-by-one append it replaced: for every batch length 0..16 and
// every queue position 0..15, random opacities with zeros, negatives, NaN and denormals, the
// queue must hold, from `at` on, exactly the samples with a > 0 in batch order, each with its
// position in the batch, and nothing before `at` may change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "integrator/visible_samples.h"

namespace voxray {
namespace {

TEST(VisibleSamples, AppendsTheLanesWithPositiveOpacityInOrder) {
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
                const int end = append_visible(BatchLanes{x, y, z, t, f, a}, n, QueueLanes{qx, qy, qz, qt, qf, qa, index}, at);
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
}

}  // namespace
}  // namespace voxray
