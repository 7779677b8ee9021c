// The sampling keys of a [[volume]] table: every name, the booleans, and the errors.
#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/volume/parse_sampling.h"

using namespace voxray;

namespace {

SamplingDesc parse(const std::string& text) {
    const toml::table t = toml::parse(text);
    scene::TableReader r(t, "scene.toml", "[[volume]]", sampling_keys());
    SamplingDesc d = parse_sampling_desc(r);
    r.finish();
    return d;
}

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ParseSampling, EveryNameParses) {
    for (const std::string& n : reconstruction_names())
        EXPECT_EQ(name_of(parse("reconstruction = \"" + n + "\"").reconstruction), n);
    for (const std::string& n : gradient_estimator_names())
        EXPECT_EQ(name_of(parse("gradient = \"" + n + "\"").gradient), n);
    const SamplingDesc d = parse("reconstruction = \"tricubic-bspline\"\nprefilter = true\ngradient = \"sobel\"\ngradient_cache = true\n");
    EXPECT_EQ(d.reconstruction, Reconstruction::tricubic_bspline);
    EXPECT_TRUE(d.prefilter);
    EXPECT_EQ(d.gradient, GradientEstimator::sobel);
    EXPECT_TRUE(d.gradient_cache);
    const SamplingDesc defaults = parse("");
    EXPECT_EQ(defaults.reconstruction, Reconstruction::trilinear);
    EXPECT_EQ(defaults.gradient, GradientEstimator::central);
    EXPECT_FALSE(defaults.prefilter || defaults.gradient_cache);
}

TEST(ParseSampling, UnknownNamesGetDidYouMean) {
    std::string e = error_of("reconstruction = \"catmul-rom\"\n");
    EXPECT_NE(e.find("did you mean 'catmull-rom'?"), std::string::npos) << e;
    e = error_of("gradient = \"sobol\"\n");
    EXPECT_NE(e.find("did you mean 'sobel'?"), std::string::npos) << e;
}

TEST(ParseSampling, FilterGradientCannotBeCached) {
    const std::string e = error_of("gradient = \"filter\"\ngradient_cache = true\n");
    EXPECT_NE(e.find("scene.toml:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("gradient_cache"), std::string::npos) << e;
    EXPECT_NE(e.find("filter"), std::string::npos) << e;
}

TEST(ParseSampling, PrefilterNeedsTheBSpline) {
    const std::string e = error_of("reconstruction = \"catmull-rom\"\nprefilter = true\n");
    EXPECT_NE(e.find("tricubic-bspline"), std::string::npos) << e;
    EXPECT_EQ(error_of("reconstruction = \"tricubic-bspline\"\nprefilter = true\n"), "");
}
