// film.colour = "xyz" against "rgb" (issue 6): with white lights everything the renderer does to
// colour is linear -- material interpolation, shading by scalar light, compositing of the volume
// and translucent surfaces, the background -- so computing in CIE XYZ and converting the film
// back must give the rgb image to float precision. With a coloured light the product material x
// light is taken in another basis, so the images must differ: the comparison sees the mode.
#include <gtest/gtest.h>

#include "voxray/colour/cie_lab_luv.h"
#include "voxray/colour/colour_spaces.h"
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

// film.colour = "luv": between two control points the colour is the L*u*v* mix, converted back
// to Rec.709; at the points themselves it is unchanged. Checked against the mix computed here
// from the CIE formulas (colour/cie_lab_luv.h, tested against CIE 15 separately).
TEST(ColourMode, LuvInterpolatesBetweenControlPoints) {
    Material red, blue;
    red.color = Vec3f(1.f, 0.f, 0.f);
    blue.color = Vec3f(0.f, 0.f, 1.f);
    LinearMaterial m({{0.f, red, 0.f}, {100.f, blue, 0.f}});
    const Vec3f linear_mid = m(50.f).color;
    m.interpolate_colour_in_luv();
    const Vec3d white = xy_to_xyz(kWhiteD65);
    const Mat3d to_xyz = rgb_to_xyz(ColourSpace::linear_rec709), to_rgb = xyz_to_rgb(ColourSpace::linear_rec709);
    const Luv a = xyz_to_luv(to_xyz * Vec3d(1, 0, 0), white), b = xyz_to_luv(to_xyz * Vec3d(0, 0, 1), white);
    for (float f : {0.f, 25.f, 50.f, 75.f, 100.f}) {
        const double w = f / 100.0;
        const Luv mix{a.L + w * (b.L - a.L), a.u + w * (b.u - a.u), a.v + w * (b.v - a.v)};
        const Vec3d want = to_rgb * luv_to_xyz(mix, white);
        const Vec3f got = m(f).color;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5) << "f = " << f;
    }
    // The midpoint is not the linear one: the L*u*v* mix has the mean lightness of its ends
    // (L* 42.8 between 53.2 and 32.3) and a redder hue, (0.517, 0, 0.279); the linear mix
    // (0.5, 0, 0.5) has L* 44.6.
    const Vec3f luv_mid = m(50.f).color;
    std::printf("red -> blue midpoint: linear (%.3f, %.3f, %.3f), L*u*v* (%.3f, %.3f, %.3f)\n", linear_mid.r, linear_mid.g,
                linear_mid.b, luv_mid.r, luv_mid.g, luv_mid.b);
    EXPECT_GT(glm::length(luv_mid - linear_mid), 0.05f);
    EXPECT_NEAR(m(0.f).color.r, 1.f, 1e-5f);
    EXPECT_NEAR(m(100.f).color.b, 1.f, 1e-5f);
}

TEST(ColourMode, LuvRenderDiffersFromRgbWhereMaterialsBlend) {
    const Film rgb = render_in("rgb", "1"), luv = render_in("luv", "1");
    const float d = max_difference(rgb, luv);
    std::printf("luv vs rgb on the blended volume: max |difference| %.3g\n", d);
    EXPECT_GT(d, 0.01f);
}

}  // namespace
