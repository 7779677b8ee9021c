// The ColorChecker under illuminant A, path-traced in spectral hero mode (analysis/
// colour_checker.h): each patch's CIEDE2000 against the spectral closed form, beside the ray
// caster's spectral table (81 bins, converged: max 0.04) for the same chart. The patches are lit
// head-on by the headlight and see a black background (the ray caster's background lights
// nothing; a grey one would light the path-traced patches by a bounce). Path noise is small (a
// patch averages 40 x 40 pixels); what is left is the hero plan's wavelength sampling. At 32
// samples of four wavelengths (two independent sequences of 16 sets, colour/spectral_sampling.h)
// the path's largest dE2000 is 0.065, within the 0.2 the ray caster's own hero mode reaches at
// 3 x 16 (ColourChecker.HeroWavelengthsConverge); at 16 samples the neutrals reach 0.23, at 64
// 0.024.
#include <gtest/gtest.h>

#include <cstdio>

#include "path_test_util.h"
#include "voxray/analysis/colour_checker.h"
#include "voxray/colour/colour_checker.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

// The path tracer's headlight gives irradiance E, a Lambertian patch radiance rho E / pi; the
// ray caster's diffuse = 1 shades rho E. The path scene's patches are Lambertian (the path
// tracer's Blinn-Phong mapping is not) and its light pi brighter.
std::string path_scene() {
    std::string s = colour_checker_scene(CieIlluminant::A);
    const std::string light = "type = \"headlight\"\n", phong = "ambient = 0, diffuse = 1, specular = 0,";
    s.replace(s.find(light), light.size(), light + "intensity = 3.14159265358979\n");
    for (size_t at = s.find(phong); at != std::string::npos; at = s.find(phong, at)) s.replace(at, phong.size(), "model = \"lambertian\",");
    return s;
}

PatchErrors errors_of(const std::string& text, const std::vector<std::string>& overrides) {
    return colour_checker_errors(test_path::PathRig(text, overrides).render(), CieIlluminant::A);
}

}  // namespace

TEST(SpectralPathColourChecker, MatchesTheRayCastersTableUnderA) {
    const PatchErrors ray = errors_of(colour_checker_scene(CieIlluminant::A), {"film.spectral.wavelengths=81", "film.background=0"});
    const PatchErrors path = errors_of(path_scene(), {"render.mode=\"path\"", "film.spectral.sampling=\"hero\"", "film.spectral.wavelengths=4",
                                        "film.spp=32", "film.background=0"});
    std::printf("ColorChecker under A, dE2000 per patch: ray caster (81 bins) | path (hero 4 x 32 spp)\n");
    for (size_t i = 0; i < path.delta_e.size(); ++i)
        std::printf("  %-14s %.3f | %.3f\n", colour_checker_ohta()[i].name, ray.delta_e[i], path.delta_e[i]);
    std::printf("  mean %.3f | %.3f, max %.3f | %.3f\n", ray.mean, path.mean, ray.max, path.max);
    for (size_t i = 0; i < path.delta_e.size(); ++i)
        EXPECT_NEAR(path.delta_e[i], ray.delta_e[i], 0.15) << colour_checker_ohta()[i].name;
    EXPECT_LT(path.max, 0.2);  // the ray caster hero mode's bound at 3 x 16
}
