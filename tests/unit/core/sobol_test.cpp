// The path tracer's stratified numbers (core/sobol.h): every prefix of 2^m samples of a pixel's
// dimension pair is a (0,m,2)-net -- each elementary box of area 2^-m holds exactly one point --
// whatever the scramble; 1-D dimensions stratify [0, 1) in 2^m equal cells; dimension pairs are
// uncorrelated; and one sample index over many pixels is uniform (the scramble randomises).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "voxray/core/sobol.h"

using namespace voxray;

TEST(Sobol, SecondDimensionTablesMatchTheGeneratorMatrix) {
    auto reference = [](uint32_t index) {
        uint32_t v = 1u << 31, r = 0;
        for (; index; index >>= 1, v ^= v >> 1)
            if (index & 1u) r ^= v;
        return r;
    };
    Rng rng(3, 0, 0);
    for (int i = 0; i < 10000; ++i) {
        const uint32_t index = uint32_t(rng.next_u64());
        ASSERT_EQ(sobol_dimension1(index), reference(index)) << index;
    }
    for (uint32_t index = 0; index < 1024; ++index) ASSERT_EQ(sobol_dimension1(index), reference(index));
}

TEST(Sobol, EveryPowerOfTwoPrefixIsANet) {
    for (uint64_t seed : {1ull, 77ull, 123456789ull})
        for (uint32_t pair : {0u, 1u, 5u, 11u})
            for (int m = 1; m <= 10; ++m) {
                const uint32_t n = 1u << m;
                // For each split of m bits into a columns and m - a rows, every box once.
                for (int a = 0; a <= m; ++a) {
                    std::vector<int> count(n, 0);
                    for (uint32_t i = 0; i < n; ++i) {
                        const Vec2f p = sobol_2d(seed, i, pair);
                        const uint32_t cx = uint32_t(p.x * float(1u << a)), cy = uint32_t(p.y * float(1u << (m - a)));
                        ++count[size_t(cy) * (size_t(1) << a) + cx];
                    }
                    for (uint32_t b = 0; b < n; ++b)
                        ASSERT_EQ(count[b], 1) << "seed " << seed << " pair " << pair << " m " << m << " split " << a << " box " << b;
                }
            }
}

TEST(Sobol, OneDimensionalPrefixesStratify) {
    for (uint32_t dim : {0u, 3u, 19u})
        for (int m = 1; m <= 12; ++m) {
            const uint32_t n = 1u << m;
            std::vector<int> count(n, 0);
            for (uint32_t i = 0; i < n; ++i) ++count[size_t(sobol_1d(42, i, dim) * float(n))];
            for (uint32_t b = 0; b < n; ++b) ASSERT_EQ(count[b], 1) << "dim " << dim << " m " << m;
        }
}

TEST(Sobol, DimensionsAreUncorrelatedAndPixelsRandomised) {
    // Correlation of two dimensions of one pixel over 4096 samples: |r| within 4 / sqrt(n).
    const int n = 4096;
    double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < n; ++i) {
        const double x = sobol_2d(9, uint32_t(i), 1).x, y = sobol_2d(9, uint32_t(i), 2).y;
        sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
    }
    const double r = (sxy / n - sx / n * sy / n) / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
    EXPECT_LT(std::abs(r), 4.0 / std::sqrt(double(n))) << r;
    // Sample 0 of 16,000 pixels: 16 x 16 cells of the square hold 62.5 each; chi-square with 255
    // degrees of freedom below its 0.999 quantile (330).
    const int pixels = 16000;
    std::vector<int> cells(256, 0);
    for (int p = 0; p < pixels; ++p) {
        const Rng rng(1, uint64_t(p), 0);
        const Vec2f v = sobol_2d(rng.pixel_key(), 0, 0);
        ++cells[size_t(int(v.y * 16.f) * 16 + int(v.x * 16.f))];
    }
    double chi2 = 0.0;
    for (int c : cells) chi2 += (c - pixels / 256.0) * (c - pixels / 256.0) / (pixels / 256.0);
    EXPECT_LT(chi2, 330.0);
}
