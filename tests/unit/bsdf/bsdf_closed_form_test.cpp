// BSDFs against what can be written down by hand: the Fresnel equations (computed here again
// in double, from textbook forms different from fresnel.cpp's), Snell's law, total internal
// reflection, the mirror direction, the coating's internal diffuse reflectance, and the metals
// table.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "voxray/shading/bsdf/bsdf.h"
#include "voxray/shading/bsdf/fresnel.h"
#include "voxray/shading/bsdf/metals.h"

using namespace voxray;

namespace {

Vec3f at(double theta_deg) {
    const double t = theta_deg * kPi / 180.0;
    return Vec3f(float(std::sin(t) * 0.6), float(std::sin(t) * 0.8), float(std::cos(t)));
}

// Dielectric reflectance from the angles (Fresnel's sine and tangent laws), in double.
double fresnel_by_angles(double theta_i, double eta) {
    if (theta_i == 0.0) return std::pow((eta - 1.0) / (eta + 1.0), 2.0);
    const double s = std::sin(theta_i) / eta;
    if (s >= 1.0) return 1.0;
    const double theta_t = std::asin(s);
    const double rs = std::sin(theta_i - theta_t) / std::sin(theta_i + theta_t);
    const double rp = std::tan(theta_i - theta_t) / std::tan(theta_i + theta_t);
    return 0.5 * (rs * rs + rp * rp);
}

// Conductor reflectance in the real a^2, b^2 form (Born & Wolf), in double.
double conductor_by_ab(double cos_i, double n, double k) {
    const double sin2 = 1.0 - cos_i * cos_i, tan2 = sin2 / (cos_i * cos_i);
    const double t0 = n * n - k * k - sin2, a2b2 = std::sqrt(t0 * t0 + 4.0 * n * n * k * k);
    const double a = std::sqrt(0.5 * (a2b2 + t0));
    const double rs = (a2b2 - 2.0 * a * cos_i + cos_i * cos_i) / (a2b2 + 2.0 * a * cos_i + cos_i * cos_i);
    const double rp = rs * (a2b2 - 2.0 * a * std::sqrt(sin2) * std::sqrt(tan2) + sin2 * tan2) /
                      (a2b2 + 2.0 * a * std::sqrt(sin2) * std::sqrt(tan2) + sin2 * tan2);
    return 0.5 * (rs + rp);
}

}  // namespace

TEST(BsdfClosedForm, DielectricFresnelMatchesTheAngleForms) {
    for (double eta : {1.5, 1.33, 1.0 / 1.5, 2.4})
        for (double deg : {0.0, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0}) {
            const double th = deg * kPi / 180.0;
            EXPECT_NEAR(fresnel_dielectric(float(std::cos(th)), float(eta)), fresnel_by_angles(th, eta), 2e-6)
                << "eta " << eta << " theta " << deg;
        }
    EXPECT_NEAR(fresnel_dielectric(1.f, 1.5f), 0.04f, 1e-7f);  // ((1.5 - 1) / (1.5 + 1))^2
    EXPECT_EQ(fresnel_dielectric(0.3f, 1.f), 0.f);
    EXPECT_EQ(fresnel_dielectric(0.f, 1.5f), 1.f);
    // From the far side the interface is seen with 1/eta.
    EXPECT_FLOAT_EQ(fresnel_dielectric(-0.8f, 1.5f), fresnel_dielectric(0.8f, 1.f / 1.5f));
}

TEST(BsdfClosedForm, SmoothDielectricReflectsWithProbabilityFresnel) {
    for (float eta : {1.5f, 1.33f, 1.f / 1.5f})
        for (double deg : {0.0, 30.0, 60.0, 80.0}) {
            const RoughDielectric glass(eta, 0.f);
            const Vec3f wo = at(deg);
            const double r = fresnel_by_angles(deg * kPi / 180.0, eta);
            const int m = 20000;
            int reflected = 0;
            for (int k = 0; k < m; ++k) {
                const BsdfSample s = glass.sample(wo, (k + 0.5f) / m, Vec2f(0.5f));
                ASSERT_TRUE(s.valid() && s.is_delta());
                if (s.lobe & BsdfLobe::reflection) {
                    ++reflected;
                    EXPECT_NEAR(s.pdf, r, 1e-5);
                    EXPECT_EQ(s.eta, 1.f);
                    EXPECT_NEAR(glm::distance(s.wi, reflect_z(wo)), 0.f, 1e-6f);
                } else {
                    EXPECT_NEAR(s.pdf, 1.0 - r, 1e-5);
                }
            }
            EXPECT_NEAR(double(reflected) / m, r, 1.0 / m + 1e-5) << "eta " << eta << " theta " << deg;
        }
}

TEST(BsdfClosedForm, SmoothDielectricRefractsBySnellsLaw) {
    for (float eta : {1.5f, 1.33f, 1.f / 1.5f})
        for (double deg : {0.0, 20.0, 40.0, 70.0, 120.0, 150.0}) {
            const RoughDielectric glass(eta, 0.f, Vec3f(0.9f, 0.8f, 0.7f));
            const Vec3f wo = at(deg);
            const float eta_rel = wo.z > 0.f ? eta : 1.f / eta;  // eta_t / eta_i
            const float sin_i = std::sqrt(wo.x * wo.x + wo.y * wo.y);
            const BsdfSample s = glass.sample(wo, 0.99999f, Vec2f(0.5f));
            if (sin_i / eta_rel >= 1.f) {  // beyond the critical angle: TIR
                EXPECT_TRUE(s.lobe & BsdfLobe::reflection);
                continue;
            }
            ASSERT_TRUE(s.lobe & BsdfLobe::transmission) << deg;
            EXPECT_NEAR(glm::length(s.wi), 1.f, 1e-6f);
            EXPECT_LT(s.wi.z * wo.z, 0.f);  // crossed the surface
            const float sin_t = std::sqrt(s.wi.x * s.wi.x + s.wi.y * s.wi.y);
            EXPECT_NEAR(eta_rel * sin_t, sin_i, 1e-6f);  // eta_i sin_i = eta_t sin_t
            if (sin_i > 0.f) EXPECT_NEAR(glm::dot(Vec2f(s.wi), Vec2f(wo)) / (sin_i * sin_t), -1.f, 1e-5f);
            EXPECT_EQ(s.eta, eta_rel);
            const BsdfSample imp = glass.sample(wo, 0.99999f, Vec2f(0.5f), TransportMode::importance);
            EXPECT_NEAR(imp.weight.y, 0.8f, 1e-6f);  // the tint, (1 - F) / (1 - F)
            EXPECT_NEAR(s.weight.y, 0.8f / (eta_rel * eta_rel), 1e-6f);
        }
}

TEST(BsdfClosedForm, TotalInternalReflectionFromInside) {
    // eta = 1.5 from inside: the critical angle is asin(1/1.5) = 41.81 degrees.
    const RoughDielectric glass(1.5f, 0.f);
    for (double deg : {42.5, 50.0, 70.0, 89.0}) {
        const Vec3f wo = at(180.0 - deg);
        for (float ul : {0.f, 0.5f, 0.99999994f}) {
            const BsdfSample s = glass.sample(wo, ul, Vec2f(0.3f));
            EXPECT_TRUE(s.lobe & BsdfLobe::reflection) << deg;
            EXPECT_EQ(s.pdf, 1.f);
            EXPECT_EQ(s.weight, Vec3f(1.f));
            EXPECT_LT(s.wi.z, 0.f);  // stays inside
        }
    }
    // Just inside the critical angle something still leaves.
    const BsdfSample s = glass.sample(at(180.0 - 41.0), 0.99f, Vec2f(0.3f));
    EXPECT_TRUE(s.lobe & BsdfLobe::transmission);
}

TEST(BsdfClosedForm, IndexMatchedDielectricPassesLightStraightOn) {
    for (float alpha : {0.f, 0.3f, 0.8f}) {
        const RoughDielectric matched(1.f, alpha, Vec3f(0.5f, 0.6f, 0.7f));
        EXPECT_TRUE(matched.is_delta());
        for (double deg : {0.0, 60.0, 150.0}) {
            const Vec3f wo = at(deg);
            const BsdfSample s = matched.sample(wo, 0.3f, Vec2f(0.7f, 0.1f));
            EXPECT_NEAR(glm::distance(s.wi, -wo), 0.f, 1e-6f);
            EXPECT_EQ(s.weight, Vec3f(0.5f, 0.6f, 0.7f));
            EXPECT_EQ(s.pdf, 1.f);
            EXPECT_EQ(matched.eval(wo, -wo).pdf, 0.f);
        }
    }
}

TEST(BsdfClosedForm, SmoothConductorIsAnExactMirror) {
    Vec3f eta, k;
    ASSERT_TRUE(conductor_ior("gold", eta, k));
    const RoughConductor gold(0.f, ConductorFresnel::complex_ior(eta, k));
    for (double deg : {0.0, 30.0, 60.0, 85.0, 130.0}) {
        const Vec3f wo = at(deg);
        const BsdfSample s = gold.sample(wo, 0.5f, Vec2f(0.2f, 0.9f));
        ASSERT_TRUE(s.valid() && s.is_delta());
        EXPECT_EQ(s.wi, reflect_z(wo));
        EXPECT_EQ(s.pdf, 1.f);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.weight[c], conductor_by_ab(std::abs(wo.z), eta[c], k[c]), 2e-5);
        EXPECT_EQ(gold.eval(wo, s.wi).f_cos, Vec3f(0.f));
    }
}

TEST(BsdfClosedForm, ConductorFresnelByHand) {
    // Normal incidence: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2).
    const Vec3f n(0.2f, 1.f, 2.9f), k(3.4f, 6.4f, 3.1f);
    const Vec3f f = fresnel_conductor(1.f, n, k);
    for (int c = 0; c < 3; ++c) {
        const float hand = ((n[c] - 1) * (n[c] - 1) + k[c] * k[c]) / ((n[c] + 1) * (n[c] + 1) + k[c] * k[c]);
        EXPECT_NEAR(f[c], hand, 1e-6f);
    }
    for (double cos_i : {0.9, 0.5, 0.2, 0.05})
        EXPECT_NEAR(fresnel_conductor(float(cos_i), n, k).z, conductor_by_ab(cos_i, n.z, k.z), 2e-6);
    // k = 0 is a dielectric; grazing incidence reflects everything.
    EXPECT_NEAR(fresnel_conductor(0.6f, Vec3f(1.5f), Vec3f(0.f)).x, fresnel_dielectric(0.6f, 1.5f), 1e-6f);
    EXPECT_NEAR(fresnel_conductor(0.f, n, k).y, 1.f, 1e-6f);
    // Schlick at normal incidence is F0, at grazing 1.
    EXPECT_EQ(fresnel_schlick(Vec3f(0.3f), 1.f), Vec3f(0.3f));
    EXPECT_EQ(fresnel_schlick(Vec3f(0.3f), 0.f), Vec3f(1.f));
}

TEST(BsdfClosedForm, NamedMetals) {
    const auto& names = known_metals();
    for (const char* required : {"gold", "silver", "copper", "aluminium", "iron", "steel", "titanium", "chromium"})
        EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    for (const std::string& name : names) {
        Vec3f eta, k;
        ASSERT_TRUE(conductor_ior(name, eta, k)) << name;
        const Vec3f f0 = fresnel_conductor(1.f, eta, k);
        EXPECT_GT(f0.x, 0.45f) << name;  // every metal reflects at least half the red
        EXPECT_LE(max_component(f0), 1.f) << name;
    }
    Vec3f eta, k;
    conductor_ior("gold", eta, k);
    const Vec3f gold = fresnel_conductor(1.f, eta, k);  // yellow: F0 ~ (0.94, 0.78, 0.37)
    EXPECT_NEAR(gold.x, 0.944f, 0.01f);
    EXPECT_NEAR(gold.y, 0.776f, 0.01f);
    EXPECT_NEAR(gold.z, 0.373f, 0.01f);
    conductor_ior("silver", eta, k);
    EXPECT_GT(fresnel_conductor(1.f, eta, k).z, 0.9f);
    EXPECT_FALSE(conductor_ior("unobtainium", eta, k));
    EXPECT_FALSE(conductor_ior("Gold", eta, k));  // names are lower case
}

TEST(BsdfClosedForm, NamedMetalsPerWavelength) {
    // A spectral channel's index: the table's entry at its own wavelength, linear between, held
    // beyond (gold: 650 / 550 / 450 nm; titanium: 642 / 529 / 464 nm).
    for (const std::string& name : known_metals()) {
        Vec3f eta, k;
        ASSERT_TRUE(conductor_ior(name, eta, k));
        const Vec3f nm = name == "titanium" ? Vec3f(642.f, 529.f, 464.f) : Vec3f(650.f, 550.f, 450.f);
        for (int c = 0; c < 3; ++c) {
            float e = 0.f, kk = 0.f;
            ASSERT_TRUE(conductor_ior_at(name, nm[c], e, kk));
            EXPECT_FLOAT_EQ(e, eta[c]) << name << " at " << nm[c] << " nm";
            EXPECT_FLOAT_EQ(kk, k[c]) << name << " at " << nm[c] << " nm";
        }
        float e = 0.f, kk = 0.f;
        conductor_ior_at(name, 0.5 * (nm.x + nm.y), e, kk);
        EXPECT_NEAR(e, 0.5f * (eta.x + eta.y), 1e-5f) << name;
        EXPECT_NEAR(kk, 0.5f * (k.x + k.y), 1e-5f) << name;
        conductor_ior_at(name, 380.0, e, kk);
        EXPECT_FLOAT_EQ(e, eta.z) << name;
        conductor_ior_at(name, 780.0, e, kk);
        EXPECT_FLOAT_EQ(kk, k.x) << name;
    }
    float e = 0.f, kk = 0.f;
    EXPECT_FALSE(conductor_ior_at("unobtainium", 550.0, e, kk));
}

TEST(BsdfClosedForm, CoatingInternalDiffuseReflectance) {
    // Direct integration from inside, TIR included: F_int = integral 2 mu F(mu, 1/eta) dmu.
    for (double eta : {1.33, 1.5, 2.0, 1.0 / 1.5}) {
        const int n = 400000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double mu = (i + 0.5) / n;
            sum += 2.0 * mu * fresnel_by_angles(std::acos(mu), 1.0 / eta) / n;
        }
        EXPECT_NEAR(diffuse_fresnel_internal(float(eta)), sum, 2e-5) << eta;
    }
    // The commonly quoted value for eta = 1.5: the Egan-Hilgeman fit in Jensen et al. 2001 gives 0.597.
    EXPECT_NEAR(diffuse_fresnel_internal(1.5f), 0.596, 2e-3);
    EXPECT_NEAR(diffuse_fresnel_internal(1.f), 0.0, 1e-7);
}
