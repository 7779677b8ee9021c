// Each BSDF agrees with itself: a sample's weight and pdf are what eval() and pdf() say for
// the same pair of directions; f is reciprocal (the dielectric by its stated adjoint
// relations); and directions in or next to the surface plane give zeros, never NaNs.
#include <gtest/gtest.h>

#include <cmath>

#include "bsdf_cases.h"
#include "voxray/core/rng.h"

using namespace voxray;
using namespace voxray::test;

namespace {

bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// |a - b| within rel of the larger, or both below an absolute floor.
bool close(float a, float b, float rel, float floor = 1e-6f) {
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + floor;
}

float f_of(const Bsdf& b, const Vec3f& wo, const Vec3f& wi, TransportMode mode) {
    return max_component(b.eval(wo, wi, mode).f_cos) / std::abs(wi.z);
}

}  // namespace

TEST(BsdfConsistency, SampleWeightIsEvalOverPdf) {
    int checked = 0;
    for (const BsdfCase& c : all_cases())
        for (TransportMode mode : {TransportMode::radiance, TransportMode::importance}) {
            Rng rng(0xc0ffee, checked, 0);
            for (int k = 0; k < 2000; ++k) {
                const float u_lobe = rng.uniform();
                const Vec2f u(rng.uniform(), rng.uniform());
                const BsdfSample s = c.bsdf.sample(c.wo, u_lobe, u, mode);
                ASSERT_TRUE(finite(s.weight) && std::isfinite(s.pdf)) << c.name;
                if (!s.valid()) {
                    EXPECT_EQ(s.weight, Vec3f(0.f)) << c.name;
                    continue;
                }
                EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-5f) << c.name;
                const BsdfEval e = c.bsdf.eval(c.wo, s.wi, mode);
                if (s.is_delta()) {  // invisible to eval: a pure delta BSDF has nothing there at all
                    if (c.bsdf.is_delta()) EXPECT_EQ(e.pdf, 0.f) << c.name;
                    continue;
                }
                ASSERT_GT(e.pdf, 0.f) << c.name << " wi " << s.wi.x << " " << s.wi.y << " " << s.wi.z;
                EXPECT_TRUE(close(s.pdf, e.pdf, 1e-3f)) << c.name << ": sampled pdf " << s.pdf << " eval " << e.pdf;
                EXPECT_TRUE(close(s.pdf, c.bsdf.pdf(c.wo, s.wi), 1e-3f)) << c.name;
                EXPECT_TRUE(close(e.pdf, c.bsdf.pdf(c.wo, s.wi), 1e-5f)) << c.name;  // same sum, other order
                for (int ch = 0; ch < 3; ++ch)
                    EXPECT_TRUE(close(s.weight[ch], e.f_cos[ch] / e.pdf, 1e-3f))
                        << c.name << ": weight " << s.weight[ch] << " eval/pdf " << e.f_cos[ch] / e.pdf;
                ++checked;
            }
        }
    EXPECT_GT(checked, 100000);
}

TEST(BsdfConsistency, ReflectionIsReciprocal) {
    // f(wo, wi) = f(wi, wo) over random pairs on the same side (two-sided models: both sides).
    std::vector<BsdfCase> cases;
    for (auto&& part : {lambertian_cases(), conductor_cases(), plastic_cases(), diffuse_specular_cases()})
        cases.insert(cases.end(), part.begin(), part.end());
    Rng rng(0x5eed, 1, 0);
    int nonzero = 0;
    for (const BsdfCase& c : cases)
        for (int k = 0; k < 500; ++k) {
            Vec3f wo = sample_uniform_sphere(Vec2f(rng.uniform(), rng.uniform()));
            Vec3f wi = sample_uniform_sphere(Vec2f(rng.uniform(), rng.uniform()));
            if (k % 2) wi = reflect(wo, Vec3f(0.f, 0.f, 1.f)) * 0.98f + 0.2f * wi;  // near the mirror lobe
            wi = glm::normalize(wi);
            if (wo.z * wi.z < 0.f) wi = flip_z(wi);
            const float a = f_of(c.bsdf, wo, wi, TransportMode::radiance);
            const float b = f_of(c.bsdf, wi, wo, TransportMode::radiance);
            EXPECT_TRUE(close(a, b, 2e-4f)) << c.name << ": f(wo,wi) " << a << " f(wi,wo) " << b;
            nonzero += a > 0.f;
        }
    EXPECT_GT(nonzero, 1000);
}

TEST(BsdfConsistency, DielectricAdjointRelations) {
    // Radiance-mode refraction: f_R(wi, wo) = eta^2 f_R(wo, wi) with eta = eta_wi_side /
    // eta_wo_side; importance mode is the adjoint: f_I(wo, wi) = f_R(wi, wo). Reflection is
    // plainly reciprocal in both modes.
    Rng rng(0xad701, 2, 0);
    int refracted = 0;
    for (float eta_in : {1.5f, 1.f / 1.5f, 1.33f})
        for (float alpha : {0.0025f, 0.09f, 0.64f}) {
            const RoughDielectric b(eta_in, alpha, Vec3f(1.f));
            for (int k = 0; k < 2000; ++k) {
                const Vec3f wo = sample_uniform_sphere(Vec2f(rng.uniform(), rng.uniform()));
                // A refracted (or reflected) direction the BSDF itself draws, so sharp lobes are hit.
                const BsdfSample s = b.sample(wo, rng.uniform(), Vec2f(rng.uniform(), rng.uniform()));
                if (!s.valid()) continue;
                const Vec3f wi = s.wi;
                const auto f = [&](const Vec3f& a, const Vec3f& c, TransportMode m) {
                    return b.eval(a, c, m).f_cos.x / std::abs(c.z);
                };
                const float f_r = f(wo, wi, TransportMode::radiance), f_r_adj = f(wi, wo, TransportMode::radiance);
                const float f_i = f(wo, wi, TransportMode::importance);
                if (wo.z * wi.z > 0.f) {
                    EXPECT_TRUE(close(f_r, f_r_adj, 2e-3f)) << "reflection eta " << eta_in << " alpha " << alpha;
                    EXPECT_EQ(f_r, f_i);
                    continue;
                }
                const float eta = wo.z > 0.f ? eta_in : 1.f / eta_in;  // wi side over wo side
                // Within a degree of grazing the microfacet, 1 - F and the half vector are too
                // ill-conditioned in float for 2e-3 (the two sides round differently); skip those.
                const Vec3f m = glm::normalize(wo + eta * wi);
                if (std::min(std::abs(glm::dot(wo, m)), std::abs(glm::dot(wi, m))) < 0.02f) continue;
                EXPECT_TRUE(close(f_r_adj, eta * eta * f_r, 2e-3f, 1e-5f))
                    << "eta " << eta_in << " alpha " << alpha << ": f_R(wi,wo) " << f_r_adj << " eta^2 f_R(wo,wi) "
                    << eta * eta * f_r << " wo.m " << glm::dot(wo, m) << " wi.m " << glm::dot(wi, m);
                EXPECT_TRUE(close(f_i, f_r_adj, 2e-3f, 1e-5f)) << "eta " << eta_in << " alpha " << alpha;
                EXPECT_NEAR(s.eta, eta, 1e-6f);
                refracted += f_r > 0.f;
            }
        }
    EXPECT_GT(refracted, 5000);
}

TEST(BsdfConsistency, DirectionsInTheSurfacePlaneGiveZerosNotNaNs) {
    const std::vector<Vec3f> wos = {
        Vec3f(1.f, 0.f, 0.f),           Vec3f(0.6f, 0.8f, -0.f),        Vec3f(0.f, 1.f, 1e-8f),
        Vec3f(0.f, 1.f, -1e-8f),        Vec3f(1.f, 0.f, 1e-20f),        Vec3f(1.f, 0.f, -1e-30f),
        Vec3f(1.f, 0.f, 1e-40f),        Vec3f(0.f, 0.f, 1.f),           Vec3f(0.f, 0.f, -1.f),
        glm::normalize(Vec3f(1.f, 1.f, 1e-4f))};
    const std::vector<Vec3f> wis = {Vec3f(-1.f, 0.f, 0.f), Vec3f(0.f, 0.f, 1.f), Vec3f(0.f, 0.f, -1.f),
                                    Vec3f(-1.f, 0.f, 1e-30f), Vec3f(0.f, -1.f, -1e-8f), Vec3f(1.f, 0.f, 0.f)};
    std::vector<BsdfCase> cases = all_cases();
    cases.push_back({"smooth conductor", RoughConductor(0.f, ConductorFresnel::schlick(Vec3f(1.f))), {}});
    cases.push_back({"smooth dielectric", RoughDielectric(1.5f, 0.f), {}});
    cases.push_back({"index-matched rough dielectric", RoughDielectric(1.f, 0.5f), {}});
    for (const BsdfCase& c : cases)
        for (const Vec3f& wo : wos) {
            for (const Vec3f& wi : wis)
                for (TransportMode mode : {TransportMode::radiance, TransportMode::importance}) {
                    const BsdfEval e = c.bsdf.eval(wo, wi, mode);
                    ASSERT_TRUE(finite(e.f_cos) && std::isfinite(e.pdf))
                        << c.name << " wo.z " << wo.z << " wi.z " << wi.z;
                    ASSERT_TRUE(std::isfinite(c.bsdf.pdf(wo, wi))) << c.name;
                    if (wo.z == 0.f || wi.z == 0.f) EXPECT_EQ(e.f_cos, Vec3f(0.f)) << c.name;
                }
            for (float ul : {0.f, 0.5f, 0.99999994f})
                for (Vec2f u : {Vec2f(0.f), Vec2f(0.5f, 0.25f), Vec2f(0.99999994f), Vec2f(0.f, 0.99999994f)}) {
                    const BsdfSample s = c.bsdf.sample(wo, ul, u);
                    ASSERT_TRUE(finite(s.weight) && std::isfinite(s.pdf) && finite(s.wi))
                        << c.name << " wo.z " << wo.z;
                    if (wo.z == 0.f) EXPECT_FALSE(s.valid()) << c.name;
                    if (!s.valid()) EXPECT_EQ(s.weight, Vec3f(0.f)) << c.name;
                }
        }
}

TEST(BsdfConsistency, LobeFlags) {
    EXPECT_EQ(Bsdf(Lambertian()).lobes(), BsdfLobe::reflection | BsdfLobe::diffuse);
    EXPECT_TRUE(Bsdf(RoughConductor(0.f, ConductorFresnel::schlick(Vec3f(1.f)))).is_delta());
    EXPECT_FALSE(Bsdf(RoughConductor(0.01f, ConductorFresnel::schlick(Vec3f(1.f)))).is_delta());
    const Bsdf glass(RoughDielectric(1.5f, 0.f));
    EXPECT_TRUE(glass.is_delta());
    EXPECT_EQ(glass.lobes(), BsdfLobe::reflection | BsdfLobe::transmission | BsdfLobe::specular);
    EXPECT_EQ(Bsdf(RoughDielectric(1.5f, 0.1f)).lobes(),
              BsdfLobe::reflection | BsdfLobe::transmission | BsdfLobe::glossy);
    EXPECT_EQ(Bsdf(RoughDielectric(1.f, 0.5f)).lobes(), BsdfLobe::transmission | BsdfLobe::specular);
    const Bsdf smooth_plastic(RoughPlastic(Vec3f(0.5f), 1.5f, 0.f));
    EXPECT_FALSE(smooth_plastic.is_delta());
    EXPECT_EQ(smooth_plastic.lobes(), BsdfLobe::reflection | BsdfLobe::diffuse | BsdfLobe::specular);
    EXPECT_EQ(Bsdf(DiffuseSpecular(Vec3f(0.5f), Vec3f(0.04f), 0.2f)).lobes(),
              BsdfLobe::reflection | BsdfLobe::diffuse | BsdfLobe::glossy);
    EXPECT_EQ(Bsdf(Lambertian(Vec3f(0.2f, 0.3f, 0.4f))).albedo(), Vec3f(0.2f, 0.3f, 0.4f));
}
