// Blinn-Phong against hand-computed values, including the defined behaviour at grad f = 0.
#include <gtest/gtest.h>

#include "voxray/shading/blinn_phong.h"

using namespace voxray;

namespace {
ShadingContext context(const std::vector<Light>& lights, Vec3f ambient = Vec3f(0.f)) {
    return ShadingContext{Vec3f(0, 0, 1), lights.data(), int(lights.size()), ambient};
}
}  // namespace

TEST(BlinnPhong, DiffuseAndSpecularByHand) {
    // Light travelling along -z (so from +z), viewer at +z, gradient -z: normal +z.
    std::vector<Light> lights{Light{LightType::directional, Vec3f(0, 0, -1)}};
    Material m{Vec3f(0.5f, 1.f, 1.f), 0.1f, 0.8f, 0.4f, 16.f};
    Vec3f c = shade_blinn_phong(m, Vec3f(0, 0, -2), 1e-6f, Vec3f(0.f), context(lights, Vec3f(1.f)));
    // color*(ka*1 + kd*1) + ks*1
    EXPECT_NEAR(c.r, 0.5f * (0.1f + 0.8f) + 0.4f, 1e-6);
    EXPECT_NEAR(c.g, 1.0f * (0.1f + 0.8f) + 0.4f, 1e-6);
    // Light at 60 degrees from the normal: n.l = 0.5, half vector at 30 degrees.
    const float s = std::sqrt(3.f) / 2.f;
    lights[0].direction = -Vec3f(s, 0, 0.5f);
    c = shade_blinn_phong(m, Vec3f(0, 0, -1), 1e-6f, Vec3f(0.f), context(lights));
    const float ndh = std::cos(kPi / 6.0);
    EXPECT_NEAR(c.g, 0.8f * 0.5f + 0.4f * std::pow(ndh, 16.f), 1e-5);
}

TEST(BlinnPhong, TwoSidedNormalFacesTheViewer) {
    std::vector<Light> lights{Light{LightType::directional, Vec3f(0, 0, -1)}};
    Material m{Vec3f(1.f), 0.f, 1.f, 0.f, 1.f};
    // grad f along +z gives normal -z, away from the viewer: flipped, so fully lit.
    EXPECT_NEAR(shade_blinn_phong(m, Vec3f(0, 0, 3), 1e-6f, Vec3f(0.f), context(lights)).r, 1.f, 1e-6);
}

TEST(BlinnPhong, ZeroGradientIsAmbientPlusDiffuseUnattenuated) {
    std::vector<Light> lights{Light{LightType::directional, Vec3f(1, 0, 0)}};  // grazing
    Material m{Vec3f(0.5f), 0.2f, 0.6f, 0.9f, 8.f};
    Vec3f c = shade_blinn_phong(m, Vec3f(0.f), 1e-6f, Vec3f(0.f), context(lights, Vec3f(1.f)));
    EXPECT_NEAR(c.r, 0.5f * (0.2f + 0.6f), 1e-6);  // no specular, no NaN
    c = shade_blinn_phong(m, Vec3f(1e-9f, 0, 0), 1e-6f, Vec3f(0.f), context(lights, Vec3f(1.f)));
    EXPECT_NEAR(c.r, 0.5f * (0.2f + 0.6f), 1e-6);  // below the threshold counts as zero
}

TEST(BlinnPhong, PointLightUsesDirectionToThePositionWithoutFalloff) {
    Light p;
    p.type = LightType::point;
    p.position = Vec3f(0, 0, 10);
    std::vector<Light> lights{p};
    Material m{Vec3f(1.f), 0.f, 1.f, 0.f, 1.f};
    EXPECT_NEAR(shade_blinn_phong(m, Vec3f(0, 0, -1), 1e-6f, Vec3f(0.f), context(lights)).r, 1.f, 1e-6);
    // From (10, 0, 0) the light is at 45 degrees: n.l = cos 45.
    EXPECT_NEAR(shade_blinn_phong(m, Vec3f(0, 0, -1), 1e-6f, Vec3f(10, 0, 0), context(lights)).r, std::sqrt(0.5f), 1e-5);
}
