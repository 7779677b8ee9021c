// Where classifiers are ill-defined, pinned (DESIGN: the test suite includes the places where
// methods fail). The Levoy formulas divide by |grad f| and multiply by it; at zero gradient,
// on the isovalue exactly, at the thickness edge and where shells overlap we fix the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "voxray/classify/levoy_boundary.h"
#include "voxray/classify/levoy_isovalue.h"
#include "voxray/classify/transfer_function_2d.h"

using namespace voxray;

TEST(FailureRegions, IsovalueAtZeroGradientIsAlphaOnTheValueAndZeroElsewhere) {
    LevoyIsovalueClassifier c({{128.f, 0.7f, 3.f}});
    c.set_gradient_max(20.f);
    EXPECT_EQ(c(128.f, 0.f), 0.7f);
    EXPECT_EQ(c(127.f, 0.f), 0.f);
    EXPECT_EQ(c(128.f + 1e-4f, 0.f), 0.f);
    // The smallest positive gradient does not divide by zero and gives a finite answer.
    const float tiny = std::numeric_limits<float>::denorm_min();
    EXPECT_EQ(c(128.f, tiny), 0.7f);
    EXPECT_EQ(c(129.f, tiny), 0.f);
    EXPECT_TRUE(std::isfinite(c(128.f, tiny)));
    EXPECT_EQ(c(128.f, std::nanf("")), 0.7f);  // NaN gradient counts as zero
}

TEST(FailureRegions, IsovalueAtTheThicknessEdgeIsZeroAndContinuous) {
    LevoyIsovalueClassifier c({{0.f, 1.f, 2.f}});
    c.set_gradient_max(1.f);
    EXPECT_EQ(c(2.f, 1.f), 0.f);   // |f_v - f| = r_v |grad f|: the seed's boundary case is included, value 0
    EXPECT_EQ(c(-2.f, 1.f), 0.f);
    EXPECT_NEAR(c(1.999f, 1.f), 0.0005f, 1e-6f);
}

TEST(FailureRegions, IsovalueCombinationIsOneMinusProductNotSum) {
    // Two coincident isovalues of alpha 0.5 give 0.75, not 1.0; three give 0.875.
    LevoyIsovalueClassifier two({{10.f, 0.5f, 1.f}, {10.f, 0.5f, 1.f}});
    LevoyIsovalueClassifier three({{10.f, 0.5f, 1.f}, {10.f, 0.5f, 1.f}, {10.f, 0.5f, 1.f}});
    EXPECT_FLOAT_EQ(two(10.f, 0.f), 0.75f);
    EXPECT_FLOAT_EQ(three(10.f, 0.f), 0.875f);
    // An opaque isovalue saturates the combination whatever the others give.
    LevoyIsovalueClassifier opaque({{10.f, 1.f, 1.f}, {10.f, 0.3f, 1.f}});
    EXPECT_FLOAT_EQ(opaque(10.f, 0.f), 1.f);
    // And the combined bound does the same.
    EXPECT_FLOAT_EQ(two.max_alpha(0.f, 20.f), 0.75f);
}

TEST(FailureRegions, BoundaryAtZeroGradientIsTransparentEvenAtFullAlpha) {
    LevoyBoundaryClassifier c({{0.f, 1.f}, {100.f, 1.f}}, 1e-6f);
    EXPECT_EQ(c(50.f, 0.f), 0.f);
    EXPECT_EQ(c(50.f, -0.5f), 0.f);
    EXPECT_EQ(c(50.f, std::nanf("")), 0.f);
    EXPECT_EQ(c(50.f, 1e-3f), 1.f);  // any gradient against a tiny h clamps to 1
}

TEST(FailureRegions, Tf2dTriangleApexAtZeroGradientIsTransparent) {
    Tf2dWidget w;
    w.shape = Tf2dWidget::Shape::triangle;
    w.value = 100.f;
    w.half_width = 50.f;
    TransferFunction2D tf({w});
    EXPECT_EQ(tf(100.f, 0.f), 0.f);
    EXPECT_EQ(tf(100.f, 0.01f), 1.f);
}
