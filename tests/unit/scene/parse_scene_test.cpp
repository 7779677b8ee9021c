// Scene files: defaults, errors with file:line:col and did-you-mean, --set overrides.
#include <gtest/gtest.h>

#include "voxray/scene/render_scene.h"
#include "voxray/scene/scene_desc.h"

using namespace voxray;

namespace {

const char* kMinimal = R"(
[[volume]]
file = "head.nrrd"
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        parse_scene(text, "dir/scene.toml", overrides);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(ParseScene, MinimalSceneGetsTheDocumentedDefaults) {
    SceneDesc s = parse_scene(kMinimal, "dir/scene.toml");
    EXPECT_EQ(s.film.width, 640);
    EXPECT_EQ(s.film.height, 480);
    EXPECT_EQ(s.film.spp, 1);
    ASSERT_EQ(s.volumes.size(), 1u);
    EXPECT_EQ(s.volumes[0].file, "dir/head.nrrd");  // relative to the scene file
    EXPECT_FLOAT_EQ(s.volumes[0].step, 0.5f);
    EXPECT_TRUE(s.volumes[0].shading);
    EXPECT_FALSE(s.volumes[0].opacity.has_value());
    EXPECT_TRUE(s.camera_auto);
}

TEST(ParseScene, UnknownKeyCitesLineColumnAndSuggests) {
    std::string e = error_of("[film]\nwidht = 100\n[[volume]]\nfile = \"a.nrrd\"\n");
    EXPECT_NE(e.find("dir/scene.toml:2:1"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown key 'widht'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'width'?"), std::string::npos) << e;
    e = error_of("[flim]\nwidth = 1\n");
    EXPECT_NE(e.find("did you mean 'film'?"), std::string::npos) << e;
}

TEST(ParseScene, WrongTypesAndBadValuesAreErrorsAtTheValue) {
    std::string e = error_of("[film]\nwidth = \"wide\"\n");
    EXPECT_NE(e.find("scene.toml:2:9"), std::string::npos) << e;
    EXPECT_NE(e.find("expected an integer, got a string"), std::string::npos) << e;
    e = error_of("[[volume]]\nfile = \"a\"\nstep = -1\n");
    EXPECT_NE(e.find("scene.toml:3:8"), std::string::npos) << e;
    EXPECT_NE(e.find("step"), std::string::npos) << e;
    e = error_of("[[volume]]\nfile = \"a\"\ngradient = \"centrl\"\n");
    EXPECT_NE(e.find("did you mean 'central'?"), std::string::npos) << e;
    e = error_of("[[volume]]\nfile = \"a\"\n[volume.opacity]\npoints = [{value = 5, alpha = 0}, {value = 1, alpha = 1}]\n");
    EXPECT_NE(e.find("increase"), std::string::npos) << e;
    e = error_of("[[volume]]\nfile = \"a\"\n[volume.opacity]\npoints = [{value = 0, alpha = 2}, {value = 1}]\n");
    EXPECT_NE(e.find("alpha: must be in [0, 1], got 2"), std::string::npos) << e;
}

TEST(ParseScene, TomlSyntaxErrorsCarryTheirPosition) {
    std::string e = error_of("[film\nwidth = 1\n");
    EXPECT_NE(e.find("dir/scene.toml:1:"), std::string::npos) << e;
}

TEST(ParseScene, EmptySceneSaysWhatIsMissing) {
    // An empty scene parses (programs add in-memory meshes to parsed settings); building it fails.
    try {
        build_scene(parse_scene("", "dir/scene.toml"), std::vector<Volume>{});
        ADD_FAILURE() << "an empty scene must not build";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("dir/scene.toml:1:1: the scene has nothing to render: add a [[volume]]"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_NE(error_of("[[volume]]\nname = \"x\"\n").find("needs a file"), std::string::npos);
}

TEST(ParseScene, SetOverridesAnyKeyAndIsValidatedLikeTheFile) {
    SceneDesc s = parse_scene(kMinimal, "dir/scene.toml",
                              {"film.width=1024", "volume.step=0.25", "volume.0.shading=false", "camera.fov=40",
                               "volume.file=other.nrrd"});
    EXPECT_EQ(s.film.width, 1024);
    EXPECT_FLOAT_EQ(s.volumes[0].step, 0.25f);
    EXPECT_FALSE(s.volumes[0].shading);
    EXPECT_DOUBLE_EQ(s.camera.fov_deg, 40.0);
    EXPECT_EQ(s.volumes[0].file, "dir/other.nrrd");  // unquoted string values are accepted
    std::string e = error_of(kMinimal, {"film.width=wide"});
    EXPECT_NE(e.find("--set film.width=wide"), std::string::npos) << e;
    EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
    e = error_of(kMinimal, {"film.widht=3"});
    EXPECT_NE(e.find("did you mean 'width'?"), std::string::npos) << e;
    e = error_of(kMinimal, {"film.width"});
    EXPECT_NE(e.find("key.path=value"), std::string::npos) << e;
    e = error_of(kMinimal, {"volume.3.step=1"});
    EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(ParseScene, DefaultSceneParses) {
    SceneDesc s = parse_scene(default_scene_text(), "<default scene>");
    ASSERT_EQ(s.volumes.size(), 1u);
    EXPECT_TRUE(s.volumes[0].phantom.has_value());
    EXPECT_TRUE(s.volumes[0].opacity.has_value());
    EXPECT_GE(s.lights.size(), 1u);
}

TEST(ParseScene, DicomSeriesAndResampleKeys) {
    SceneDesc s = parse_scene("[[volume]]\nfile = \"ct\"\nseries = 2\ndicom_resample = true\n", "dir/scene.toml");
    ASSERT_EQ(s.volumes.size(), 1u);
    EXPECT_EQ(s.volumes[0].dicom_series, "2");
    EXPECT_TRUE(s.volumes[0].dicom_resample);
    s = parse_scene("[[volume]]\nfile = \"ct\"\nseries = \"1.2.840.1\"\n", "dir/scene.toml");
    EXPECT_EQ(s.volumes[0].dicom_series, "1.2.840.1");
    EXPECT_FALSE(s.volumes[0].dicom_resample);
    EXPECT_NE(error_of("[[volume]]\nfile = \"ct\"\nseries = 0\n").find("series"), std::string::npos);
}
