// The relevance map's filters (seed 000 §V) against hand-convolved and hand-interpolated maps.
#include <gtest/gtest.h>

#include <cstdio>

#include "voxray/integrator/relevance.h"

using namespace voxray;

TEST(RelevanceMap, GaussianTapsAreNormalisedExponentials) {
    // sigma 0.5: radius ceil(1.5) = 2, weights exp(-2k^2) / (1 + 2e^-2 + 2e^-8).
    const std::vector<float> w = gaussian_taps(0.5f);
    ASSERT_EQ(w.size(), 5u);
    const double hand[5] = {0.000263865083, 0.106450771974, 0.786570725887, 0.106450771974, 0.000263865083};
    for (int k = 0; k < 5; ++k) {
        std::printf("tap %+d: %.9f (hand %.9f)\n", k - 2, w[size_t(k)], hand[k]);
        EXPECT_NEAR(w[size_t(k)], hand[k], 1e-7);
    }
    EXPECT_EQ(gaussian_taps(1.f).size(), 7u);  // radius 3
}

TEST(RelevanceAdaptive, GaussianFilteredMapMatchesHandConvolution) {
    // A 4x1 map [0, 4, 0, 0], sigma 0.5, clamp-to-edge. Rows: x=0 gets 4 w1 (taps at -2, -1
    // clamp to x=0, value 0), x=1 4 w0, x=2 4 w1, x=3 4 w2; the one-row column pass keeps it.
    RelevanceMap m;
    m.width = 4;
    m.height = 1;
    m.sums = {0.f, 4.f, 0.f, 0.f};
    const RelevanceMap b = gaussian_blur(m, 0.5f);
    const double hand[4] = {0.425803087894, 3.146282903549, 0.425803087894, 0.001055460331};
    for (int x = 0; x < 4; ++x) {
        std::printf("blurred[%d] = %.9f (hand %.9f)\n", x, b.at(x, 0), hand[x]);
        EXPECT_NEAR(b.at(x, 0), hand[x], 1e-6);
    }
    // A 2-D impulse on a 5x5 map gives the outer product of the taps (separable blur).
    RelevanceMap imp;
    imp.width = imp.height = 5;
    imp.sums.assign(25, 0.f);
    imp.sums[12] = 1.f;
    const RelevanceMap bi = gaussian_blur(imp, 0.5f);
    EXPECT_NEAR(bi.at(2, 2), 0.786570725887 * 0.786570725887, 1e-6);
    EXPECT_NEAR(bi.at(3, 2), 0.786570725887 * 0.106450771974, 1e-6);
    EXPECT_NEAR(bi.at(3, 3), 0.106450771974 * 0.106450771974, 1e-6);
    double total = 0.0;
    for (float v : bi.sums) total += v;
    EXPECT_NEAR(total, 1.0, 1e-6) << "the blur keeps the relevance total away from the edges";
    // A constant map stays constant (also at the edges: clamp-to-edge).
    RelevanceMap c;
    c.width = 3;
    c.height = 4;
    c.sums.assign(12, 7.f);
    for (float v : gaussian_blur(c, 1.3f).sums) EXPECT_NEAR(v, 7.f, 1e-5);
}

TEST(RelevanceAdaptive, LowerResolutionMapUpsamplesBilinearly) {
    // Map pixel centres at i + 0.5; between them bilinear, outside them clamped.
    RelevanceMap m;
    m.width = m.height = 2;
    m.sums = {0.f, 1.f, 2.f, 3.f};  // (0,0)=0 (1,0)=1 (0,1)=2 (1,1)=3
    EXPECT_FLOAT_EQ(m.bilinear(0.5f, 0.5f), 0.f);
    EXPECT_FLOAT_EQ(m.bilinear(1.5f, 1.5f), 3.f);
    EXPECT_FLOAT_EQ(m.bilinear(1.f, 1.f), 1.5f);     // the mean of all four
    EXPECT_FLOAT_EQ(m.bilinear(1.f, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(m.bilinear(0.5f, 1.25f), 1.5f);  // 3/4 of the way from 0 to 2
    EXPECT_FLOAT_EQ(m.bilinear(0.f, 0.f), 0.f);      // clamped
    EXPECT_FLOAT_EQ(m.bilinear(2.f, 2.f), 3.f);
    EXPECT_EQ(relevance_map_size(8, 2), 4);
    EXPECT_EQ(relevance_map_size(9, 2), 5);
    EXPECT_EQ(relevance_map_size(9, 4), 3);
}
