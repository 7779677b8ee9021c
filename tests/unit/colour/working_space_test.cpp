// film.working_space (issue 6): the RGB space a scene's colours are written in, the RGB modes
// compute in and the film holds. A scene whose colours are all spectra is the same physical
// scene in any working space, so its films must differ by the change of basis alone:
//  - spectral: exactly (only the final XYZ -> RGB differs);
//  - rgb and xyz: up to the products material x light, which the two bases take differently
//    where the light is not exactly white (the D65 table is white to 4e-4): a few 1e-6;
// and xyz equals rgb in ACEScg as it does in Rec.709.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/colour/colour_spaces.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kScene = R"(
[film]
width = 32
height = 24
colour = "MODE"
working_space = "SPACE"
background = { spectrum = [[400, 0.05], [700, 0.1]] }
[camera]
position = [60, -70, 50]
look_at = [0, 0, 0]
[[volume]]
phantom = { kind = "sphere", dims = 28, blur = 1.5 }
[volume.opacity]
points = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]
[volume.material]
points = [{ value = 0, color = { spectrum = [[400, 0.8], [550, 0.3], [700, 0.1]] } },
          { value = 255, color = { spectrum = [[400, 0.1], [550, 0.4], [700, 0.9]] }, specular = 0.4 }]
[[csg]]
name = "box"
material = { color = { spectrum = [[400, 0.2], [520, 0.8], [700, 0.3]] }, opacity = 0.5 }
tree = { primitive = "box", min = [-5, -25, -5], max = [25, 5, 8] }
[[light]]
type = "directional"
direction = [0.3, 0.6, -0.7]
color = { illuminant = "D65" }
[[light]]
type = "ambient"
intensity = 0.3
color = { illuminant = "D65" }
)";

Film render_in(const std::string& mode, const std::string& space) {
    std::string text = kScene;
    text.replace(text.find("MODE"), 4, mode);
    text.replace(text.find("SPACE"), 5, space);
    const SceneDesc desc = parse_scene(text, "working-space.toml");
    const RenderScene scene = build_scene(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

// max |a - M b| over pixels and channels, and the largest value of a.
float max_difference(const Film& a, const Film& b, const Mat3d& M, float* brightest) {
    float d = 0.f;
    *brightest = 0.f;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        const Vec3d want = M * Vec3d(Vec3f(b.rgba[i]));
        for (int c = 0; c < 3; ++c) {
            d = std::max(d, float(std::abs(a.rgba[i][c] - want[c])));
            *brightest = std::max(*brightest, a.rgba[i][c]);
        }
    }
    return d;
}

TEST(WorkingSpace, FilmsDifferByTheChangeOfBasisAlone) {
    const Mat3d to_aces = conversion_matrix(ColourSpace::linear_rec709, ColourSpace::acescg);
    for (const char* mode : {"spectral", "rgb", "xyz"}) {
        const Film rec709 = render_in(mode, "rec709"), acescg = render_in(mode, "acescg");
        EXPECT_EQ(rec709.space, ColourSpace::linear_rec709);
        EXPECT_EQ(acescg.space, ColourSpace::acescg);
        float brightest = 0.f;
        const float d = max_difference(acescg, rec709, to_aces, &brightest);
        float unconverted_brightest = 0.f;
        const float unconverted = max_difference(acescg, rec709, Mat3d(1.0), &unconverted_brightest);
        std::printf("%-8s ACEScg film vs Rec.709 film converted: max |diff| %.2e (unconverted %.3f), brightest %.3f\n", mode,
                    d, unconverted, brightest);
        EXPECT_GT(brightest, 0.2f);
        EXPECT_LT(d, std::string(mode) == "spectral" ? 2e-6f : 5e-5f) << mode;
        EXPECT_GT(unconverted, 20.f * d) << mode << ": the spaces should differ before conversion";
    }
}

TEST(WorkingSpace, XyzEqualsRgbInAcescg) {
    float brightest = 0.f;
    const float d = max_difference(render_in("xyz", "acescg"), render_in("rgb", "acescg"), Mat3d(1.0), &brightest);
    std::printf("ACEScg: xyz vs rgb max |diff| %.2e, brightest %.3f\n", d, brightest);
    // The D65 table light is white to 4e-4 only, so the per-channel products differ by that
    // fraction of the light's deviation between the bases: a few 1e-6.
    EXPECT_LT(d, 1e-5f);
}

}  // namespace
