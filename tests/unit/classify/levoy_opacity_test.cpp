// Levoy's isovalue contour and region boundary classifiers (seed 003 §4.3.2, §4.3.3) against
// hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/classify/levoy_boundary.h"
#include "voxray/classify/levoy_isovalue.h"
#include "voxray/classify/opacity_classifier.h"
#include "voxray/core/error.h"

using namespace voxray;

TEST(LevoyIsovalue, HandComputedFallOff) {
    // f_v = 100, alpha_v = 0.8, r_v = 2 voxels; G_max = 10 value/voxel.
    LevoyIsovalueClassifier c({{100.f, 0.8f, 2.f}});
    c.set_gradient_max(10.f);
    // g_n = 0.5 -> |grad f| = 5, reach r|grad f| = 10.
    EXPECT_FLOAT_EQ(c(100.f, 0.5f), 0.8f);              // on the isosurface
    EXPECT_FLOAT_EQ(c(105.f, 0.5f), 0.8f * (1 - 0.5f));  // half a thickness away: 1 - 5/10
    EXPECT_FLOAT_EQ(c(92.f, 0.5f), 0.8f * 0.2f);         // |100-92|/(2*5) = 0.8
    EXPECT_FLOAT_EQ(c(110.f, 0.5f), 0.f);                // exactly at the r_v edge: 1 - 1
    EXPECT_FLOAT_EQ(c(110.01f, 0.5f), 0.f);              // beyond it
    EXPECT_FLOAT_EQ(c(89.9f, 0.5f), 0.f);
    // A steeper gradient thins the shell in value, which keeps it r_v voxels thick in space.
    EXPECT_FLOAT_EQ(c(105.f, 1.f), 0.8f * 0.75f);  // 1 - 5/20
}

TEST(LevoyIsovalue, ZeroGradientIsOpaqueOnlyExactlyOnTheIsovalue) {
    LevoyIsovalueClassifier c({{100.f, 0.6f, 1.f}});
    c.set_gradient_max(10.f);
    EXPECT_FLOAT_EQ(c(100.f, 0.f), 0.6f);
    EXPECT_FLOAT_EQ(c(std::nextafter(100.f, 200.f), 0.f), 0.f);
    EXPECT_FLOAT_EQ(c(99.f, 0.f), 0.f);
    EXPECT_FLOAT_EQ(c(100.f, -1.f), 0.6f);  // negative magnitudes clamp to 0
}

TEST(LevoyIsovalue, GradientAboveTheVolumeMaximumIsClampedToIt) {
    LevoyIsovalueClassifier c({{100.f, 1.f, 1.f}});
    c.set_gradient_max(4.f);
    EXPECT_FLOAT_EQ(c(102.f, 1.f), 0.5f);
    EXPECT_FLOAT_EQ(c(102.f, 3.f), 0.5f);  // interpolated gradients may exceed G_max a little
}

TEST(LevoyIsovalue, WithoutGradientMaxEverySampleCountsAsFlat) {
    LevoyIsovalueClassifier c({{100.f, 1.f, 1.f}});
    EXPECT_EQ(c.gradient_max(), 0.f);
    EXPECT_FLOAT_EQ(c(100.f, 1.f), 1.f);
    EXPECT_FLOAT_EQ(c(100.5f, 1.f), 0.f);
}

TEST(LevoyIsovalue, SeveralIsovaluesCombineAsOneMinusProductOfTransparencies) {
    // Two shells overlapping at f = 102 with G = 4 (g_n = 1): a1 = 0.5 (1 - 2/8) = 0.375,
    // a2 = 0.4 (1 - 2/4) = 0.2; total 1 - 0.625 * 0.8 = 0.5.
    LevoyIsovalueClassifier c({{100.f, 0.5f, 2.f}, {104.f, 0.4f, 1.f}});
    c.set_gradient_max(4.f);
    EXPECT_FLOAT_EQ(c(102.f, 1.f), 0.5f);
    EXPECT_FLOAT_EQ(c(100.f, 1.f), 0.5f);  // the second shell does not reach 100 (|4|/4 = 1)
}

TEST(LevoyIsovalue, NaNIsTransparentAndBadParametersAreRejected) {
    LevoyIsovalueClassifier c({{0.f, 1.f, 1.f}});
    c.set_gradient_max(1.f);
    EXPECT_EQ(c(std::nanf(""), 0.5f), 0.f);
    EXPECT_THROW(LevoyIsovalueClassifier(std::vector<Isovalue>{}), Error);
    EXPECT_THROW(LevoyIsovalueClassifier({{0.f, 1.5f, 1.f}}), Error);
    EXPECT_THROW(LevoyIsovalueClassifier({{0.f, 1.f, 0.f}}), Error);
    EXPECT_THROW(LevoyIsovalueClassifier({{INFINITY, 1.f, 1.f}}), Error);
}

TEST(LevoyIsovalue, OpacityClassifierForwardsTheGradientMaximum) {
    OpacityClassifier oc(LevoyIsovalueClassifier({{100.f, 1.f, 1.f}}));
    EXPECT_TRUE(oc.needs_gradient());
    oc.set_gradient_max(8.f);
    EXPECT_FLOAT_EQ(oc(104.f, 1.f), 0.5f);
    EXPECT_FLOAT_EQ(std::get<LevoyIsovalueClassifier>(oc.variant()).gradient_max(), 8.f);
    OpacityClassifier linear(LinearOpacity({{0.f, 0.f, 0.f}, {1.f, 1.f, 0.f}}));
    linear.set_gradient_max(8.f);  // a no-op for classifiers without it
    EXPECT_FLOAT_EQ(linear(0.5f, 0.f), 0.5f);
}

TEST(LevoyBoundary, HandComputedValues) {
    // Points (50, 0.2), (150, 0.6); h = 0.5.
    LevoyBoundaryClassifier c({{50.f, 0.2f}, {150.f, 0.6f}}, 0.5f);
    EXPECT_FLOAT_EQ(c(100.f, 0.25f), 0.5f * 0.4f);  // (0.25 / 0.5) * lerp = 0.5 * 0.4
    EXPECT_FLOAT_EQ(c(50.f, 0.25f), 0.5f * 0.2f);   // lower end inclusive
    EXPECT_FLOAT_EQ(c(150.f, 0.25f), 0.5f * 0.6f);  // upper end inclusive
    EXPECT_FLOAT_EQ(c(49.9f, 1.f), 0.f);             // outside every range
    EXPECT_FLOAT_EQ(c(150.1f, 1.f), 0.f);
    EXPECT_FLOAT_EQ(c(100.f, 0.f), 0.f);             // homogeneous tissue vanishes
}

TEST(LevoyBoundary, ClampsToOne) {
    LevoyBoundaryClassifier c({{0.f, 1.f}, {10.f, 1.f}}, 0.1f);
    EXPECT_FLOAT_EQ(c(5.f, 0.05f), 0.5f);
    EXPECT_FLOAT_EQ(c(5.f, 0.1f), 1.f);
    EXPECT_FLOAT_EQ(c(5.f, 0.9f), 1.f);  // 9 before the clamp
    EXPECT_FLOAT_EQ(c.max_alpha(0.f, 10.f), 1.f);
}

TEST(LevoyBoundary, SeveralSegments) {
    LevoyBoundaryClassifier c({{0.f, 0.f}, {100.f, 1.f}, {200.f, 0.f}}, 1.f);
    EXPECT_FLOAT_EQ(c(150.f, 0.5f), 0.25f);
    EXPECT_FLOAT_EQ(c(100.f, 0.5f), 0.5f);
    EXPECT_EQ(c.max_alpha(-10.f, -1.f), 0.f);
}

TEST(LevoyBoundary, RejectsBadParameters) {
    EXPECT_THROW(LevoyBoundaryClassifier({{0.f, 0.f}}, 1.f), Error);
    EXPECT_THROW(LevoyBoundaryClassifier({{0.f, 0.f}, {0.f, 1.f}}, 1.f), Error);
    EXPECT_THROW(LevoyBoundaryClassifier({{0.f, 0.f}, {1.f, 1.f}}, 0.f), Error);
    EXPECT_THROW(LevoyBoundaryClassifier({{0.f, 0.f}, {1.f, 1.f}}, -1.f), Error);
    EXPECT_THROW(LevoyBoundaryClassifier({{0.f, 2.f}, {1.f, 1.f}}, 1.f), Error);
}
