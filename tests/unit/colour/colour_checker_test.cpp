// The ColorChecker test of the colour modes (analysis/colour_checker.h): CIEDE2000 of each
// patch against the spectral closed form, under D65 and under illuminant A. Pins what each mode
// gets right and where RGB rendering fails: under D65 (the white RGB colours are defined for)
// rgb is exact, under A it is not -- the per-channel product of an RGB light and RGB patches is
// not the spectrum's colour -- while the spectral mode converges with its bin count.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "voxray/analysis/colour_checker.h"
#include "voxray/colour/colour_checker.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

PatchErrors errors_of(CieIlluminant light, const std::vector<std::string>& overrides, const char* label) {
    const SceneDesc desc = parse_scene(colour_checker_scene(light), "colour-checker.toml", overrides);
    const RenderScene scene = build_scene(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    const PatchErrors e = colour_checker_errors(film, light);
    std::printf("%-3s %-22s mean dE2000 %.3f, max %.3f (%s)\n", light == CieIlluminant::A ? "A" : "D65", label, e.mean, e.max,
                colour_checker_ohta()[e.worst].name);
    return e;
}

TEST(ColourChecker, RgbIsExactUnderD65AndFailsUnderA) {
    const PatchErrors d65 = errors_of(CieIlluminant::D65, {"film.colour=\"rgb\""}, "rgb");
    const PatchErrors a = errors_of(CieIlluminant::A, {"film.colour=\"rgb\""}, "rgb");
    EXPECT_LT(d65.max, 0.1);
    EXPECT_GT(a.mean, 2.0) << "rgb rendering under illuminant A should miss the spectral colours";
}

TEST(ColourChecker, SpectralConvergesWithItsBins) {
    for (CieIlluminant light : {CieIlluminant::D65, CieIlluminant::A}) {
        const PatchErrors coarse = errors_of(light, {"film.spectral.wavelengths=9"}, "spectral, 9 bins");
        const PatchErrors standard = errors_of(light, {}, "spectral, 18 bins");
        const PatchErrors fine = errors_of(light, {"film.spectral.wavelengths=81"}, "spectral, 81 bins");
        EXPECT_LT(standard.max, 1.0);   // below a just-noticeable difference everywhere
        EXPECT_LT(fine.max, 0.1);
        EXPECT_LT(fine.mean, 0.5 * standard.mean);
        EXPECT_LT(standard.mean, 0.5 * coarse.mean);
    }
}

TEST(ColourChecker, HeroWavelengthsConverge) {
    const PatchErrors hero = errors_of(CieIlluminant::A, {"film.spectral.sampling=\"hero\"", "film.spectral.wavelengths=3", "film.spp=16"},
                                       "hero 3 x 16 spp");
    EXPECT_LT(hero.max, 0.2);
}

// The committed example scenes are what colour_checker_scene() writes.
TEST(ColourChecker, ExampleScenesAreCurrent) {
    for (auto [light, file] : {std::pair{CieIlluminant::D65, "colour-checker-d65.toml"}, std::pair{CieIlluminant::A, "colour-checker-a.toml"}}) {
        std::ifstream in(std::string(VOXRAY_SOURCE_DIR) + "/scenes/" + file);
        std::stringstream text;
        text << in.rdbuf();
        EXPECT_EQ(text.str(), colour_checker_scene(light)) << file << " is stale: run bench/colour_checker";
    }
}

}  // namespace
