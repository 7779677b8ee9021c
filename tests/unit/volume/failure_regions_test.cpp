// Where the filters and estimators fail, pinned down (DESIGN "Accuracy is measured").
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sampling_test_util.h"

using namespace voxray;
using namespace voxray::test;

namespace {

// Mean angle (degrees) between the estimated and the true gradient of a noisy ramp.
double mean_angle_on_noisy_ramp(GradientEstimator g) {
    const Vec3f slope(1.f, 0.6f, -0.3f);
    std::mt19937 noise_rng(21);
    std::normal_distribution<float> noise(0.f, 0.3f);
    const Volume v = field_volume({24, 24, 24}, [&](int i, int j, int k) {
        return slope.x * i + slope.y * j + slope.z * k + noise(noise_rng);
    });
    Sampler<float> s(v, desc(Reconstruction::trilinear, g));
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(2.f, 21.f);
    double sum = 0.0;
    const int n = 2000;
    for (int m = 0; m < n; ++m) {
        const Vec3f e = glm::normalize(s.gradient(Vec3f(u(rng), u(rng), u(rng))));
        sum += std::acos(std::clamp(double(glm::dot(e, glm::normalize(slope))), -1.0, 1.0)) * 180.0 / M_PI;
    }
    return sum / n;
}

}  // namespace

TEST(FailureRegions, IntermediateDifferenceIsNoisierThanCentral) {
    // Intermediate differences average over one voxel pair instead of two voxels apart: the
    // noise in the difference is sqrt(2) sigma over a step of 1, against sqrt(2) sigma / 2.
    const double intermediate = mean_angle_on_noisy_ramp(GradientEstimator::intermediate);
    const double central = mean_angle_on_noisy_ramp(GradientEstimator::central);
    const double sobel = mean_angle_on_noisy_ramp(GradientEstimator::sobel);
    EXPECT_GT(intermediate, 1.3 * central) << intermediate << " vs " << central;
    EXPECT_LT(sobel, central) << "Sobel smooths across the axis";
}

TEST(FailureRegions, ApproximatingBSplineOverSmoothsASpikePrefilterRestoresIt) {
    const Volume v = field_volume({9, 9, 9}, [](int i, int j, int k) { return float(i == 4 && j == 4 && k == 4); });
    const Vec3f centre(4.f);
    PreparedSampler approximating(v, desc(Reconstruction::tricubic_bspline));
    PreparedSampler interpolating(v, desc(Reconstruction::tricubic_bspline, GradientEstimator::central, true));
    EXPECT_LT(approximating.sampler.value(centre), 0.7f);  // (4/6)^3 = 0.296
    EXPECT_NEAR(approximating.sampler.value(centre), std::pow(4.f / 6.f, 3.f), 1e-6f);
    EXPECT_NEAR(interpolating.sampler.value(centre), 1.f, 1e-5f);
}

TEST(FailureRegions, TinyAndConstantVolumesGiveFiniteValuesAndZeroGradient) {
    const Reconstruction filters[] = {Reconstruction::nearest, Reconstruction::trilinear, Reconstruction::tricubic_bspline,
                                      Reconstruction::catmull_rom};
    const GradientEstimator estimators[] = {GradientEstimator::central, GradientEstimator::intermediate,
                                            GradientEstimator::sobel, GradientEstimator::filter_derivative};
    for (Vec3i dims : {Vec3i(1), Vec3i(2), Vec3i(5, 3, 1), Vec3i(6)}) {
        const Volume v = field_volume(dims, [](int, int, int) { return 7.f; });
        for (Reconstruction r : filters)
            for (GradientEstimator g : estimators)
                for (int variant = 0; variant < 4; ++variant) {
                    const bool prefilter = variant & 1, cache = variant & 2;
                    if (prefilter && r != Reconstruction::tricubic_bspline) continue;
                    if (cache && g == GradientEstimator::filter_derivative) continue;
                    PreparedSampler s(v, desc(r, g, prefilter, cache));
                    for (Vec3f p : {Vec3f(0.f), Vec3f(0.5f), Vec3f(dims) - 1.f, Vec3f(-3.f), Vec3f(dims) + 2.f,
                                    Vec3f(0.3f, 0.9f, 0.1f)}) {
                        const float value = s.sampler.value(p);
                        const Vec3f grad = s.sampler.gradient(p);
                        EXPECT_TRUE(std::isfinite(value));
                        EXPECT_NEAR(value, 7.f, 1e-5f) << name_of(r) << " " << name_of(g);
                        EXPECT_NEAR(glm::length(grad), 0.f, 1e-5f) << name_of(r) << " " << name_of(g);
                    }
                }
    }
}

TEST(FailureRegions, NanVoxelsStayLocalToTheirCells) {
    // A NaN voxel poisons exactly the samples whose filter support reaches it, nothing farther.
    const Volume v = field_volume({12, 12, 12}, [](int i, int j, int k) {
        return (i == 6 && j == 6 && k == 6) ? std::nanf("") : 1.f;
    });
    for (Reconstruction r : {Reconstruction::nearest, Reconstruction::trilinear, Reconstruction::catmull_rom,
                             Reconstruction::tricubic_bspline}) {
        Sampler<float> s(v, desc(r));
        EXPECT_TRUE(std::isnan(s.value(Vec3f(6.f, 6.f, 6.f)))) << name_of(r);
        EXPECT_NEAR(s.value(Vec3f(2.5f, 2.5f, 2.5f)), 1.f, 1e-6f) << name_of(r);  // cubic weights sum to 1 within rounding
    }
}
