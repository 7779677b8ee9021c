// Distribution1D/2D against their weights: sampled histograms within k sigma of the expected
// counts (sigma = sqrt(N p (1 - p)) per cell, k = 5 so that a dozen cells stay clear of chance
// at the fixed seed), densities that integrate to one, exact CDF inversion at cell edges, zero
// cells never drawn, and the uniform fallback of all-zero weights.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lights_test_util.h"
#include "voxray/core/distribution.h"
#include "voxray/core/error.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

// Max |count - N p| / sigma over the cells; zero-probability cells must stay empty.
double max_deviation_sigmas(const std::vector<double>& counts, const std::vector<double>& p, double n) {
    double worst = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
        if (p[i] == 0.0) {
            EXPECT_EQ(counts[i], 0.0) << "cell " << i << " has probability 0";
            continue;
        }
        const double sigma = std::sqrt(n * p[i] * (1.0 - p[i]));
        worst = std::max(worst, std::abs(counts[i] - n * p[i]) / sigma);
    }
    return worst;
}

const std::vector<float> kWeights = {0.f, 1.f, 3.f, 0.f, 0.5f, 2.f, 0.f, 0.25f, 0.f, 0.f};

}  // namespace

TEST(Distribution1D, ContinuousHistogramMatchesWeights) {
    const Distribution1D d(kWeights);
    const int n = int(kWeights.size()), N = 200000;
    double total = 0.0;
    for (float w : kWeights) total += w;
    EXPECT_NEAR(d.integral(), total / n, 1e-7);
    std::vector<double> p(kWeights.size()), counts(kWeights.size(), 0.0);
    for (size_t i = 0; i < p.size(); ++i) p[i] = kWeights[i] / total;
    Rng rng(11, 0, 0);
    for (int s = 0; s < N; ++s) {
        const auto c = d.sample_continuous(rng.uniform());
        ASSERT_GE(c.x, 0.f);
        ASSERT_LT(c.x, 1.f);
        ASSERT_EQ(c.index, std::min(int(c.x * n), n - 1));
        ASSERT_GT(kWeights[size_t(c.index)], 0.f) << "drew a zero-weight cell";
        ASSERT_FLOAT_EQ(c.pdf, d.pdf(c.x));
        counts[size_t(c.index)] += 1;
    }
    const double dev = max_deviation_sigmas(counts, p, N);
    figure("Distribution1D continuous histogram, max deviation (sigma)", dev, 0, 5);
    EXPECT_LT(dev, 5.0);
}

TEST(Distribution1D, DiscreteHistogramAndRemappedUniform) {
    const Distribution1D d(kWeights);
    const int N = 200000, bins = 10;
    double total = 0.0;
    for (float w : kWeights) total += w;
    std::vector<double> p(kWeights.size()), counts(kWeights.size(), 0.0), remap(bins, 0.0);
    for (size_t i = 0; i < p.size(); ++i) {
        p[i] = kWeights[i] / total;
        EXPECT_NEAR(d.pmf(int(i)), p[i], 1e-7);
    }
    Rng rng(12, 0, 0);
    double in_cell = 0;
    for (int s = 0; s < N; ++s) {
        const auto c = d.sample_discrete(rng.uniform());
        ASSERT_FLOAT_EQ(c.pmf, d.pmf(c.index));
        ASSERT_GE(c.u_remapped, 0.f);
        ASSERT_LT(c.u_remapped, 1.f);
        counts[size_t(c.index)] += 1;
        if (c.index == 2) {  // the remapped u of one cell is uniform again
            remap[size_t(std::min(int(c.u_remapped * bins), bins - 1))] += 1;
            in_cell += 1;
        }
    }
    const double dev = max_deviation_sigmas(counts, p, N);
    const double dev_u = max_deviation_sigmas(remap, std::vector<double>(bins, 1.0 / bins), in_cell);
    figure("Distribution1D discrete histogram, max deviation (sigma)", dev, 0, 5);
    figure("Distribution1D remapped u histogram, max deviation (sigma)", dev_u, 0, 5);
    EXPECT_LT(dev, 5.0);
    EXPECT_LT(dev_u, 5.0);
}

TEST(Distribution1D, DensityIntegratesToOne) {
    const Distribution1D d(kWeights);
    const int n = d.size(), sub = 7;
    double integral = 0.0, pmf_sum = 0.0;
    for (int i = 0; i < n * sub; ++i) integral += d.pdf((i + 0.5f) / float(n * sub)) / double(n * sub);
    for (int i = 0; i < n; ++i) pmf_sum += d.pmf(i);
    EXPECT_NEAR(integral, 1.0, 1e-6);
    EXPECT_NEAR(pmf_sum, 1.0, 1e-6);
    EXPECT_EQ(d.pmf(-1), 0.f);
    EXPECT_EQ(d.pmf(n), 0.f);
}

TEST(Distribution1D, InvertsTheCdfAtCellEdges) {
    // u at the CDF value of a cell's left edge lands exactly on that edge (x = i / n); a little
    // below it, at the right end of the previous non-zero cell. Zero cells are stepped over.
    const Distribution1D d(kWeights);
    const int n = d.size();
    double total = 0.0;
    for (float w : kWeights) total += w;
    double cdf = 0.0;
    int previous_bright = -1;
    for (int i = 0; i < n; ++i) {
        if (kWeights[size_t(i)] > 0.f) {
            const auto at = d.sample_continuous(float(cdf / total));
            EXPECT_EQ(at.index, i) << "u = cdf(" << i << ")";
            EXPECT_NEAR(at.x, float(i) / n, 1e-6) << "cell " << i;
            if (previous_bright >= 0) {
                const auto below = d.sample_continuous(std::nextafter(float(cdf / total), 0.f));
                EXPECT_EQ(below.index, previous_bright);
                EXPECT_NEAR(below.x, float(previous_bright + 1) / n, 1e-5);
            }
            previous_bright = i;
        }
        cdf += kWeights[size_t(i)];
    }
    // Monotone in u, and u -> 1 stays below 1 in the last bright cell.
    float last = -1.f;
    for (int k = 0; k <= 1000; ++k) {
        const float u = std::min(k / 1000.f, 0x1.fffffep-1f);
        const auto s = d.sample_continuous(u);
        EXPECT_GE(s.x, last);
        last = s.x;
    }
    EXPECT_EQ(d.sample_continuous(0x1.fffffep-1f).index, 7);
    EXPECT_EQ(d.sample_continuous(0.f).index, 1);
}

TEST(Distribution1D, AllZeroWeightsFallBackToUniform) {
    const std::vector<float> zeros(4, 0.f);
    const Distribution1D d(zeros);
    EXPECT_TRUE(d.is_zero());
    EXPECT_EQ(d.integral(), 0.f);
    EXPECT_EQ(d.pmf(2), 0.25f);
    EXPECT_EQ(d.pdf(0.3f), 1.f);
    for (float u : {0.f, 0.1f, 0.37f, 0.5f, 0.99f}) {
        const auto s = d.sample_continuous(u);
        EXPECT_NEAR(s.x, u, 1e-6);
        EXPECT_EQ(s.pdf, 1.f);
        EXPECT_EQ(d.sample_discrete(u).index, std::min(int(u * 4), 3));
    }
}

TEST(Distribution1D, RejectsBadWeights) {
    EXPECT_THROW(Distribution1D(std::vector<float>{1.f, -0.5f}), Error);
    EXPECT_THROW(Distribution1D(std::vector<float>{1.f, std::nanf("")}), Error);
    EXPECT_THROW(Distribution1D(std::vector<float>{kInfinity}), Error);
    EXPECT_THROW(Distribution1D(std::vector<float>{}), Error);
}

TEST(Distribution2D, HistogramMatchesWeights) {
    // 8 x 4 with a black row and black cells: the marginal skips row 2, conditionals their zeros.
    const int w = 8, h = 4, N = 300000;
    std::vector<float> weights(size_t(w * h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) weights[size_t(y * w + x)] = y == 2 || (x + y) % 3 == 0 ? 0.f : float(1 + x * (y + 1));
    const Distribution2D d(weights, w, h);
    double total = 0.0;
    for (float v : weights) total += v;
    std::vector<double> p(weights.size()), counts(weights.size(), 0.0);
    for (size_t i = 0; i < p.size(); ++i) p[i] = weights[i] / total;
    Rng rng(13, 0, 0);
    for (int s = 0; s < N; ++s) {
        const auto smp = d.sample(next2(rng));
        ASSERT_EQ(smp.ix, std::min(int(smp.p.x * w), w - 1));
        ASSERT_EQ(smp.iy, std::min(int(smp.p.y * h), h - 1));
        ASSERT_FLOAT_EQ(smp.pdf, d.pdf(smp.p));
        ASSERT_NEAR(smp.pdf, p[size_t(smp.iy * w + smp.ix)] * w * h, 1e-4 * smp.pdf);
        counts[size_t(smp.iy * w + smp.ix)] += 1;
    }
    const double dev = max_deviation_sigmas(counts, p, N);
    figure("Distribution2D histogram (8x4), max deviation (sigma)", dev, 0, 5);
    EXPECT_LT(dev, 5.0);
}

TEST(Distribution2D, DensityIntegratesToOneAndZeroFallsBack) {
    const int w = 6, h = 3;
    std::vector<float> weights(size_t(w * h));
    for (int i = 0; i < w * h; ++i) weights[size_t(i)] = float((i * 7) % 5);
    const Distribution2D d(weights, w, h);
    double integral = 0.0;
    const int sub = 5;
    for (int y = 0; y < h * sub; ++y)
        for (int x = 0; x < w * sub; ++x)
            integral += d.pdf(Vec2f((x + 0.5f) / (w * sub), (y + 0.5f) / (h * sub))) / (w * h * sub * sub);
    EXPECT_NEAR(integral, 1.0, 1e-6);

    const Distribution2D zero(std::vector<float>(size_t(w * h), 0.f), w, h);
    EXPECT_EQ(zero.integral(), 0.f);
    EXPECT_EQ(zero.pdf(Vec2f(0.4f, 0.7f)), 1.f);
    const auto s = zero.sample(Vec2f(0.25f, 0.75f));
    EXPECT_NEAR(s.p.x, 0.25f, 1e-6);
    EXPECT_NEAR(s.p.y, 0.75f, 1e-6);
    EXPECT_THROW(Distribution2D(std::vector<float>(5, 1.f), 2, 3), Error);
}
