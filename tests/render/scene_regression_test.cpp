// Image regression of the example scenes against reference/<scene>.exr.
//
// Metric and tolerance (reference/README.md): each scene is rendered at the reference's size and
// compared over scene-linear RGBA; it passes when RMSE <= 0.002 and at most 0.1 % of pixels
// differ by more than 0.02 in any channel. These renders are deterministic (fixed seed, no
// dependence on the thread count), so the tolerance only absorbs floating-point differences
// between compilers and CPUs; a real change of method shows up far above it. On failure the
// rendered image and a diff are written beside the test binary and the figures printed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "image_compare.h"
#include "voxray/integrator/render.h"
#include "voxray/post/apply_post.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;
namespace fs = std::filesystem;

namespace {

struct SceneCase {
    const char* scene;        // under scenes/
    bool needs_shared_data;   // uses ../shared/data, absent from a user's fresh clone
};

const SceneCase kScenes[] = {
    {"default.toml", false}, {"sphere-ortho.toml", false}, {"torus-lights.toml", false},
    {"marschner-lobb.toml", false}, {"csg-plate.toml", false}, {"hybrid.toml", false},
    {"voxelized-sphere.toml", false}, {"colour-ramp.toml", false}, {"adaptive-dvr.toml", false}, {"post-edges.toml", false}, {"focus-context.toml", false}, {"multifield.toml", false}, {"ct-head.toml", true}, {"cranium-hybrid.toml", true},
};

std::string source_dir() { return VOXRAY_SOURCE_DIR; }

// Lets gtest print a case by its scene name rather than its bytes.
[[maybe_unused]] void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.scene; }

class SceneRegression : public ::testing::TestWithParam<SceneCase> {};

}  // namespace

TEST_P(SceneRegression, MatchesReference) {
    const SceneCase& c = GetParam();
    const std::string scene_path = source_dir() + "/scenes/" + c.scene;
    const std::string stem = fs::path(c.scene).stem().string();
    const std::string ref_path = source_dir() + "/reference/" + stem + ".exr";
    if (c.needs_shared_data && !fs::exists(source_dir() + "/../shared/data"))
        GTEST_SKIP() << c.scene << " needs ../shared/data, which is not here";
    ASSERT_TRUE(fs::exists(ref_path)) << "missing reference " << ref_path << " (scripts/make-references.sh)";
    const test_images::LinearImage ref = test_images::read_exr(ref_path);

    SceneDesc desc = load_scene_file(scene_path, {"film.width=" + std::to_string(ref.width),
                                                  "film.height=" + std::to_string(ref.height)});
    RenderScene scene = build_scene(desc);
    Film film(ref.width, ref.height, AovSet{});
    RenderOptions opts;
    opts.quiet = true;
    render(scene, film, opts);
    apply_post(desc.post, film);  // as voxray render does before writing
    test_images::LinearImage got{film.width(), film.height(), film.rgba};

    const test_images::ImageDifference d = test_images::compare(got, ref, 0.02);
    const bool ok = d.rmse <= 0.002 && d.frac_over <= 0.001;
    if (!ok) {
        test_images::write_exr(got, stem + ".rendered.exr");
        test_images::write_exr(test_images::difference_image(got, ref), stem + ".diff.exr");
    }
    EXPECT_TRUE(ok) << c.scene << ": " << d.describe() << " (tolerance RMSE 0.002, 0.1% over 0.02); wrote "
                    << stem << ".rendered.exr and " << stem << ".diff.exr in " << fs::current_path().string();
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, SceneRegression, ::testing::ValuesIn(kScenes),
                         [](const auto& info) {
                             std::string n = fs::path(info.param.scene).stem().string();
                             for (char& ch : n) if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

TEST(SceneRegression, DefaultSceneFileIsTheEmbeddedOne) {
    // scenes/default.toml is what the binary embeds; a stale build would differ.
    std::ifstream in(source_dir() + "/scenes/default.toml");
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), default_scene_text());
}
