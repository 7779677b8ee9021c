// Chi-square tests of every BSDF's sample() against its pdf() (chi2.h), over the cases of
// bsdf_cases.h, and of the phase functions. 2e5 samples per case; alpha = 0.01 Sidak-corrected
// over the cases of each test. Fixed seeds: a case fails or passes the same way every run. The
// cases run in parallel (each has its own random stream, so the thread count changes nothing);
// the checks are made afterwards on the test's thread. VOXRAY_CHI2_VERBOSE=1 prints every
// BSDF case's statistic, not only the failures.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include <tbb/parallel_for.h>

#include "bsdf_cases.h"
#include "chi2.h"
#include "voxray/shading/bsdf/phase_function.h"

using namespace voxray;
using namespace voxray::test;

namespace {

constexpr long kSamples = 200000;

void run_bsdf_chi2(const char* suite, const std::vector<BsdfCase>& cases) {
    std::vector<Chi2Result> results(cases.size());
    tbb::parallel_for(size_t(0), cases.size(), [&](size_t k) {
        const BsdfCase& c = cases[k];
        const auto sample = [&](Rng& rng) {
            const float u_lobe = rng.uniform();
            const Vec2f u(rng.uniform(), rng.uniform());
            const BsdfSample s = c.bsdf.sample(c.wo, u_lobe, u);
            if (!s.valid()) return Chi2Sample{};
            const bool counted = !s.is_delta() && c.on_side(s.wi);
            return Chi2Sample{s.wi, counted ? Chi2Sample::regular : Chi2Sample::delta};
        };
        const auto pdf = [&](const Vec3f& wi) { return c.on_side(wi) ? c.bsdf.pdf(c.wo, wi) : 0.f; };
        Chi2Options opt;
        opt.samples = kSamples;
        opt.axis = c.axis;
        opt.scale = c.scale;
        opt.n_cases = int(cases.size());
        opt.seed = 0xb5df;
        opt.stream = k;
        results[k] = chi2_test(sample, pdf, opt);
    });
    double p_min = 1.0, p_max = 0.0;
    for (size_t k = 0; k < cases.size(); ++k) {
        EXPECT_TRUE(results[k].passed) << cases[k].name << ": " << results[k].message;
        if (std::getenv("VOXRAY_CHI2_VERBOSE"))  // every case's figures, not only the failures
            std::printf("  %s: %s\n", cases[k].name.c_str(), results[k].message.c_str());
        p_min = std::min(p_min, results[k].p_value);
        p_max = std::max(p_max, results[k].p_value);
    }
    std::printf("[chi2] %s: %zu cases, p in [%.3g, %.3g]\n", suite, cases.size(), p_min, p_max);
}

}  // namespace

TEST(BsdfChi2, Lambertian) { run_bsdf_chi2("lambertian", lambertian_cases()); }
TEST(BsdfChi2, RoughConductor) { run_bsdf_chi2("conductor", conductor_cases()); }
TEST(BsdfChi2, RoughDielectric) { run_bsdf_chi2("dielectric", dielectric_cases()); }
TEST(BsdfChi2, RoughPlastic) { run_bsdf_chi2("plastic", plastic_cases()); }
TEST(BsdfChi2, DiffuseSpecular) { run_bsdf_chi2("diffuse-specular", diffuse_specular_cases()); }

TEST(PhaseChi2, IsotropicAndHenyeyGreenstein) {
    struct Case {
        float g;
        Vec3f wo;
    };
    std::vector<Case> cases;
    for (float g : {-0.7f, 0.f, 0.3f, 0.9f})
        for (const Vec3f& wo : {Vec3f(0.f, 0.f, 1.f), glm::normalize(Vec3f(0.3f, -0.8f, -0.5f))})
            cases.push_back({g, wo});
    std::vector<Chi2Result> results(cases.size());
    tbb::parallel_for(size_t(0), cases.size(), [&](size_t k) {
        const PhaseFunction phase =
            cases[k].g == 0.f ? PhaseFunction(Isotropic()) : PhaseFunction(HenyeyGreenstein(cases[k].g));
        const Vec3f wo = cases[k].wo;
        const auto sample = [&](Rng& rng) {
            const Vec2f u(rng.uniform(), rng.uniform());
            return Chi2Sample{phase.sample(wo, u).wi, Chi2Sample::regular};
        };
        const auto pdf = [&](const Vec3f& wi) { return phase.pdf(wo, wi); };
        Chi2Options opt;
        opt.samples = kSamples;
        // Pole on the peak: forward scattering peaks at wi = -wo, backward at wi = wo.
        opt.axis = cases[k].g >= 0.f ? -wo : wo;
        opt.scale = std::abs(cases[k].g) > 0.8f ? 0.2 : 1.0;
        opt.n_cases = int(cases.size());
        opt.seed = 0x9fa5e;
        opt.stream = k;
        results[k] = chi2_test(sample, pdf, opt);
    });
    double p_min = 1.0, p_max = 0.0;
    for (size_t k = 0; k < cases.size(); ++k) {
        EXPECT_TRUE(results[k].passed) << "g = " << cases[k].g << " case " << k << ": " << results[k].message;
        p_min = std::min(p_min, results[k].p_value);
        p_max = std::max(p_max, results[k].p_value);
    }
    std::printf("[chi2] phase: %zu cases, p in [%.3g, %.3g]\n", cases.size(), p_min, p_max);
}
