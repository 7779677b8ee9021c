// Linear opacity/material classification (seed 003 §4.3.1, §4.4) against hand-computed values,
// and both readings of the printed formula (docs/seed-readings.md).
#include <gtest/gtest.h>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/linear_opacity.h"
#include "voxray/core/error.h"

using namespace voxray;

namespace {

// The formula exactly as the seed prints it, for one segment [f1, f2] with transition p.
float as_printed(float f, float f1, float a1, float f2, float a2, float p) {
    const float t = f1 + p * (f2 - f1);
    if (f >= f1 && f < t) return a1;
    if (f >= t && f < f2) return a2 * (f - t) / (f2 - f1) + a1 * (f2 - f) / (f2 - f1);
    return 0.f;
}

}  // namespace

TEST(LinearOpacity, HandComputedValuesWithTransition) {
    // f1 = 100 (alpha 0.2, p = 0.5), f2 = 200 (alpha 0.8): t = 150.
    LinearOpacity op({{100.f, 0.2f, 0.5f}, {200.f, 0.8f, 0.f}});
    EXPECT_FLOAT_EQ(op(100.f), 0.2f);   // on the first isovalue
    EXPECT_FLOAT_EQ(op(149.f), 0.2f);   // plateau up to t
    EXPECT_FLOAT_EQ(op(150.f), 0.2f);   // ramp starts at alpha_1 (continuous at t)
    EXPECT_FLOAT_EQ(op(175.f), 0.5f);   // halfway along [t, f2]: 0.2 + 0.6 * 25/50
    EXPECT_FLOAT_EQ(op(200.f), 0.8f);   // top point inclusive
    EXPECT_FLOAT_EQ(op(99.999f), 0.f);  // below every range
    EXPECT_FLOAT_EQ(op(200.01f), 0.f);  // above every range
    EXPECT_FLOAT_EQ(op(std::nanf("")), 0.f);
}

TEST(LinearOpacity, PZeroIsPlainLinearAndPOneIsAStep) {
    LinearOpacity p0({{0.f, 0.f, 0.f}, {10.f, 1.f, 0.f}});
    EXPECT_FLOAT_EQ(p0(2.5f), 0.25f);
    EXPECT_FLOAT_EQ(p0(7.5f), 0.75f);
    LinearOpacity p1({{0.f, 0.1f, 1.f}, {10.f, 0.9f, 0.f}});
    EXPECT_FLOAT_EQ(p1(9.99f), 0.1f);  // plateau over the whole segment
    EXPECT_FLOAT_EQ(p1(10.f), 0.9f);   // then alpha_2 exactly at f_2
}

TEST(LinearOpacity, SeveralSegmentsEachUseTheirOwnP) {
    LinearOpacity op({{0.f, 0.f, 0.f}, {100.f, 0.5f, 0.5f}, {300.f, 1.f, 0.f}});
    EXPECT_FLOAT_EQ(op(50.f), 0.25f);
    EXPECT_FLOAT_EQ(op(199.f), 0.5f);   // t = 200 on the second segment
    EXPECT_FLOAT_EQ(op(250.f), 0.75f);
}

TEST(LinearOpacity, PrintedReadingAgreesOnlyAtPZeroAndJumpsOtherwise) {
    // p = 0: both readings are the same straight line.
    LinearOpacity p0({{100.f, 0.2f, 0.f}, {200.f, 0.8f, 0.f}});
    for (float f = 100.f; f < 200.f; f += 7.f) EXPECT_NEAR(p0(f), as_printed(f, 100, 0.2f, 200, 0.8f, 0.f), 1e-6f) << f;
    // p = 0.5: as printed, alpha drops from 0.2 to 0.1 at t = 150 (weights sum to 0.5) and
    // reaches only 0.5 * 0.8 + ... below f2 -- a discontinuity; the implemented reading is continuous.
    const float before = as_printed(149.999f, 100, 0.2f, 200, 0.8f, 0.5f);
    const float after = as_printed(150.f, 100, 0.2f, 200, 0.8f, 0.5f);
    EXPECT_NEAR(before, 0.2f, 1e-6f);
    EXPECT_NEAR(after, 0.1f, 1e-6f);  // (f2 - t)/(f2 - f1) * a1 = 0.5 * 0.2
    LinearOpacity p5({{100.f, 0.2f, 0.5f}, {200.f, 0.8f, 0.f}});
    EXPECT_NEAR(p5(149.999f), p5(150.f), 1e-5f);
    EXPECT_NEAR(p5(199.999f), 0.8f, 1e-4f);
    EXPECT_NEAR(as_printed(199.999f, 100, 0.2f, 200, 0.8f, 0.5f), 0.4f, 1e-4f);  // jumps to 0.8 at f2
}

TEST(LinearOpacity, MaxAlphaBoundsEveryValueInTheRange) {
    LinearOpacity op({{100.f, 0.f, 0.f}, {150.f, 0.f, 0.f}, {200.f, 0.7f, 0.3f}, {400.f, 0.1f, 0.f}});
    EXPECT_EQ(op.max_alpha(0.f, 99.f), 0.f);
    EXPECT_EQ(op.max_alpha(401.f, 1000.f), 0.f);
    EXPECT_EQ(op.max_alpha(100.f, 149.f), 0.f);  // a transparent segment stays skippable
    for (float lo = 0.f; lo < 450.f; lo += 13.f)
        for (float hi = lo; hi < 450.f; hi += 17.f) {
            float bound = op.max_alpha(lo, hi);
            for (float f = lo; f <= hi; f += 1.f) ASSERT_LE(op(f), bound + 1e-6f) << lo << " " << hi << " " << f;
        }
}

TEST(LinearOpacity, RejectsBadControlPoints) {
    EXPECT_THROW(LinearOpacity({{0.f, 0.f, 0.f}}), Error);
    EXPECT_THROW(LinearOpacity({{0.f, 0.f, 0.f}, {0.f, 1.f, 0.f}}), Error);
    EXPECT_THROW(LinearOpacity({{0.f, 1.5f, 0.f}, {1.f, 1.f, 0.f}}), Error);
    EXPECT_THROW(LinearOpacity({{0.f, 0.f, -0.1f}, {1.f, 1.f, 0.f}}), Error);
}

TEST(LinearMaterial, InterpolatesEveryComponentWithTheSameP) {
    Material a{Vec3f(1, 0, 0), 0.1f, 0.5f, 0.0f, 10.f};
    Material b{Vec3f(0, 0, 1), 0.3f, 0.9f, 1.0f, 30.f};
    LinearMaterial lm({{0.f, a, 0.5f}, {100.f, b, 0.f}});
    Material m = lm(25.f);  // plateau
    EXPECT_EQ(m.color, Vec3f(1, 0, 0));
    m = lm(75.f);  // halfway along [50, 100]
    EXPECT_FLOAT_EQ(m.color.r, 0.5f);
    EXPECT_FLOAT_EQ(m.color.b, 0.5f);
    EXPECT_FLOAT_EQ(m.ambient, 0.2f);
    EXPECT_FLOAT_EQ(m.diffuse, 0.7f);
    EXPECT_FLOAT_EQ(m.specular, 0.5f);
    EXPECT_FLOAT_EQ(m.shininess, 20.f);
    Material outside = lm(-1.f);  // "0 otherwise": black, no reflection
    EXPECT_EQ(outside.color, Vec3f(0.f));
    EXPECT_EQ(outside.diffuse, 0.f);
}
