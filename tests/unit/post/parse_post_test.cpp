// [[post]] tables -> PostStep: defaults, every filter's keys, and errors at file:line:col with a
// did-you-mean.
#include <gtest/gtest.h>

#include "voxray/post/parse_post.h"

using namespace voxray;

namespace {

PostStep parse(const std::string& text) {
    toml::table t = toml::parse(std::string_view(text), std::string_view("scene.toml"));
    return parse_post_step(t, "scene.toml", "[[post]] #1");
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

TEST(PostParse, DefaultsAreDisplaySpaceAnd3x3) {
    const PostStep s = parse(R"(filter = "smooth")");
    EXPECT_EQ(s.kind, PostStep::Kind::smooth);
    EXPECT_EQ(s.space, PostStep::Space::display);
    EXPECT_EQ(s.size, 3);
    EXPECT_EQ(s.smooth, PostStep::SmoothKernel::box);
    const PostStep bc = parse(R"(filter = "brightness_contrast")");
    EXPECT_DOUBLE_EQ(bc.brightness, 0.0);
    EXPECT_DOUBLE_EQ(bc.contrast, 1.0);
}

TEST(PostParse, ReadsEveryFiltersKeys) {
    PostStep s = parse(R"(filter = "brightness_contrast"
brightness = -0.2
contrast = 1.5
space = "linear")");
    EXPECT_DOUBLE_EQ(s.brightness, -0.2);
    EXPECT_DOUBLE_EQ(s.contrast, 1.5);
    EXPECT_EQ(s.space, PostStep::Space::linear);
    s = parse(R"(filter = "smooth"
size = 7
kernel = "gaussian")");
    EXPECT_EQ(s.size, 7);
    EXPECT_EQ(s.smooth, PostStep::SmoothKernel::binomial);
    s = parse(R"(filter = "sharpen"
size = 5
amount = 2)");
    EXPECT_EQ(s.size, 5);
    EXPECT_DOUBLE_EQ(s.amount, 2.0);
    s = parse(R"(filter = "edges"
method = "laplacian")");
    EXPECT_EQ(s.edges, PostStep::EdgeMethod::laplacian);
    s = parse(R"(filter = "emboss"
direction = "se")");
    EXPECT_EQ(s.direction, PostStep::Direction::se);
    s = parse(R"(filter = "median"
size = 5)");
    EXPECT_EQ(s.kind, PostStep::Kind::median);
    EXPECT_EQ(s.size, 5);
}

TEST(PostParse, ErrorsCiteTheValueAndSuggest) {
    std::string e = error_of(R"(filter = "edgse")");
    EXPECT_NE(e.find("scene.toml:1:10: [[post]] #1 filter: unknown value \"edgse\""), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'edges'?"), std::string::npos) << e;
    e = error_of("filter = \"smooth\"\nsize = 4");
    EXPECT_NE(e.find("scene.toml:2:8:"), std::string::npos) << e;
    EXPECT_NE(e.find("must be 3, 5 or 7"), std::string::npos) << e;
    e = error_of("filter = \"smooth\"\nsize = 9");
    EXPECT_NE(e.find("must be in [3, 7]"), std::string::npos) << e;
    // A key of another filter is an unknown key here.
    e = error_of("filter = \"median\"\namount = 2");
    EXPECT_NE(e.find("scene.toml:2:1: [[post]] #1 (median): unknown key 'amount'"), std::string::npos) << e;
    e = error_of("filter = \"smooth\"\nsise = 5");
    EXPECT_NE(e.find("did you mean 'size'?"), std::string::npos) << e;
    e = error_of(R"(size = 5)");
    EXPECT_NE(e.find("filter is required"), std::string::npos) << e;
    e = error_of("filter = \"brightness_contrast\"\ncontrast = -1");
    EXPECT_NE(e.find("contrast: must be in [0, 100]"), std::string::npos) << e;
    e = error_of("filter = \"smooth\"\nspace = \"lineal\"");
    EXPECT_NE(e.find("did you mean 'linear'?"), std::string::npos) << e;
}

TEST(PostParse, DenoiseDefaultsKeysAndErrors) {
    PostStep s = parse(R"(filter = "denoise")");
    EXPECT_EQ(s.kind, PostStep::Kind::denoise);
    EXPECT_EQ(s.space, PostStep::Space::linear);
    EXPECT_EQ(s.denoise.iterations, 5);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_luminance, 4.0);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_normal, 0.6);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_albedo, 0.3);
    EXPECT_FALSE(s.denoise.demodulate);
    s = parse(R"(filter = "denoise"
iterations = 3
sigma_luminance = 2
sigma_normal = 0.5
sigma_albedo = 0.2
demodulate = true)");
    EXPECT_EQ(s.denoise.iterations, 3);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_luminance, 2.0);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_normal, 0.5);
    EXPECT_DOUBLE_EQ(s.denoise.sigma_albedo, 0.2);
    EXPECT_TRUE(s.denoise.demodulate);
    std::string e = error_of("filter = \"denoise\"\nsigma_normals = 0.5");
    EXPECT_NE(e.find("scene.toml:2:1: [[post]] #1 (denoise): unknown key 'sigma_normals'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'sigma_normal'?"), std::string::npos) << e;
    // The denoiser works on linear values only: no space key.
    e = error_of("filter = \"denoise\"\nspace = \"linear\"");
    EXPECT_NE(e.find("unknown key 'space'"), std::string::npos) << e;
    e = error_of("filter = \"denoise\"\niterations = 11");
    EXPECT_NE(e.find("iterations: must be in [1, 10]"), std::string::npos) << e;
    e = error_of(R"(filter = "denoize")");
    EXPECT_NE(e.find("did you mean 'denoise'?"), std::string::npos) << e;
}
