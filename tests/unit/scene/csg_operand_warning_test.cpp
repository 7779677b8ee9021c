// A broken mesh operand (an open box) in a CSG solid: the scene builds and renders, and the
// build warnings name the solid, the operand and what is wrong with it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray {
namespace {

// The unit cube [0,1]^3 as 12 outward triangles, without the two of the +z face when `open`.
void write_cube_stl(const std::filesystem::path& path, bool open) {
    const float q[6][4][3] = {
        {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
        {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
        {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
    std::ofstream f(path);
    f << "solid cube\n";
    for (int face = 0; face < 6; ++face) {
        if (open && face == 1) continue;
        for (const int* tri : {(const int[]){0, 1, 2}, (const int[]){0, 2, 3}}) {
            f << " facet normal 0 0 0\n  outer loop\n";
            for (int c = 0; c < 3; ++c)
                f << "   vertex " << q[face][tri[c]][0] << " " << q[face][tri[c]][1] << " " << q[face][tri[c]][2] << "\n";
            f << "  endloop\n endfacet\n";
        }
    }
    f << "endsolid cube\n";
}

std::string scene_with_operand(const std::string& file) {
    return R"(
[film]
width = 16
height = 16
[camera]
position = [0.5, 0.5, 5]
look_at = [0.5, 0.5, 0.5]
up = [0, 1, 0]
[[csg]]
name = "plate"
[csg.tree]
op = "difference"
children = [{ primitive = "box", min = [-1, -1, 0.25], max = [2, 2, 0.75] }, { mesh = ")" +
           file + R"(", units = "mm" }]
)";
}

TEST(CsgOperandWarning, OpenOperandIsNamedAndStillRenders) {
    const auto dir = std::filesystem::temp_directory_path() / "voxray-csg-operand";
    std::filesystem::create_directories(dir);
    write_cube_stl(dir / "open.stl", true);
    write_cube_stl(dir / "closed.stl", false);

    const SceneDesc good = parse_scene(scene_with_operand((dir / "closed.stl").string()), "good.toml");
    EXPECT_TRUE(build_scene(good, VolumeReadOptions{}).warnings.empty());

    const SceneDesc bad = parse_scene(scene_with_operand((dir / "open.stl").string()), "bad.toml");
    RenderScene scene = build_scene(bad, VolumeReadOptions{});
    ASSERT_EQ(scene.warnings.size(), 1u);
    const std::string& w = scene.warnings[0];
    std::printf("warning: %s\n", w.c_str());
    EXPECT_NE(w.find("CSG solid 'plate'"), std::string::npos) << w;
    EXPECT_NE(w.find("mesh operand 1"), std::string::npos) << w;
    EXPECT_NE(w.find("open.stl"), std::string::npos) << w;
    EXPECT_NE(w.find("in 1 hole"), std::string::npos) << w;

    Film film(16, 16, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    // The plate's rim, outside the unit square, is well defined whatever the operand: covered.
    EXPECT_GT(film.rgba[film.pixel_index(0, 0)].a, 0.99f);
    std::filesystem::remove_all(dir);
}

// OpenSCAD's booleans stop with an assertion on these files (its issue 1580); voxray renders
// what is well defined and names the defects. Real files from ../shared/data, skipped without it.
TEST(CsgOperandWarning, OpenScadDefectiveFilesDoNotAbort) {
    const std::string dir = std::string(VOXRAY_SOURCE_DIR) + "/../shared/data/meshes/";
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << "needs ../shared/data";
    const struct {
        const char* file;
        const char* expected;
    } cases[] = {{"openscad_issue1580-back-to-back.stl", "non-manifold"},
                 {"assimp_sphereWithHole.stl", "hole"}};
    for (const auto& c : cases) {
        const SceneDesc desc = parse_scene(scene_with_operand(dir + c.file), "shared.toml");
        RenderScene scene = build_scene(desc, VolumeReadOptions{});
        ASSERT_FALSE(scene.warnings.empty()) << c.file;
        EXPECT_NE(scene.warnings.back().find(c.expected), std::string::npos) << scene.warnings.back();
        std::printf("%s: %s\n", c.file, scene.warnings.back().c_str());
        Film film(16, 16, AovSet{});
        RenderOptions o;
        o.quiet = true;
        EXPECT_NO_THROW(render(scene, film, o));
    }
}

}  // namespace
}  // namespace voxray
