// make_path_lights: each scene light becomes the path-tracer light light.h describes, ambient
// and uniform environments add up into one environment (last), a second map is an Error at its
// table, and bad parameters are Errors at the light's table.
#include <gtest/gtest.h>

#include <string>

#include "lights_test_util.h"
#include "voxray/shading/lights/make_path_lights.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

Light light(LightType type, int line) {
    Light l;
    l.type = type;
    l.loc = SourceLoc{"scene.toml", line, 1};
    return l;
}

std::string build_error(const std::vector<Light>& lights) {
    try {
        make_path_lights(lights, Vec3f(0, 0, -1));
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
}

}  // namespace

TEST(LightBuild, EachTypeAsLightHDescribes) {
    Light head = light(LightType::directional, 1);
    head.headlight = true;
    head.intensity = 2.f;
    Light sun = light(LightType::directional, 2);
    sun.direction = Vec3f(0, 0, -1);
    sun.angular_radius = 0.01f;
    Light point = light(LightType::point, 3);
    point.position = Vec3f(0, 0, 1000);
    Light sphere = light(LightType::sphere, 4);
    sphere.radius = 10.f;
    Light rect = light(LightType::rect, 5);
    rect.edge_u = Vec3f(10, 0, 0);
    rect.edge_v = Vec3f(0, 10, 0);
    Light ambient = light(LightType::ambient, 6);
    ambient.intensity = 0.25f;
    Light sky = light(LightType::environment, 7);
    sky.color = Vec3f(0.5f, 1.f, 1.f);

    const Vec3f forward = glm::normalize(Vec3f(1, 1, 0));
    const auto lights = make_path_lights({head, ambient, sun, point, sphere, sky, rect}, forward);
    ASSERT_EQ(lights.size(), 6u);
    const auto* h = lights[0].get<DirectionalLight>();
    ASSERT_TRUE(h);
    EXPECT_NEAR(glm::dot(h->to_light(), -forward), 1.f, 1e-6);  // the headlight shines along the view
    EXPECT_EQ(h->irradiance(), Vec3f(2.f));
    EXPECT_TRUE(lights[0].is_delta());
    ASSERT_TRUE(lights[1].get<DirectionalLight>());
    EXPECT_FALSE(lights[1].is_delta());
    EXPECT_TRUE(lights[2].get<PointLight>());
    EXPECT_TRUE(lights[3].get<SphereLight>());
    EXPECT_TRUE(lights[4].get<RectLight>());
    // Ambient 0.25 plus the uniform sky (0.5, 1, 1), one environment at the end.
    const auto* env = lights[5].get<EnvironmentLight>();
    ASSERT_TRUE(env);
    EXPECT_EQ(env->uniform_radiance(), Vec3f(0.75f, 1.25f, 1.25f));
    EXPECT_EQ(env->map(), nullptr);
}

TEST(LightBuild, SecondMapIsAnErrorAtItsTable) {
    ScratchDir dir;
    const std::string a = dir.file("a.exr"), b = dir.file("b.exr");
    write_float_image(a, 4, 2, std::vector<float>(24, 1.f));
    write_float_image(b, 4, 2, std::vector<float>(24, 2.f));
    Light first = light(LightType::environment, 10), second = light(LightType::environment, 20);
    first.file = a;
    second.file = b;
    const std::string m = build_error({first, second});
    EXPECT_NE(m.find("scene.toml:20:1"), std::string::npos) << m;
    EXPECT_NE(m.find("b.exr"), std::string::npos) << m;
    EXPECT_NE(m.find("scene.toml:10:1"), std::string::npos) << "names the first: " << m;
    // One map plus ambient: one environment with both parts.
    Light ambient = light(LightType::ambient, 30);
    ambient.intensity = 0.1f;
    first.rotation_deg = 45.f;
    const auto lights = make_path_lights({ambient, first}, Vec3f(0, 0, -1));
    ASSERT_EQ(lights.size(), 1u);
    const auto* env = lights[0].get<EnvironmentLight>();
    ASSERT_TRUE(env && env->map());
    EXPECT_EQ(env->uniform_radiance(), Vec3f(0.1f));
    EXPECT_EQ(env->rotation_deg(), 45.f);
    EXPECT_NEAR(lights[0].emitted(Vec3f(0.f), Vec3f(0, 1, 0)).x, 1.1f, 1e-6);
    EXPECT_NEAR(env->map_probability(), 1.f / 1.1f, 1e-6);
}

TEST(LightBuild, BadParametersAreErrorsAtTheLight) {
    Light sphere = light(LightType::sphere, 41);
    EXPECT_NE(build_error({sphere}).find("scene.toml:41:1: sphere light radius is 0"), std::string::npos);
    Light rect = light(LightType::rect, 42);
    rect.edge_u = Vec3f(1, 0, 0);
    rect.edge_v = Vec3f(2, 0, 0);
    EXPECT_NE(build_error({rect}).find("scene.toml:42:1: rect light edges"), std::string::npos);
    Light sun = light(LightType::directional, 43);
    sun.angular_radius = 2.f;
    EXPECT_NE(build_error({sun}).find("scene.toml:43:1: angular_radius is 2"), std::string::npos);
    Light dark = light(LightType::point, 44);
    dark.intensity = -1.f;
    EXPECT_NE(build_error({dark}).find("scene.toml:44:1: light colour x intensity"), std::string::npos);
    Light nowhere = light(LightType::directional, 45);
    nowhere.direction = Vec3f(0.f);
    EXPECT_NE(build_error({nowhere}).find("scene.toml:45:1: directional light direction"), std::string::npos);
}
