// Property test: max_alpha(lo, hi) never under-estimates alpha at any value in [lo, hi] with any
// gradient magnitude, for every classifier in the closed set. Empty-space skipping trusts it:
// an under-estimate drops visible material. A failure prints the seed and case to re-run.
#include <gtest/gtest.h>

#include <vector>

#include "voxray/classify/opacity_classifier.h"
#include "voxray/core/rng.h"

using namespace voxray;

namespace {

std::vector<std::pair<const char*, OpacityClassifier>> catalogue() {
    std::vector<std::pair<const char*, OpacityClassifier>> out;
    out.emplace_back("linear", OpacityClassifier(LinearOpacity({{10.f, 0.f, 0.3f}, {40.f, 0.9f, 0.f}, {90.f, 0.2f, 0.f}})));
    LevoyIsovalueClassifier iso({{30.f, 0.9f, 1.5f}, {60.f, 0.5f, 3.f}, {61.f, 0.7f, 0.5f}});
    iso.set_gradient_max(7.f);
    out.emplace_back("levoy-isovalue", OpacityClassifier(iso));
    out.emplace_back("levoy-boundary", OpacityClassifier(LevoyBoundaryClassifier({{20.f, 0.1f}, {50.f, 0.8f}, {80.f, 0.3f}}, 0.3f)));
    out.emplace_back("tf1d", OpacityClassifier(TransferFunction1D({{5.f, 0.f}, {25.f, 0.6f}, {25.f, 1.f}, {70.f, 0.1f}})));
    out.emplace_back("tf1d clamp", OpacityClassifier(TransferFunction1D({{20.f, 0.3f}, {60.f, 0.7f}},
                                                                        TransferFunction1D::Outside::clamp)));
    Tf2dWidget box;
    box.value_lo = 30.f;
    box.value_hi = 50.f;
    box.g_lo = 0.2f;
    box.g_hi = 0.8f;
    box.alpha = 0.6f;
    box.soft = 0.4f;
    Tf2dWidget tri;
    tri.shape = Tf2dWidget::Shape::triangle;
    tri.value = 70.f;
    tri.half_width = 15.f;
    tri.g_hi = 0.7f;
    tri.alpha = 0.9f;
    out.emplace_back("tf2d", OpacityClassifier(TransferFunction2D({box, tri})));
    return out;
}

}  // namespace

TEST(ClassifierBounds, MaxAlphaNeverBelowAnyAlphaInTheRange) {
    const uint64_t seed = 17;
    for (auto& [name, c] : catalogue()) {
        Rng rng(seed, 0, 0);
        for (int range = 0; range < 400; ++range) {
            const float a = -10.f + 110.f * rng.uniform(), b = -10.f + 110.f * rng.uniform();
            const float lo = std::min(a, b), hi = range % 8 == 0 ? lo : std::max(a, b);
            const float bound = c.max_alpha(lo, hi);
            for (int s = 0; s < 200; ++s) {
                // Hit the ends and the isovalues exactly now and then; gradients beyond 1 too.
                float f = s == 0 ? lo : s == 1 ? hi : lo + (hi - lo) * rng.uniform();
                const float g = s % 5 == 0 ? 0.f : s % 7 == 0 ? 1.5f * rng.uniform() + 1.f : rng.uniform();
                const float alpha = c(f, g);
                ASSERT_GE(alpha, 0.f) << name;
                ASSERT_LE(alpha, 1.f) << name;
                ASSERT_LE(alpha, bound) << name << ": seed " << seed << " range " << range << " [" << lo << ", " << hi
                                        << "] f " << f << " g " << g;
            }
        }
    }
}

TEST(ClassifierBounds, IsovalueBoundTouchesTheShellExactly) {
    // On the shell's outer edge the bound is 0 (skippable); one voxel of value inside it is not.
    LevoyIsovalueClassifier c({{100.f, 1.f, 2.f}});
    c.set_gradient_max(5.f);  // reach r G = 10
    EXPECT_EQ(c.max_alpha(110.f, 200.f), 0.f);
    EXPECT_EQ(c.max_alpha(0.f, 90.f), 0.f);
    EXPECT_GE(c.max_alpha(109.f, 200.f), c(109.f, 1.f));
    EXPECT_GT(c.max_alpha(109.f, 200.f), 0.f);
    EXPECT_EQ(c.max_alpha(95.f, 105.f), 1.f);
    LevoyIsovalueClassifier flat({{100.f, 0.4f, 2.f}});  // no gradient maximum: only f_v itself
    EXPECT_FLOAT_EQ(flat.max_alpha(100.f, 100.f), 0.4f);
    EXPECT_EQ(flat.max_alpha(100.5f, 101.f), 0.f);
}
