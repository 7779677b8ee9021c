// 1-D and 2-D transfer functions against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/classify/transfer_function_1d.h"
#include "voxray/classify/transfer_function_2d.h"
#include "voxray/core/error.h"

using namespace voxray;

TEST(TransferFunction1D, LinearBetweenPointsZeroOutside) {
    TransferFunction1D tf({{10.f, 0.f}, {20.f, 1.f}, {40.f, 0.5f}});
    EXPECT_FLOAT_EQ(tf(10.f), 0.f);
    EXPECT_FLOAT_EQ(tf(15.f), 0.5f);
    EXPECT_FLOAT_EQ(tf(20.f), 1.f);
    EXPECT_FLOAT_EQ(tf(30.f), 0.75f);
    EXPECT_FLOAT_EQ(tf(40.f), 0.5f);  // top point inclusive
    EXPECT_FLOAT_EQ(tf(9.99f), 0.f);
    EXPECT_FLOAT_EQ(tf(40.01f), 0.f);
    EXPECT_FLOAT_EQ(tf(std::nanf("")), 0.f);
    EXPECT_FALSE(TransferFunction1D::needs_gradient);
}

TEST(TransferFunction1D, ClampExtendsTheEndPoints) {
    TransferFunction1D tf({{10.f, 0.2f}, {20.f, 0.4f}}, TransferFunction1D::Outside::clamp);
    EXPECT_FLOAT_EQ(tf(-100.f), 0.2f);
    EXPECT_FLOAT_EQ(tf(1e6f), 0.4f);
    EXPECT_FLOAT_EQ(tf(std::nanf("")), 0.f);
    EXPECT_FLOAT_EQ(tf.max_alpha(-5.f, 0.f), 0.2f);
    EXPECT_FLOAT_EQ(tf.max_alpha(30.f, 40.f), 0.4f);
}

TEST(TransferFunction1D, SharedValueMakesARightContinuousStep) {
    TransferFunction1D tf({{0.f, 0.f}, {10.f, 0.2f}, {10.f, 0.9f}, {20.f, 0.9f}});
    EXPECT_FLOAT_EQ(tf(9.999f), 0.2f * 0.9999f);
    EXPECT_FLOAT_EQ(tf(10.f), 0.9f);
    EXPECT_FLOAT_EQ(tf(15.f), 0.9f);
    TransferFunction1D at_start({{0.f, 0.3f}, {0.f, 0.8f}, {1.f, 0.8f}});
    EXPECT_FLOAT_EQ(at_start(0.f), 0.8f);
    TransferFunction1D at_end({{0.f, 0.f}, {1.f, 0.2f}, {1.f, 0.7f}});
    EXPECT_FLOAT_EQ(at_end(1.f), 0.7f);
}

TEST(TransferFunction1D, RejectsBadPoints) {
    EXPECT_THROW(TransferFunction1D({{0.f, 0.f}}), Error);
    EXPECT_THROW(TransferFunction1D({{1.f, 0.f}, {0.f, 1.f}}), Error);
    EXPECT_THROW(TransferFunction1D({{0.f, 0.f}, {1.f, 1.1f}}), Error);
    EXPECT_THROW(TransferFunction1D({{0.f, 0.f}, {1.f, 0.f}, {1.f, 0.f}, {1.f, 0.f}}), Error);
    EXPECT_THROW(TransferFunction1D({{1.f, 0.f}, {1.f, 1.f}}), Error);
}

namespace {

Tf2dWidget box(float lo, float hi, float glo, float ghi, float alpha, float soft = 0.f) {
    Tf2dWidget w;
    w.value_lo = lo;
    w.value_hi = hi;
    w.g_lo = glo;
    w.g_hi = ghi;
    w.alpha = alpha;
    w.soft = soft;
    return w;
}

Tf2dWidget triangle(float value, float half_width, float alpha, float soft = 0.f) {
    Tf2dWidget w;
    w.shape = Tf2dWidget::Shape::triangle;
    w.value = value;
    w.half_width = half_width;
    w.alpha = alpha;
    w.soft = soft;
    return w;
}

}  // namespace

TEST(TransferFunction2D, HardBox) {
    TransferFunction2D tf({box(100.f, 200.f, 0.2f, 0.6f, 0.7f)});
    EXPECT_FLOAT_EQ(tf(150.f, 0.4f), 0.7f);
    EXPECT_FLOAT_EQ(tf(100.f, 0.2f), 0.7f);  // edges inclusive
    EXPECT_FLOAT_EQ(tf(200.f, 0.6f), 0.7f);
    EXPECT_FLOAT_EQ(tf(150.f, 0.1f), 0.f);   // gradient too small
    EXPECT_FLOAT_EQ(tf(150.f, 0.7f), 0.f);
    EXPECT_FLOAT_EQ(tf(99.f, 0.4f), 0.f);
    EXPECT_FLOAT_EQ(tf(std::nanf(""), 0.4f), 0.f);
}

TEST(TransferFunction2D, SoftBoxRampsOnBothAxes) {
    // Half-widths: 50 in value, 0.5 in g. soft = 0.5: full alpha 25 value units / 0.25 g in.
    TransferFunction2D tf({box(100.f, 200.f, 0.f, 1.f, 0.8f, 0.5f)});
    EXPECT_FLOAT_EQ(tf(150.f, 0.5f), 0.8f);
    EXPECT_FLOAT_EQ(tf(110.f, 0.5f), 0.8f * (10.f / 50.f) / 0.5f);  // value ramp: e = 0.2
    EXPECT_NEAR(tf(150.f, 0.9f), 0.8f * (0.1f / 0.5f) / 0.5f, 1e-6f);  // gradient ramp: e = 0.2
    EXPECT_NEAR(tf(110.f, 0.95f), 0.8f * 0.2f, 1e-6f);               // the smaller ramp counts
    EXPECT_FLOAT_EQ(tf(100.f, 0.5f), 0.f);
}

TEST(TransferFunction2D, TriangleWidensWithGradient) {
    TransferFunction2D tf({triangle(100.f, 40.f, 0.6f)});
    EXPECT_FLOAT_EQ(tf(115.f, 0.5f), 0.6f);  // span at g = 0.5 is +-20
    EXPECT_FLOAT_EQ(tf(120.f, 0.5f), 0.6f);  // edge inclusive
    EXPECT_FLOAT_EQ(tf(121.f, 0.5f), 0.f);
    EXPECT_FLOAT_EQ(tf(139.f, 1.f), 0.6f);
    EXPECT_FLOAT_EQ(tf(139.f, 5.f), 0.6f);  // magnitudes above 1 clamp to 1
    TransferFunction2D soft({triangle(100.f, 40.f, 0.6f, 1.f)});
    EXPECT_FLOAT_EQ(soft(110.f, 0.5f), 0.6f * 0.5f);  // tent: 1 - 10/20
    EXPECT_FLOAT_EQ(soft(100.f, 0.5f), 0.6f);
}

TEST(TransferFunction2D, OverlapTakesTheMaximum) {
    TransferFunction2D tf({box(0.f, 100.f, 0.f, 1.f, 0.3f), box(50.f, 150.f, 0.f, 1.f, 0.5f)});
    EXPECT_FLOAT_EQ(tf(75.f, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(tf(25.f, 0.5f), 0.3f);
    EXPECT_FLOAT_EQ(tf.max_alpha(0.f, 10.f), 0.3f);
    EXPECT_FLOAT_EQ(tf.max_alpha(60.f, 70.f), 0.5f);
    EXPECT_FLOAT_EQ(tf.max_alpha(151.f, 170.f), 0.f);
}

TEST(TransferFunction2D, TriangleExtentUsesTheTopOfItsGradientRange) {
    Tf2dWidget w = triangle(100.f, 40.f, 1.f);
    w.g_hi = 0.5f;
    TransferFunction2D tf({w});
    EXPECT_FLOAT_EQ(tf.max_alpha(119.f, 130.f), 1.f);
    EXPECT_FLOAT_EQ(tf.max_alpha(121.f, 130.f), 0.f);
}

TEST(TransferFunction2D, RejectsBadWidgets) {
    EXPECT_THROW(TransferFunction2D(std::vector<Tf2dWidget>{}), Error);
    EXPECT_THROW(TransferFunction2D({box(1.f, 0.f, 0.f, 1.f, 1.f)}), Error);
    EXPECT_THROW(TransferFunction2D({box(0.f, 1.f, 0.5f, 0.4f, 1.f)}), Error);
    EXPECT_THROW(TransferFunction2D({box(0.f, 1.f, 0.f, 1.f, 1.5f)}), Error);
    EXPECT_THROW(TransferFunction2D({box(0.f, 1.f, 0.f, 1.f, 1.f, 2.f)}), Error);
    EXPECT_THROW(TransferFunction2D({triangle(0.f, -1.f, 1.f)}), Error);
}
