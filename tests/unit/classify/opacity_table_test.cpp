// OpacityTable: the ray caster's tabulated, step-corrected classification, against the
// classifier it tabulates. Expected: every alpha the table gives lies within 2 kTolerance of
// correct_opacity(classifier(f)); bins holding a control point, a transition or a jump are
// evaluated exactly; values outside the table and NaN are left to the classifier.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../simd_targets_test_util.h"
#include "voxray/classify/opacity_table.h"
#include "voxray/core/error.h"
#include "voxray/integrator/opacity_correction.h"

namespace voxray {
namespace {

struct Worst {
    double error = 0;
    float at = 0;
    size_t looked_up = 0;
};

// Random values over [lo, hi] plus every control point and its float neighbours.
Worst worst_error(const OpacityTable& table, const OpacityClassifier& c, float ratio, float lo, float hi,
                  const std::vector<float>& points) {
    std::vector<float> values;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(lo, hi);
    for (int i = 0; i < 200000; ++i) values.push_back(u(rng));
    for (float p : points)
        for (float v : {p, std::nextafter(p, -1e30f), std::nextafter(p, 1e30f), p - 1e-3f, p + 1e-3f}) values.push_back(v);
    values.push_back(lo), values.push_back(hi);
    Worst w;
    for (float f : values) {
        float a;
        if (!table.lookup(f, a)) continue;
        ++w.looked_up;
        const double e = std::abs(double(a) - double(correct_opacity(c(f, 0.f), ratio)));
        if (e > w.error) w.error = e, w.at = f;
    }
    return w;
}

TEST(OpacityTable, LinearClassifierWithPlateausRampsAndAJumpAtItsEnd) {
    // A plateau-then-ramp segment (p = 0.5), a ramp, and the top point at 180 inside data that
    // reaches 255: alpha jumps from 0.8 to 0 there.
    const LinearOpacity linear({{40.f, 0.f, 0.f}, {90.f, 0.3f, 0.5f}, {180.f, 0.8f, 0.f}});
    const OpacityClassifier c(linear);
    for (float ratio : {1.f, 0.5f, 0.37f}) {
        const OpacityTable table(c, ratio, 0.f, 255.f);
        const Worst w = worst_error(table, c, ratio, 0.f, 255.f, {40.f, 90.f, 115.f, 180.f});
        EXPECT_LE(w.error, 2 * OpacityTable::kTolerance) << "ratio " << ratio << ": at f = " << w.at;
        EXPECT_GT(w.looked_up, 190000u) << "nearly every value comes from the table";
        // The bins of 40, 90, the transition 115 and 180; the corrected ramps' curvature may add a few.
        EXPECT_GE(table.exact_bins(), 4) << "ratio " << ratio;
        EXPECT_LE(table.exact_bins(), 64) << "ratio " << ratio;
    }
}

TEST(OpacityTable, StepTransferFunctionAndValuesBeyondTheTable) {
    // A right-continuous step at 1000 (two points at one value) in u16-like data.
    const TransferFunction1D tf({{0.f, 0.f}, {1000.f, 0.1f}, {1000.f, 0.9f}, {65535.f, 0.9f}});
    const OpacityClassifier c(tf);
    const OpacityTable table(c, 0.5f, 0.f, 65535.f);
    const Worst w = worst_error(table, c, 0.5f, 0.f, 65535.f, {0.f, 1000.f, 65535.f});
    EXPECT_LE(w.error, 2 * OpacityTable::kTolerance) << "at f = " << w.at;
    float a;
    EXPECT_FALSE(table.lookup(-1.f, a));
    EXPECT_FALSE(table.lookup(65536.f, a));
    EXPECT_FALSE(table.lookup(std::numeric_limits<float>::quiet_NaN(), a));
    EXPECT_FALSE(table.lookup(1000.f, a)) << "the step's bin is evaluated exactly";
}

TEST(OpacityTable, GradientClassifiersHaveNoTable) {
    const OpacityClassifier levoy(LevoyIsovalueClassifier({{100.f, 0.8f, 2.f}}));
    EXPECT_THROW(OpacityTable(levoy, 0.5f, 0.f, 255.f), Error);
    // A constant volume: no range, no table; every value goes to the classifier.
    const OpacityTable flat(OpacityClassifier(LinearOpacity({{0.f, 0.f, 0.f}, {10.f, 1.f, 0.f}})), 1.f, 5.f, 5.f);
    float a;
    EXPECT_FALSE(flat.lookup(5.f, a));
}

// The SIMD batch lookup against lookup() value by value: the same alpha where the table covers
// the value (to an ulp: the scalar lerp is one fused multiply-add only where the compiler
// contracts it), 0 and the lane's bit where it does not (outside the range, NaN, exact bins),
// for every batch length, with the values beyond n ignored.
TEST(OpacityTable, BatchLookupIsTheValueByValueLookup) {
    test::for_each_simd_target([&] {
        const LinearOpacity linear({{40.f, 0.f, 0.f}, {90.f, 0.3f, 0.5f}, {180.f, 0.8f, 0.f}});
        const OpacityClassifier c(linear);
        const OpacityTable table(c, 0.5f, 0.f, 255.f);
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(-20.f, 275.f);
        const float specials[] = {std::numeric_limits<float>::quiet_NaN(), 0.f, 255.f, 40.f, 90.f, 180.f,
                                  std::nextafter(255.f, 1e30f), -0.f, 1e30f, -1e30f};
        size_t covered = 0, uncovered = 0;
        for (int round = 0; round < 4000; ++round) {
            const int n = 1 + round % OpacityTable::kBatch;
            alignas(64) float f[OpacityTable::kBatch], alpha[OpacityTable::kBatch];
            for (int i = 0; i < OpacityTable::kBatch; ++i) f[i] = round % 3 == 0 && i % 4 == 1 ? specials[(round + i) % 10] : u(rng);
            const uint32_t bits = table.lookup(f, n, alpha);
            EXPECT_EQ(bits >> n, 0u) << "no bits beyond n = " << n;
            for (int i = 0; i < n; ++i) {
                float expected = 0.f;
                const bool in_table = table.lookup(f[i], expected);
                ASSERT_EQ(((bits >> i) & 1u) != 0, !in_table) << "f = " << f[i];
                if (in_table) {
                    ++covered;
                    ASSERT_NEAR(alpha[i], expected, 2e-7f) << "f = " << f[i];
                } else {
                    ++uncovered;
                    ASSERT_EQ(alpha[i], 0.f) << "f = " << f[i];
                }
            }
        }
        EXPECT_GT(covered, 20000u);
        EXPECT_GT(uncovered, 2000u) << "values outside the range, NaN and exact bins were tried";
        // A constant volume has no table: every lane is the classifier's.
        const OpacityTable flat(OpacityClassifier(LinearOpacity({{0.f, 0.f, 0.f}, {10.f, 1.f, 0.f}})), 1.f, 5.f, 5.f);
        alignas(64) float f[OpacityTable::kBatch] = {5.f}, alpha[OpacityTable::kBatch];
        EXPECT_EQ(flat.lookup(f, 3, alpha), 7u);
    });
}

}  // namespace
}  // namespace voxray
