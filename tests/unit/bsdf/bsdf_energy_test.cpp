// White furnaces of single BSDFs: the mean sample weight is the directional albedo, which may
// not exceed 1 (+ 3 sigma). Lambertian must return its albedo, the smooth dielectric R + T = 1
// and the smooth white mirror 1 exactly; the rough models' losses (single scattering only) are
// printed. The dielectric runs in importance mode: in radiance mode its refracted weights carry
// 1/eta^2 and rise above 1 leaving a dense medium, correctly.
#include <gtest/gtest.h>

#include <cstdio>

#include <tbb/parallel_for.h>

#include "bsdf_cases.h"
#include "voxray/core/rng.h"
#include "voxray/shading/bsdf/fresnel.h"

using namespace voxray;
using namespace voxray::test;

namespace {

struct Furnace {
    Vec3f mean{0.f}, sigma{0.f};
};

Furnace furnace(const Bsdf& b, const Vec3f& wo, TransportMode mode, long n, uint64_t stream) {
    Rng rng(0xf0e1, stream, 0);
    Vec3d sum(0.0), sum2(0.0);
    for (long k = 0; k < n; ++k) {
        const float u_lobe = rng.uniform();
        const Vec2f u(rng.uniform(), rng.uniform());
        const Vec3d w(b.sample(wo, u_lobe, u, mode).weight);
        sum += w;
        sum2 += w * w;
    }
    const Vec3d mean = sum / double(n);
    const Vec3d var = glm::max(sum2 / double(n) - mean * mean, Vec3d(0.0));
    return {Vec3f(mean), Vec3f(glm::sqrt(var / double(n)))};
}

constexpr long kSamples = 40000;

// Runs the furnace over the standard viewers; checks mean <= 1 + 3 sigma and prints.
void check_bounded(const char* name, const Bsdf& b, TransportMode mode = TransportMode::radiance) {
    static constexpr float kThetas[] = {0.f, 30.f, 60.f, 85.f, 135.f};
    Furnace f[5];
    tbb::parallel_for(0, 5, [&](int k) { f[k] = furnace(b, direction_at(kThetas[k]), mode, kSamples, k); });
    std::printf("[furnace] %-44s", name);
    for (int k = 0; k < 5; ++k) {
        std::printf(" %4.0f:%.4f", kThetas[k], max_component(f[k].mean));
        for (int c = 0; c < 3; ++c)
            EXPECT_LE(f[k].mean[c], 1.f + 3.f * f[k].sigma[c] + 1e-5f)
                << name << " theta_o " << kThetas[k] << " channel " << c;
    }
    std::printf("\n");
}

}  // namespace

TEST(BsdfEnergy, LambertianReturnsItsAlbedo) {
    const Vec3f albedo(0.7f, 0.5f, 0.3f);
    for (float th : {10.f, 85.f, 135.f}) {
        const Furnace f = furnace(Lambertian(albedo), direction_at(th), TransportMode::radiance, kSamples, 0);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.mean[c], albedo[c], std::max(3.f * f.sigma[c], 1e-5f));
    }
}

TEST(BsdfEnergy, SmoothWhiteMirrorAndGlassConserveExactly) {
    const Bsdf mirror(RoughConductor(0.f, ConductorFresnel::schlick(Vec3f(1.f))));
    for (float th : {0.f, 45.f, 85.f, 120.f}) {
        const Furnace f = furnace(mirror, direction_at(th), TransportMode::radiance, 1000, 0);
        EXPECT_FLOAT_EQ(f.mean.x, 1.f);
    }
    for (float eta : {1.5f, 1.f / 1.5f, 1.33f}) {
        const Bsdf glass(RoughDielectric(eta, 0.f));
        for (float th : {0.f, 45.f, 85.f, 135.f, 170.f}) {
            const Vec3f wo = direction_at(th);
            const Furnace imp = furnace(glass, wo, TransportMode::importance, 20000, 1);
            EXPECT_FLOAT_EQ(imp.mean.x, 1.f) << "eta " << eta << " theta " << th;  // R + T = 1
            // Radiance mode: R + T / eta_rel^2.
            const float eta_rel = wo.z > 0.f ? eta : 1.f / eta;
            const float r = fresnel_dielectric(std::abs(wo.z), eta_rel);
            const Furnace rad = furnace(glass, wo, TransportMode::radiance, 20000, 1);
            EXPECT_NEAR(rad.mean.x, r + (1.f - r) / (eta_rel * eta_rel), 3.f * rad.sigma.x + 1e-5f);
        }
    }
}

TEST(BsdfEnergy, EveryModelStaysBelowOne) {
    for (float a : kAlphas) {
        char name[96];
        std::snprintf(name, sizeof name, "conductor F0=1 alpha=%g", a);
        check_bounded(name, RoughConductor(a, ConductorFresnel::schlick(Vec3f(1.f))));
        std::snprintf(name, sizeof name, "conductor silver alpha=%g", a);
        check_bounded(name, RoughConductor(a, ConductorFresnel::complex_ior(Vec3f(0.15943f, 0.14512f, 0.13547f),
                                                                         Vec3f(3.9291f, 3.19f, 2.3808f))));
        for (float eta : {1.5f, 1.f / 1.5f, 1.33f}) {
            std::snprintf(name, sizeof name, "dielectric eta=%.3g alpha=%g (importance)", eta, a);
            check_bounded(name, RoughDielectric(eta, a), TransportMode::importance);
        }
        std::snprintf(name, sizeof name, "plastic rho=1 eta=1.5 alpha=%g", a);
        check_bounded(name, RoughPlastic(Vec3f(1.f), 1.5f, a));
        std::snprintf(name, sizeof name, "diffuse-specular 0.96+0.04 alpha=%g", a);
        check_bounded(name, DiffuseSpecular(Vec3f(0.96f), Vec3f(0.04f), a));
        std::snprintf(name, sizeof name, "diffuse-specular 0.75+0.25 alpha=%g", a);
        check_bounded(name, DiffuseSpecular(Vec3f(0.75f), Vec3f(0.25f), a));
    }
    check_bounded("plastic rho=1 eta=1.5 smooth", RoughPlastic(Vec3f(1.f), 1.5f, 0.f));
    check_bounded("diffuse-specular 0.96+0.04 smooth", DiffuseSpecular(Vec3f(0.96f), Vec3f(0.04f), 0.f));
}

TEST(BsdfEnergy, RoughDielectricLosesLittle) {
    // The single-scattering loss of a clear rough glass, viewer outside at 30 degrees: masked
    // energy that a multiple-scattering model would return. Bounded to keep it "modest".
    for (float a : kAlphas) {
        const Furnace f =
            furnace(RoughDielectric(1.5f, a), direction_at(30.f), TransportMode::importance, kSamples, 7);
        std::printf("[furnace] rough glass eta=1.5 alpha=%g theta_o=30: %.4f (loss %.2f%%)\n", a, f.mean.x,
                    100.f * (1.f - f.mean.x));
        EXPECT_GT(f.mean.x, a < 0.5f ? 0.97f : 0.85f);
    }
}
