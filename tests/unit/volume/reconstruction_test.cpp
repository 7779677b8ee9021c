// Each reconstruction filter is exact where it must be (voxel centres, constants, linear ramps).
#include <gtest/gtest.h>

#include <random>

#include "sampling_test_util.h"
#include "voxray/volume/bspline_prefilter.h"

using namespace voxray;
using namespace voxray::test;

namespace {

float noise_at(int i, int j, int k) {
    // Deterministic pseudo-random voxel values in [0, 1).
    uint32_t h = uint32_t(i) * 73856093u ^ uint32_t(j) * 19349663u ^ uint32_t(k) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xffffu) / 65536.f;
}

const Reconstruction k_all[] = {Reconstruction::nearest, Reconstruction::trilinear, Reconstruction::tricubic_bspline,
                                Reconstruction::catmull_rom};

}  // namespace

TEST(Reconstruction, InterpolatingFiltersReturnTheVoxelAtItsCentre) {
    const Volume v = field_volume({7, 6, 5}, noise_at);
    for (auto [r, prefilter] : {std::pair{Reconstruction::nearest, false}, std::pair{Reconstruction::trilinear, false},
                                std::pair{Reconstruction::catmull_rom, false},
                                std::pair{Reconstruction::tricubic_bspline, true}}) {
        PreparedSampler s(v, desc(r, GradientEstimator::central, prefilter));
        for (int k = 0; k < 5; ++k)
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 7; ++i)
                    // Prefiltered coefficients are f32 from a double recursion: a few ulps.
                    EXPECT_NEAR(s.sampler.value(Vec3f(i, j, k)), noise_at(i, j, k), prefilter ? 2e-6f : 0.f)
                        << name_of(r) << " at " << i << "," << j << "," << k;
    }
}

TEST(Reconstruction, NearestPicksTheClosestVoxel) {
    const Volume v = field_volume({4, 4, 4}, noise_at);
    Sampler<float> s(v, desc(Reconstruction::nearest));
    EXPECT_EQ(s.value(Vec3f(1.4f, 2.6f, 0.2f)), noise_at(1, 3, 0));
    EXPECT_EQ(s.value(Vec3f(-5.f, 9.f, 2.51f)), noise_at(0, 3, 3));  // clamped to the faces
}

TEST(Reconstruction, ApproximatingBSplineWeightsTheCentreOneSixthFourSixthsOneSixth) {
    const Volume v = field_volume({6, 6, 6}, noise_at);
    Sampler<float> s(v, desc(Reconstruction::tricubic_bspline));
    const float w[3] = {1.f / 6.f, 4.f / 6.f, 1.f / 6.f};
    int differs = 0;
    for (int k = 1; k < 5; ++k)
        for (int j = 1; j < 5; ++j)
            for (int i = 1; i < 5; ++i) {
                double expected = 0.0;
                for (int c = 0; c < 3; ++c)
                    for (int b = 0; b < 3; ++b)
                        for (int a = 0; a < 3; ++a)
                            expected += double(w[a] * w[b] * w[c]) * noise_at(i + a - 1, j + b - 1, k + c - 1);
                const float got = s.value(Vec3f(i, j, k));
                EXPECT_NEAR(got, expected, 1e-6);
                differs += std::abs(got - noise_at(i, j, k)) > 1e-3f;
            }
    EXPECT_GT(differs, 50) << "the approximating B-spline must not interpolate noisy data";
}

TEST(Reconstruction, EveryFilterReproducesConstants) {
    const Volume v = field_volume({6, 5, 4}, [](int, int, int) { return 3.25f; });
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (Reconstruction r : k_all)
        for (bool prefilter : {false, true}) {
            if (prefilter && r != Reconstruction::tricubic_bspline) continue;
            PreparedSampler s(v, desc(r, GradientEstimator::central, prefilter));
            for (int n = 0; n < 200; ++n) {
                const Vec3f p(u(rng) * 5.f, u(rng) * 4.f, u(rng) * 3.f);
                EXPECT_NEAR(s.sampler.value(p), 3.25f, 2e-6f) << name_of(r);
            }
        }
}

TEST(Reconstruction, AllButNearestReproduceLinearRampsInTheInterior) {
    auto ramp = [](int i, int j, int k) { return 0.5f * i - 0.25f * j + 0.75f * k + 2.f; };
    // The mirror boundary folds a ramp into a tent, and the prefilter's recursion carries that
    // kink inwards as 0.268^distance: keep the points 8 voxels from the faces.
    const Volume v = field_volume({32, 32, 32}, ramp);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(8.f, 23.f);
    for (Reconstruction r : {Reconstruction::trilinear, Reconstruction::tricubic_bspline, Reconstruction::catmull_rom})
        for (bool prefilter : {false, true}) {
            if (prefilter && r != Reconstruction::tricubic_bspline) continue;
            PreparedSampler s(v, desc(r, GradientEstimator::central, prefilter));
            for (int n = 0; n < 200; ++n) {
                const Vec3f p(u(rng), u(rng), u(rng));
                const float expected = 0.5f * p.x - 0.25f * p.y + 0.75f * p.z + 2.f;
                EXPECT_NEAR(s.sampler.value(p), expected, prefilter ? 1e-3f : 2e-5f) << name_of(r);
            }
        }
}

TEST(BSplinePrefilter, CoefficientsReproduceTheSamplesUnderTheKernel) {
    // 1-D check of the recursion: sum of (1/6, 4/6, 1/6) * c with mirror ends gives the input.
    std::vector<float> s{1.f, 4.f, -2.f, 0.5f, 3.f, 3.f, -1.f, 0.f, 2.f};
    std::vector<float> c = s;
    bspline_prefilter_line(c.data(), int(c.size()), 1);
    const int n = int(c.size());
    for (int i = 0; i < n; ++i) {
        const float left = c[size_t(mirror_index(i - 1, n))], right = c[size_t(mirror_index(i + 1, n))];
        EXPECT_NEAR((left + 4.f * c[size_t(i)] + right) / 6.f, s[size_t(i)], 1e-5f) << i;
    }
}
