// Dispersion in the dielectric BSDF (shading/bsdf/dispersion.h): the index models against
// catalogue values, the scene's material.ior forms, and a 60-degree prism traced by sampling the
// smooth dielectric at both faces: each wavelength's exit angle against Snell's law with its
// Cauchy index, and the spread between the F and C lines that makes a rainbow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/core/error.h"
#include "voxray/core/sampling.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/shading/bsdf/dispersion.h"
#include "voxray/shading/bsdf/rough_dielectric.h"

using namespace voxray;

namespace {

Dispersion bk7_cauchy() {
    Dispersion d;
    d.b = {1.5046, 0.00420, 0.0};  // BK7's two-term Cauchy fit (um^2)
    return d;
}

// Refraction of the travel direction d at a face with outward normal n by the smooth
// dielectric of relative index eta (inside / outside), sampled on its transmission lobe.
Vec3f refract_through(const Vec3f& d, const Vec3f& n, float eta) {
    const Frame f = Frame::from_normal(n);
    const RoughDielectric glass(eta, 0.f);
    const BsdfSample s = glass.sample(f.to_local(-d), 0.99999f, Vec2f(0.5f));
    EXPECT_TRUE(s.valid());
    EXPECT_TRUE(s.lobe & BsdfLobe::transmission) << "u_lobe above F must refract";
    return f.to_world(s.wi);
}

}  // namespace

TEST(Dispersion, IndexModelsMatchTheCatalogues) {
    EXPECT_NEAR(bk7_cauchy().index(kDLineNm), 1.5168, 2e-4);
    Dispersion bk7, silica;
    ASSERT_TRUE(named_glass("BK7", bk7));
    ASSERT_TRUE(named_glass("fused silica", silica));
    EXPECT_NEAR(bk7.index(kDLineNm), 1.5168, 1e-4);       // Schott: n_d = 1.51680
    EXPECT_NEAR(bk7.index(486.13), 1.5224, 1e-4);         // n_F = 1.52238
    EXPECT_NEAR(bk7.index(656.27), 1.5143, 1e-4);         // n_C = 1.51432
    EXPECT_NEAR(silica.index(kDLineNm), 1.4585, 1e-4);    // Malitson: n_d = 1.45846
    EXPECT_FALSE(named_glass("unobtainium", bk7));
}

TEST(Dispersion, SceneIorForms) {
    auto material = [](const std::string& ior) {
        const std::string text = "[[csg]]\nname = \"g\"\nmaterial = { model = \"dielectric\", ior = " + ior +
                                 " }\ntree = { primitive = \"sphere\", radius = 1 }\n";
        return parse_scene(text, "ior.toml").solids.at(0).material;
    };
    const SurfaceMaterial plain = material("1.5");
    EXPECT_FALSE(plain.dispersion);
    EXPECT_FLOAT_EQ(plain.ior, 1.5f);
    const SurfaceMaterial cauchy = material("{ cauchy = [1.5046, 0.00420] }");
    ASSERT_TRUE(cauchy.dispersion);
    EXPECT_NEAR(cauchy.ior, 1.5168, 2e-4) << "rgb renders use the d-line index";
    const SurfaceMaterial sellmeier = material(
        "{ sellmeier = { b = [1.03961212, 0.231792344, 1.01046945], c = [0.00600069867, 0.0200179144, 103.560653] } }");
    EXPECT_NEAR(sellmeier.ior, 1.5168, 1e-4);
    EXPECT_NEAR(material("{ glass = \"fused silica\" }").ior, 1.4585, 1e-4);
    auto message = [&](const std::string& ior) {
        try {
            material(ior);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("{ glass = \"BK-7\" }").find("did you mean 'BK7'"), std::string::npos) << message("{ glass = \"BK-7\" }");
    EXPECT_NE(message("{ cauchy = [1504.6, 4200] }").find("micrometres"), std::string::npos);
    EXPECT_NE(message("{ cauchy = [1.5, 0.004], glass = \"BK7\" }").find("one of"), std::string::npos);
}

TEST(Dispersion, PrismExitAnglesFollowSnell) {
    // A 60-degree prism, apex up, in the xy plane: faces with outward normals n1 (left) and n2
    // (right); a ray enters the left face at 50 degrees from its normal, heading for the apex side.
    const double apex = 60.0 * kPi / 180.0, theta1 = 50.0 * kPi / 180.0;
    const Vec3f n1(float(-std::cos(apex / 2)), float(std::sin(apex / 2)), 0.f);
    const Vec3f n2(float(std::cos(apex / 2)), float(std::sin(apex / 2)), 0.f);
    const Vec3f along1(float(std::sin(apex / 2)), float(std::cos(apex / 2)), 0.f);  // up face 1, towards the apex
    const Vec3f d1 = float(std::cos(theta1)) * -n1 + float(std::sin(theta1)) * along1;
    double exit[2];
    const double nm[2] = {486.13, 656.27};  // Fraunhofer F and C
    for (int i = 0; i < 2; ++i) {
        const double n = bk7_cauchy().index(nm[i]);
        const Vec3f d2 = refract_through(d1, n1, float(n));
        const Vec3f d3 = refract_through(d2, n2, float(n));
        const double theta2 = std::asin(std::sin(theta1) / n);
        const double want = std::asin(n * std::sin(apex - theta2));  // Snell at both faces
        exit[i] = std::acos(std::clamp(double(glm::dot(d3, n2)), -1.0, 1.0));
        std::printf("prism, %.2f nm: n = %.5f, exit %.4f deg (Snell %.4f deg)\n", nm[i], n, exit[i] * 180 / kPi, want * 180 / kPi);
        EXPECT_NEAR(exit[i], want, 2e-5) << nm[i] << " nm";  // float directions: ~1e-6 rad
    }
    // BK7 spreads F and C by 0.70 degrees at this incidence; a BSDF ignoring the index would
    // give none.
    EXPECT_GT(exit[0] - exit[1], 0.6 * kPi / 180.0);
}
