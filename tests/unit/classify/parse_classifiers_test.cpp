// [volume.opacity] scene keys: one table per method, errors name the method's own keys.
#include <gtest/gtest.h>

#include <string>

#include "voxray/classify/parse_classifiers.h"
#include "voxray/core/error.h"

using namespace voxray;

namespace {

OpacityClassifier parse(const std::string& text) {
    toml::table t = toml::parse(std::string_view(text), std::string_view("scene.toml"));
    return parse_opacity_classifier(t, "scene.toml");
}

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ParseOpacity, LinearIsTheDefaultMethod) {
    OpacityClassifier c = parse("points = [{value = 0, alpha = 0}, {value = 10, alpha = 1}]");
    EXPECT_TRUE(std::holds_alternative<LinearOpacityClassifier>(c.variant()));
    EXPECT_FLOAT_EQ(c(5.f, 0.f), 0.5f);
}

TEST(ParseOpacity, LevoyIsovalue) {
    OpacityClassifier c = parse(R"(method = "levoy-isovalue"
isovalues = [{value = 100, alpha = 0.5, thickness = 2}, {value = 200}])");
    const auto& iso = std::get<LevoyIsovalueClassifier>(c.variant());
    ASSERT_EQ(iso.isovalues().size(), 2u);
    EXPECT_FLOAT_EQ(iso.isovalues()[0].thickness, 2.f);
    EXPECT_FLOAT_EQ(iso.isovalues()[1].alpha, 1.f);     // default alpha
    EXPECT_FLOAT_EQ(iso.isovalues()[1].thickness, 1.f);  // default thickness
    EXPECT_NE(error_of(R"(method = "levoy-isovalue"
isovalues = [{value = 1, thickness = 0}])").find("thickness"), std::string::npos);
}

TEST(ParseOpacity, LevoyBoundary) {
    OpacityClassifier c = parse(R"(method = "levoy-boundary"
h = 0.5
points = [{value = 0, alpha = 0}, {value = 100, alpha = 1}])");
    EXPECT_FLOAT_EQ(c(50.f, 0.25f), 0.25f);
    EXPECT_FLOAT_EQ(std::get<LevoyBoundaryClassifier>(c.variant()).h(), 0.5f);
    EXPECT_NE(error_of(R"(method = "levoy-boundary"
h = 0
points = [{value = 0}, {value = 1}])").find("h"), std::string::npos);
}

TEST(ParseOpacity, Tf1dWithClamp) {
    OpacityClassifier c = parse(R"(method = "tf1d"
outside = "clamp"
points = [{value = 0, alpha = 0.1}, {value = 10, alpha = 0.3}, {value = 10, alpha = 0.9}])");
    EXPECT_FLOAT_EQ(c(-5.f, 0.f), 0.1f);
    EXPECT_FLOAT_EQ(c(10.f, 0.f), 0.9f);
    EXPECT_FLOAT_EQ(c(50.f, 0.f), 0.9f);
}

TEST(ParseOpacity, Tf2dBoxAndTriangle) {
    OpacityClassifier c = parse(R"(method = "tf2d"
widgets = [{shape = "box", value = [100, 200], gradient = [0.5, 1], alpha = 0.4},
           {shape = "triangle", value = 50, half_width = 20, alpha = 0.8, soft = 1}])");
    EXPECT_TRUE(c.needs_gradient());
    EXPECT_FLOAT_EQ(c(150.f, 0.7f), 0.4f);
    EXPECT_FLOAT_EQ(c(150.f, 0.3f), 0.f);
    EXPECT_FLOAT_EQ(c(55.f, 0.5f), 0.4f);  // tent: 0.8 (1 - 5/10)
}

TEST(ParseOpacity, UnknownKeysAreCheckedAgainstTheChosenMethod) {
    // `h` belongs to levoy-boundary, not to linear.
    EXPECT_NE(error_of(R"(points = [{value = 0}, {value = 1}]
h = 1)").find("h"), std::string::npos);
    const std::string e = error_of(R"(method = "levoy-boundary"
hh = 1
points = [{value = 0}, {value = 1}])");
    EXPECT_NE(e.find("hh"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean"), std::string::npos) << e;
    const std::string m = error_of(R"(method = "levoy-isovalu")");
    EXPECT_NE(m.find("levoy-isovalue"), std::string::npos) << m;
    const std::string w = error_of(R"(method = "tf2d"
widgets = [{shape = "triangle", value = 1, half_width = 1, vale = 2}])");
    EXPECT_NE(w.find("vale"), std::string::npos) << w;
    EXPECT_NE(w.find("scene.toml:2"), std::string::npos) << w;
    EXPECT_NE(error_of(R"(method = "tf2d"
widgets = [{shape = "box", value = [0, 1], half_width = 1}])").find("half_width"), std::string::npos);
}
