// make_surface_bsdf: each SurfaceMaterial model maps to the documented BSDF and parameters.
#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/shading/bsdf/surface_bsdf.h"

using namespace voxray;

namespace {
// A copy of the alternative (the Bsdf is a temporary), or a test failure if it is another one.
template <class T> T as(const Bsdf& b) {
    const T* p = std::get_if<T>(&b.variant());
    if (!p) throw std::runtime_error("unexpected BSDF alternative");
    return *p;
}
SurfaceMaterial material(SurfaceModel model) {
    SurfaceMaterial m;
    m.model = model;
    m.roughness = 0.5f;
    return m;
}
void expect_vec(const Vec3f& a, const Vec3f& b, float tol = 1e-6f) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol) << "channel " << c;
}
}  // namespace

TEST(BsdfSurface, PathTracerModels) {
    const Vec3f color(0.6f, 0.5f, 0.4f);
    expect_vec(as<Lambertian>(make_surface_bsdf(material(SurfaceModel::lambertian), color)).albedo(), color);

    const auto schlick = as<RoughConductor>(make_surface_bsdf(material(SurfaceModel::conductor), color));
    EXPECT_FLOAT_EQ(schlick.alpha(), 0.25f);
    EXPECT_FALSE(schlick.fresnel().is_complex());
    expect_vec(schlick.fresnel().f0(), color);

    SurfaceMaterial gold = material(SurfaceModel::conductor);
    gold.metal = "gold";
    const auto au = as<RoughConductor>(make_surface_bsdf(gold, color));
    EXPECT_TRUE(au.fresnel().is_complex());
    EXPECT_NEAR(au.fresnel().eta().x, 0.18299f, 1e-6f);
    gold.metal = "golld";
    try {
        make_surface_bsdf(gold, color);
        ADD_FAILURE() << "an unknown metal must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'gold'"), std::string::npos) << e.what();
    }

    SurfaceMaterial glass = material(SurfaceModel::dielectric);
    glass.ior = 1.33f;
    const auto d = as<RoughDielectric>(make_surface_bsdf(glass, color));
    EXPECT_FLOAT_EQ(d.eta(), 1.33f);
    EXPECT_FLOAT_EQ(d.alpha(), 0.25f);
    expect_vec(d.tint(), color);

    const auto p = as<RoughPlastic>(make_surface_bsdf(material(SurfaceModel::plastic), color));
    expect_vec(p.diffuse(), color);
    EXPECT_FLOAT_EQ(p.eta(), 1.5f);
    EXPECT_FLOAT_EQ(p.alpha(), 0.25f);
}

TEST(BsdfSurface, BlinnPhongMapsToDiffuseSpecular) {
    SurfaceMaterial m = material(SurfaceModel::blinn_phong);  // diffuse 0.8, specular 0.25, shininess 40
    const auto b = as<DiffuseSpecular>(make_surface_bsdf(m, Vec3f(0.5f, 0.6f, 0.7f)));
    expect_vec(b.diffuse(), Vec3f(0.4f, 0.48f, 0.56f));
    expect_vec(b.f0(), Vec3f(0.25f));
    EXPECT_FLOAT_EQ(b.alpha(), std::sqrt(2.f / 42.f));
    EXPECT_FLOAT_EQ(blinn_phong_alpha(0.f), 1.f);
    // rho_d + F0 above 1: both scaled by the largest channel sum (0.9 + 0.5).
    m.diffuse = 0.9f;
    m.specular = 0.5f;
    const auto s = as<DiffuseSpecular>(make_surface_bsdf(m, Vec3f(1.f, 0.5f, 0.2f)));
    expect_vec(s.diffuse(), Vec3f(0.9f, 0.45f, 0.18f) / 1.4f);
    expect_vec(s.f0(), Vec3f(0.5f / 1.4f));
}

TEST(BsdfSurface, PbrMetallicBlendsDiffuseIntoSpecular) {
    SurfaceMaterial m = material(SurfaceModel::pbr);
    const Vec3f color(0.9f, 0.6f, 0.3f);
    m.metallic = 0.f;
    const auto plain = as<DiffuseSpecular>(make_surface_bsdf(m, color));
    expect_vec(plain.diffuse(), color);
    expect_vec(plain.f0(), Vec3f(0.04f));
    EXPECT_FLOAT_EQ(plain.alpha(), 0.25f);
    m.metallic = 0.5f;
    const auto half = as<DiffuseSpecular>(make_surface_bsdf(m, color));
    expect_vec(half.diffuse(), 0.5f * color);
    expect_vec(half.f0(), 0.5f * (Vec3f(0.04f) + color));
    m.metallic = 1.f;
    const auto metal = as<RoughConductor>(make_surface_bsdf(m, color));
    EXPECT_FALSE(metal.fresnel().is_complex());
    expect_vec(metal.fresnel().f0(), color);
    // White with metallic 0: 1 + 0.04 > 1, scaled down.
    m.metallic = 0.f;
    const auto white = as<DiffuseSpecular>(make_surface_bsdf(m, Vec3f(1.f)));
    expect_vec(white.diffuse() + white.f0(), Vec3f(1.f), 1e-6f);
}
