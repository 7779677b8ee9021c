// Unbiasedness and the Monte Carlo convergence rate on a heterogeneous scattering volume
// (tests/data/path/heterogeneous.toml), against its converged image reference/path-heterogeneous.exr
// (65,536 samples per pixel; reference/README.md).
//
// Unbiased: the mean of K = 64 4-sample renders (samples 4k .. 4k+3 of each pixel) differs from
// the reference by noise alone. The standard error of that mean comes from the scatter of the K
// renders' image means (sd / sqrt K), which carries the paths' heavy tail at its true frequency
// -- a per-pixel sample variance over a few hundred samples misses the rare bright paths and is
// over-confident (16 seeds gave z-scores of spread 2.3 that way, mean 0.05). The first
// dimensions are stratified over a pixel's samples (core/sobol.h), which makes consecutive
// blocks anti-correlated: the scatter of their means overstates the error, so the test errs on
// the safe side. The image mean of the difference must
// lie within k = 4 of it, and at most 2 % of the pixel channels beyond 4 of their own (coarse)
// standard errors sqrt(s^2/256 + s^2/N_ref).
// Rate: the RMSE against the reference of renders with 4, 16, 64 and 256 samples (the
// reference's own noise, mean s^2 / N_ref, subtracted from the MSE) falls as spp^-1/2: the
// fitted log-log slope lies in [-0.55, -0.45].
// Twice: post-classified (delta and ratio tracking), and pre-classified, where the path tracer
// integrates the trilinear sigma_t exactly (analytic tracking) and its reference
// (reference/path-heterogeneous-pre.exr) was rendered by delta and ratio tracking: the two
// estimators check each other.
#include <gtest/gtest.h>

#include "../../render/image_compare.h"
#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr double kSigmas = 4.0;
constexpr double kReferenceSpp = 65536.0;

std::string source(const std::string& rel) { return std::string(VOXRAY_SOURCE_DIR) + "/" + rel; }

}  // namespace

static void expect_unbiased_and_converging(const std::string& reference, std::vector<std::string> overrides) {
    const test_images::LinearImage ref = test_images::read_exr(source(reference));
    // Another seed than the reference's, so the test's samples are independent of it.
    overrides.push_back("film.seed=7");
    const PathRig rig(load_scene_file(source("tests/data/path/heterogeneous.toml"), overrides));
    ASSERT_EQ(ref.width, rig.scene.desc.film.width);
    ASSERT_EQ(ref.height, rig.scene.desc.film.height);
    const int spps[] = {4, 16, 64, 256};
    const int n_max = 256, n_unbiased = 256;  // K = 64 renders of 4 samples: the first 256 samples
    double mse[4] = {0, 0, 0, 0}, ref_noise = 0.0;
    double diff_var = 0.0;
    int beyond = 0, channels = 0;
    constexpr int kRenders = 64, kRenderSpp = 4;
    std::vector<double> render_mean(kRenders, 0.0);  // image mean of each 4-sample render minus the reference's
    double ref_mean = 0.0;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            // Running sums of each channel over samples 0..n_max-1, read at each spp.
            glm::dvec3 sum(0.0), sum2(0.0);
            glm::dvec3 at[4], at_unbiased(0.0);
            int k = 0;
            for (int s = 0; s < n_max; ++s) {
                const glm::dvec3 v(Vec3f(rig.sample(x, y, s).rgba));
                render_mean[size_t(s / kRenderSpp)] += v.x + v.y + v.z;
                sum += v;
                sum2 += v * v;
                if (s + 1 == n_unbiased) at_unbiased = sum / double(n_unbiased);
                if (s + 1 == spps[k]) at[k++] = sum / double(s + 1);
            }
            const glm::dvec3 r(Vec3f(ref.rgba[size_t(y) * ref.width + x]));
            ref_mean += r.x + r.y + r.z;
            const glm::dvec3 mean = sum / double(n_max);
            const glm::dvec3 var = glm::max(sum2 / double(n_max) - mean * mean, glm::dvec3(0.0)) * (n_max / (n_max - 1.0));
            for (int c = 0; c < 3; ++c) {
                const double d = at_unbiased[c] - r[c];
                const double v = var[c] / n_unbiased + var[c] / kReferenceSpp;
                diff_var += v;
                if (v > 0.0 && std::abs(d) > kSigmas * std::sqrt(v)) ++beyond;
                if (v == 0.0 && std::abs(d) > 1e-4) ++beyond;
                ++channels;
                for (int i = 0; i < 4; ++i) mse[i] += (at[i][c] - r[c]) * (at[i][c] - r[c]);
                ref_noise += var[c] / kReferenceSpp;
            }
        }
    // Each render's image mean against the reference's, and their scatter.
    double m = 0.0, m2 = 0.0;
    for (double& r : render_mean) {
        r = r / (double(kRenderSpp) * channels) - ref_mean / channels;
        m += r;
        m2 += r * r;
    }
    m /= kRenders;
    const double sd = std::sqrt(std::max(0.0, m2 / kRenders - m * m) * kRenders / (kRenders - 1.0));
    const double mean_diff_se = std::sqrt(sd * sd / kRenders + diff_var / (double(channels) * channels) * n_unbiased / kReferenceSpp);
    EXPECT_LT(std::abs(m), kSigmas * mean_diff_se)
        << "image mean of (mean of 64 renders of 4 spp - reference): " << m << " +- " << mean_diff_se;
    EXPECT_LE(beyond, channels / 50) << beyond << " of " << channels << " pixel channels beyond 4 standard errors";
    const double mean_diff = m;

    // Slope of log RMSE against log spp (least squares over the four points).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < 4; ++i) {
        const double rmse = std::sqrt(std::max(mse[i] - ref_noise, 1e-30) / channels);
        const double lx = std::log(double(spps[i])), ly = std::log(rmse);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
        std::printf("spp %4d  RMSE %.5f\n", spps[i], rmse);
    }
    const double slope = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
    EXPECT_GE(slope, -0.55) << "RMSE slope " << slope;
    EXPECT_LE(slope, -0.45) << "RMSE slope " << slope;
    std::printf("RMSE ~ spp^%.3f; mean difference %.2e +- %.2e (sd of the renders' means %.2e); %d of %d pixel channels beyond 4 se\n",
                slope, mean_diff, mean_diff_se, sd, beyond, channels);
}

TEST(PathConvergence, UnbiasedAndRmseFallsAsInverseSquareRootOfSpp) {
    expect_unbiased_and_converging("reference/path-heterogeneous.exr", {});
}

TEST(PathConvergence, AnalyticTrackingMatchesTheDeltaTrackedReference) {
    expect_unbiased_and_converging("reference/path-heterogeneous-pre.exr", {"volume.medium.classification=\"pre\""});
}
