// Two-level objects' colours reach every colour mode through the palette: a grey scene renders
// the same in rgb and spectral (greys are constant spectra, white light is D65), and coloured
// objects (lifted once per render, like the volume's materials) come out close to their RGB.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

std::string scene(const std::string& colour_mode, const std::string& mip_color, const std::string& dvr_color) {
    return R"(
[film]
width = 6
height = 6
colour = ")" + colour_mode + R"("
[camera]
projection = "orthographic"
position = [0, 0, -100]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 30
[render]
mode = "two_level"
[[volume]]
phantom = { kind = "sphere", dims = 24, blur = 1.5 }
shading = false
[[volume.object]]
name = "rim"
range = [10, 150]
mode = "mip"
color = )" + mip_color + R"(
window = [0, 255]
opacity = 0.6
[[volume.object]]
name = "core"
range = [150.001, 255]
mode = "dvr"
[volume.object.transfer]
points = [{ value = 150, alpha = 0.2 }, { value = 255, alpha = 0.2 }]
[volume.object.material]
points = [{ value = 0, color = )" + dvr_color + R"( }, { value = 255, color = )" + dvr_color + R"( }]
)";
}

Film render_text(const std::string& text) {
    const SceneDesc desc = parse_scene(text, "two_level_colour.toml");
    RenderScene s = build_scene(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(s, film, o);
    return film;
}

float max_difference(const Film& a, const Film& b, float* brightest) {
    float d = 0.f;
    *brightest = 0.f;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            d = std::max(d, std::abs(a.rgba[i][c] - b.rgba[i][c]));
            *brightest = std::max(*brightest, a.rgba[i][c]);
        }
    return d;
}

}  // namespace

TEST(TwoLevelColour, GreyObjectsRenderAlikeInRgbAndSpectral) {
    float brightest = 0.f;
    const float d = max_difference(render_text(scene("rgb", "0.5", "0.8")), render_text(scene("spectral", "0.5", "0.8")), &brightest);
    std::printf("  grey objects, spectral vs rgb: max |diff| %.2e (brightest %.3f)\n", d, brightest);
    EXPECT_GT(brightest, 0.1f);
    EXPECT_LT(d, 2e-4f);
}

TEST(TwoLevelColour, ColouredObjectsAreLiftedNotReadAsWavelengths) {
    float brightest = 0.f;
    const float d = max_difference(render_text(scene("rgb", "[0.8, 0.2, 0.1]", "[0.1, 0.3, 0.8]")),
                                   render_text(scene("spectral", "[0.8, 0.2, 0.1]", "[0.1, 0.3, 0.8]")), &brightest);
    std::printf("  coloured objects, spectral vs rgb: max |diff| %.3f (brightest %.3f)\n", d, brightest);
    EXPECT_GT(brightest, 0.1f);
    EXPECT_LT(d, 0.03f);
}
