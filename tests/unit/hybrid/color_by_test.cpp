// Per-vertex scalar colouring: a quad whose scalar runs from -1 (left) to +1 (right), lit by an
// ambient light only (material ambient 1, no diffuse or specular), so every pixel is exactly the
// colour map at the interpolated scalar -- checked against color_for at the pixel's x.
#include <gtest/gtest.h>

#include <filesystem>

#include "voxray/integrator/render.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kScene = R"(
[film]
width = 40
height = 8
[camera]
projection = "orthographic"
position = [0, 0, 10]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 0.4
[[light]]
type = "ambient"
intensity = 1
)";

TEST(ColorBy, PixelsFollowTheMapAtTheInterpolatedScalar) {
    SceneDesc desc = parse_scene(kScene, "color-by.toml");
    auto quad = std::make_shared<TriangleMesh>();
    quad->positions = {{-1.f, -1.f, 0.f}, {1.f, -1.f, 0.f}, {1.f, 1.f, 0.f}, {-1.f, 1.f, 0.f}};
    quad->triangles = {{0, 1, 2}, {0, 2, 3}};
    MeshDesc m;
    m.name = "quad";
    m.file = "<memory>";
    m.mesh = quad;
    m.vertex_scalar = std::make_shared<std::vector<float>>(std::vector<float>{-1.f, 1.f, 1.f, -1.f});
    m.material.ambient = 1.f, m.material.diffuse = 0.f, m.material.specular = 0.f;
    ColorByDesc c;
    c.scalar = "x";
    c.lo = -1.f, c.hi = 1.f;
    c.band = 0.1f;
    m.color_by = c;
    desc.meshes.push_back(m);
    RenderScene scene = build_scene(desc, std::vector<Volume>{});
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    // The view is 0.4 high and 2 wide at 40 x 8 pixels: pixel x covers world x in
    // [-1 + 0.05 x, -1 + 0.05 (x + 1)]; its centre is where the single sample lands.
    float max_err = 0.f;
    int band_pixels = 0;
    for (int x = 0; x < film.width(); ++x) {
        const float wx = -1.f + 0.05f * (float(x) + 0.5f);
        const Vec3f want = color_for(c, wx);
        const Vec4f got = film.rgba[film.pixel_index(x, 4)];
        max_err = std::max(max_err, glm::length(Vec3f(got) - want));
        band_pixels += std::abs(wx) <= 0.1f;
    }
    std::printf("color_by: max colour error %.2e over %d pixels (%d in the tolerance band)\n", max_err, film.width(),
                band_pixels);
    EXPECT_LT(max_err, 1e-4f);
    EXPECT_EQ(band_pixels, 4);
    // The ends are the map's ends; the band is its own colour.
    EXPECT_LT(glm::length(Vec3f(film.rgba[film.pixel_index(20, 4)]) - c.band_color), 1e-4f);
    EXPECT_GT(film.rgba[film.pixel_index(0, 4)].b, film.rgba[film.pixel_index(0, 4)].r);   // cool
    EXPECT_GT(film.rgba[film.pixel_index(39, 4)].r, film.rgba[film.pixel_index(39, 4)].b); // warm
}

TEST(ColorBy, ScalarCountMustMatchTheVertices) {
    SceneDesc desc = parse_scene(kScene, "color-by.toml");
    auto tri = std::make_shared<TriangleMesh>();
    tri->positions = {{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}};
    tri->triangles = {{0, 1, 2}};
    MeshDesc m;
    m.name = "tri";
    m.mesh = tri;
    m.vertex_scalar = std::make_shared<std::vector<float>>(std::vector<float>{0.f, 1.f});
    m.color_by = ColorByDesc{};
    m.color_by->scalar = "s";
    desc.meshes.push_back(m);
    try {
        build_scene(desc, std::vector<Volume>{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("2 values of 's' for 3 vertices"), std::string::npos) << e.what();
    }
}

// The same quad from a PLY file whose vertex property "deviation" the scene names in [mesh.color_by].
TEST(ColorBy, FromAPlyVertexPropertyInTheScene) {
    const auto dir = std::filesystem::temp_directory_path() / "voxray-color-by";
    std::filesystem::create_directories(dir);
    TriangleMesh quad;
    quad.positions = {{-1.f, -1.f, 0.f}, {1.f, -1.f, 0.f}, {1.f, 1.f, 0.f}, {-1.f, 1.f, 0.f}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    write_mesh(quad, (dir / "quad.ply").string(), {VertexScalar{"deviation", {-1.f, 1.f, 1.f, -1.f}}});
    const std::string text = std::string(kScene) + R"(
[[mesh]]
file = "quad.ply"
material = { ambient = 1, diffuse = 0, specular = 0 }
color_by = { scalar = "deviation", map = "viridis", range = [-1, 1] }
)";
    SceneDesc desc = parse_scene(text, (dir / "scene.toml").string());
    RenderScene scene = build_scene(desc, std::vector<Volume>{});
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    ColorByDesc c;
    c.map = ColorMapKind::viridis;
    float max_err = 0.f;
    for (int x = 0; x < film.width(); ++x)
        max_err = std::max(max_err, glm::length(Vec3f(film.rgba[film.pixel_index(x, 4)]) -
                                                color_for(c, -1.f + 0.05f * (float(x) + 0.5f))));
    EXPECT_LT(max_err, 1e-4f);
    // A name the file does not have: did you mean.
    const std::string typo = std::string(kScene) + "[[mesh]]\nfile = \"quad.ply\"\ncolor_by = { scalar = \"deviaton\" }\n";
    try {
        build_scene(parse_scene(typo, (dir / "scene.toml").string()), std::vector<Volume>{});
        ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("color_by scalar 'deviaton' is not a vertex property of"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("did you mean 'deviation'"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(ColorMap, EndsAndNoData) {
    ColorByDesc c;
    const Vec3f lo = color_map_srgb(ColorMapKind::cool_warm, 0.f), hi = color_map_srgb(ColorMapKind::cool_warm, 1.f);
    EXPECT_NEAR(lo.b, 0.7537f, 1e-4f);
    EXPECT_NEAR(hi.r, 0.7057f, 1e-4f);
    EXPECT_EQ(color_for(c, std::nanf("")), c.no_data_color);
    // Clamped outside the range.
    EXPECT_EQ(color_for(c, -5.f), color_for(c, -1.f));
}

}  // namespace
