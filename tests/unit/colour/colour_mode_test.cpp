// film.colour = "xyz" against "rgb" (issue 6): with white lights everything the renderer does to
// colour is linear -- material interpolation, shading by scalar light, compositing of the volume
// and translucent surfaces, the background -- so computing in CIE XYZ and converting the film
// back must give the rgb image to float precision. With a coloured light the product material x
// light is taken in another basis, so the images must differ: the comparison sees the mode.
#include <gtest/gtest.h>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kScene = R"(
[film]
width = 48
height = 36
background = [0.1, 0.2, 0.3]
colour = "%s"
[camera]
position = [60, -70, 50]
look_at = [0, 0, 0]
[render]
shadows = true
[[volume]]
phantom = { kind = "sphere", dims = 40, blur = 1.5 }
step = 0.5
[volume.opacity]
points = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]
[volume.material]
points = [{ value = 0, color = [0.9, 0.3, 0.1] }, { value = 255, color = [0.2, 0.5, 0.95], specular = 0.5 }]
[[csg]]
name = "box"
material = { color = [0.3, 0.9, 0.4], opacity = 0.4, specular = 0.3 }
tree = { primitive = "box", min = [-5, -25, -5], max = [25, 5, 8] }
[[light]]
type = "directional"
direction = [0.3, 0.6, -0.7]
intensity = 0.8
color = %s
[[light]]
type = "point"
position = [40, -20, 60]
intensity = 0.4
[[light]]
type = "ambient"
intensity = 0.3
)";

Film render_in(const char* mode, const char* light_colour) {
    std::string text = kScene;
    text.replace(text.find("%s"), 2, mode);
    text.replace(text.find("%s"), 2, light_colour);
    const SceneDesc desc = parse_scene(text, "colour.toml");
    RenderScene scene = build_scene(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

float max_difference(const Film& a, const Film& b, float* max_value = nullptr) {
    float d = 0.f, m = 0.f;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 4; ++c) {
            d = std::max(d, std::abs(a.rgba[i][c] - b.rgba[i][c]));
            m = std::max(m, a.rgba[i][c]);
        }
    if (max_value) *max_value = m;
    return d;
}

TEST(ColourMode, XyzEqualsRgbUnderWhiteLights) {
    const Film rgb = render_in("rgb", "1"), xyz = render_in("xyz", "1");
    float brightest = 0.f;
    const float d = max_difference(rgb, xyz, &brightest);
    std::printf("white lights: rgb vs xyz max |difference| %.3g (brightest channel %.3g)\n", d, brightest);
    EXPECT_GT(brightest, 0.2f);  // something was rendered
    EXPECT_LT(d, 2e-5f);
}

TEST(ColourMode, ColouredLightsShowTheBasis) {
    const Film rgb = render_in("rgb", "[1.0, 0.6, 0.3]"), xyz = render_in("xyz", "[1.0, 0.6, 0.3]");
    const float d = max_difference(rgb, xyz);
    std::printf("coloured light: rgb vs xyz max |difference| %.3g\n", d);
    EXPECT_GT(d, 1e-3f);
}

TEST(ColourMode, MaterialsAreHeldInXyz) {
    std::string text = kScene;
    text.replace(text.find("%s"), 2, "xyz");
    text.replace(text.find("%s"), 2, "1");
    const RenderScene scene = build_scene(parse_scene(text, "colour.toml"));
    // Normalised XYZ of Rec.709 (0.9, 0.3, 0.1): M * c / (M * 1), M of IEC 61966-2-1.
    const Vec3f c = scene.volumes[0].material.points()[0].material.color;
    const double X = (0.4124 * 0.9 + 0.3576 * 0.3 + 0.1805 * 0.1) / 0.9505;
    const double Y = 0.2126 * 0.9 + 0.7152 * 0.3 + 0.0722 * 0.1;
    EXPECT_NEAR(c.x, X, 1e-3);
    EXPECT_NEAR(c.y, Y, 1e-3);
}

}  // namespace
