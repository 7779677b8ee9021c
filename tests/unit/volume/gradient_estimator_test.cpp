// Each gradient estimator is exact for a linear field; Sobel is symmetric and normalised; the
// filter derivative is the derivative of value(); the cache equals the on-the-fly estimate.
#include <gtest/gtest.h>

#include <random>

#include "sampling_test_util.h"

using namespace voxray;
using namespace voxray::test;

namespace {

const Vec3f k_slope(0.5f, -0.25f, 0.75f);
float ramp(int i, int j, int k) { return k_slope.x * i + k_slope.y * j + k_slope.z * k + 2.f; }

float wave(int i, int j, int k) { return std::sin(0.4f * i) * std::cos(0.3f * j) + 0.2f * std::sin(0.5f * k + 0.1f * i); }

const GradientEstimator k_voxel_estimators[] = {GradientEstimator::central, GradientEstimator::intermediate,
                                                GradientEstimator::sobel};
const Reconstruction k_all[] = {Reconstruction::nearest, Reconstruction::trilinear, Reconstruction::tricubic_bspline,
                                Reconstruction::catmull_rom};

void expect_near(const Vec3f& a, const Vec3f& b, float tol, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace

TEST(GradientEstimator, VoxelEstimatorsAreExactForALinearFieldInTheInterior) {
    const Volume v = field_volume({9, 9, 9}, ramp);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(1.f, 7.f);
    for (GradientEstimator g : k_voxel_estimators)
        for (bool cache : {false, true}) {
            PreparedSampler s(v, desc(Reconstruction::trilinear, g, false, cache));
            for (int n = 0; n < 100; ++n)
                expect_near(s.sampler.gradient(Vec3f(u(rng), u(rng), u(rng))), k_slope, 1e-5f, name_of(g));
        }
}

TEST(GradientEstimator, FilterDerivativeIsExactForALinearFieldInTheInterior) {
    const Volume v = field_volume({10, 10, 10}, ramp);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(2.f, 7.f);
    for (Reconstruction r : {Reconstruction::trilinear, Reconstruction::tricubic_bspline, Reconstruction::catmull_rom}) {
        PreparedSampler s(v, desc(r, GradientEstimator::filter_derivative));
        for (int n = 0; n < 100; ++n)
            expect_near(s.sampler.gradient(Vec3f(u(rng), u(rng), u(rng))), k_slope, 1e-5f, name_of(r));
    }
    Sampler<float> nearest(v, desc(Reconstruction::nearest, GradientEstimator::filter_derivative));
    EXPECT_EQ(nearest.gradient(Vec3f(4.3f, 5.1f, 3.7f)), Vec3f(0.f));  // piecewise constant
}

TEST(GradientEstimator, SobelKernelIsSymmetricAndNormalised) {
    // A unit impulse at the centre: the Sobel gradient at voxel (c+a, c+b, c+d) reads the
    // kernel entry mirrored; symmetric under y/z swaps and sign flips across the axis.
    const int c = 3;
    const Volume v = field_volume({7, 7, 7}, [&](int i, int j, int k) { return float(i == c && j == c && k == c); });
    Sampler<float> s(v, desc(Reconstruction::trilinear, GradientEstimator::sobel));
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
            // x derivative at voxels on either side of the impulse along x.
            const float plus = s.sobel_gradient(c - 1, c + a, c + b).x, minus = s.sobel_gradient(c + 1, c + a, c + b).x;
            EXPECT_FLOAT_EQ(plus, -minus);
            EXPECT_FLOAT_EQ(plus, s.sobel_gradient(c - 1, c + b, c + a).x);  // y <-> z
            EXPECT_FLOAT_EQ(plus, s.sobel_gradient(c - 1, c - a, c - b).x);  // mirror across
            const int taxi = std::abs(a) + std::abs(b);
            EXPECT_FLOAT_EQ(plus, (taxi == 0 ? 6.f : taxi == 1 ? 3.f : 2.f) / 52.f);
            // Same kernel along z (the seed prints the z kernel).
            EXPECT_FLOAT_EQ(s.sobel_gradient(c + a, c + b, c - 1).z, plus);
        }
    // Normalised: a ramp of slope 1 gives exactly 1.
    const Volume r = field_volume({5, 5, 5}, [](int i, int, int) { return float(i); });
    EXPECT_FLOAT_EQ(Sampler<float>(r, desc(Reconstruction::trilinear, GradientEstimator::sobel)).sobel_gradient(2, 2, 2).x, 1.f);
}

TEST(GradientEstimator, IntermediateIsForwardAndOneSidedAtTheLastVoxel) {
    const Volume v = field_volume({4, 1, 1}, [](int i, int, int) { return float(i * i); });
    Sampler<float> s(v, desc(Reconstruction::trilinear, GradientEstimator::intermediate));
    EXPECT_EQ(s.intermediate_gradient(0, 0, 0).x, 1.f);
    EXPECT_EQ(s.intermediate_gradient(2, 0, 0).x, 5.f);
    EXPECT_EQ(s.intermediate_gradient(3, 0, 0).x, 5.f);
}

TEST(GradientEstimator, FilterDerivativeMatchesFiniteDifferencesOfValue) {
    const Volume v = field_volume({12, 12, 12}, wave);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(2.f, 9.f);
    const float h = 1e-2f;
    for (Reconstruction r : {Reconstruction::trilinear, Reconstruction::tricubic_bspline, Reconstruction::catmull_rom})
        for (bool prefilter : {false, true}) {
            if (prefilter && r != Reconstruction::tricubic_bspline) continue;
            PreparedSampler s(v, desc(r, GradientEstimator::filter_derivative, prefilter));
            for (int n = 0; n < 100; ++n) {
                Vec3f p(u(rng), u(rng), u(rng));
                // Trilinear's derivative jumps at cell faces: keep the stencil inside one cell.
                if (r == Reconstruction::trilinear) p = glm::floor(p) + glm::clamp(glm::fract(p), 0.1f, 0.9f);
                Vec3f fd;
                for (int a = 0; a < 3; ++a) {
                    Vec3f e(0.f);
                    e[a] = h;
                    fd[a] = (s.sampler.value(p + e) - s.sampler.value(p - e)) / (2.f * h);
                }
                expect_near(s.sampler.gradient(p), fd, 2e-3f, name_of(r));
            }
        }
}

TEST(GradientEstimator, CacheEqualsOnTheFly) {
    const Volume v = field_volume({9, 8, 7}, wave);
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-0.5f, 8.5f);  // faces and beyond included
    for (GradientEstimator g : k_voxel_estimators) {
        Sampler<float> fly(v, desc(Reconstruction::trilinear, g));
        PreparedSampler cached(v, desc(Reconstruction::trilinear, g, false, true));
        ASSERT_TRUE(cached.data && !cached.data->gradients.empty());
        for (int n = 0; n < 500; ++n) {
            const Vec3f p(u(rng), u(rng), u(rng));
            expect_near(cached.sampler.gradient(p), fly.gradient(p), 1e-6f, name_of(g));
        }
    }
}

TEST(GradientEstimator, NothingIsPreparedForOnTheFlyChoices) {
    const Volume v = field_volume({4, 4, 4}, wave);
    for (Reconstruction r : k_all) EXPECT_EQ(prepare_sampling(v, desc(r)), nullptr) << name_of(r);
    EXPECT_EQ(prepare_sampling(v, desc(Reconstruction::trilinear, GradientEstimator::sobel)), nullptr);
}

TEST(GradientEstimator, SobelSeedKernelAsPrintedVersusAsUsed) {
    // Seed 003 §4.1.3 prints the z kernel's cross-axis weights per x slice as
    // {2,3,2}, {3,6,3}, {2,3,3}: the last slice breaks the mirror symmetry of the first and
    // sums to 27 instead of 26 (DESIGN "known slips"). We implement the symmetric reading.
    const float printed[3][3] = {{2, 3, 2}, {3, 6, 3}, {2, 3, 3}};
    const float used[3][3] = {{2, 3, 2}, {3, 6, 3}, {2, 3, 2}};
    float printed_asymmetry = 0.f, used_asymmetry = 0.f, used_sum = 0.f;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            printed_asymmetry += std::abs(printed[a][b] - printed[2 - a][2 - b]);
            used_asymmetry += std::abs(used[a][b] - used[2 - a][2 - b]);
            used_sum += used[a][b];
        }
    EXPECT_GT(printed_asymmetry, 0.f);
    EXPECT_EQ(used_asymmetry, 0.f);
    // As used, the x slices' weights in the sampler are the same as `used`: the impulse
    // response of sobel_gradient(...).z across (x, y) is proportional to it.
    const int c = 2;
    const Volume v = field_volume({5, 5, 5}, [&](int i, int j, int k) { return float(i == c && j == c && k == c); });
    Sampler<float> s(v, desc(Reconstruction::trilinear, GradientEstimator::sobel));
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            EXPECT_FLOAT_EQ(s.sobel_gradient(c + a - 1, c + b - 1, c - 1).z, used[a][b] / (2.f * used_sum));
}
