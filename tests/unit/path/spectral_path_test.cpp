// Spectral paths (film.colour = "spectral", render.mode = "path"; docs/spectral-paths.md):
//  - the hero plan: sample s's wavelengths do not depend on film.spp, and any first 2^k samples
//    put one hero in each 2^k-th of the range;
//  - a grey world renders as in rgb: the path random numbers are the same, only the wavelength
//    weighting of the samples differs, so spectral - rgb is far below the rgb image's own noise;
//  - a smooth dispersive glass sphere in a uniform environment: every path ends in the sky with
//    its companions terminated and the hero carrying 3x, so the sphere's XYZ over the sky's is,
//    exactly, the plan's hero-only sum over its three-wavelength sum;
//  - a rough dispersive glass lit by a sphere light: the three light strategies (whose weights
//    over the wavelengths differ) agree within noise;
//  - the scene errors of the mode.
#include <gtest/gtest.h>

#include <cstdio>

#include "path_test_util.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/rgb_uplift.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/core/error.h"
#include "voxray/shading/bsdf/dispersion.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

Film render_scene(const std::string& text, const std::vector<std::string>& overrides = {}) {
    return PathRig(text, overrides).render();
}

double mean_abs_difference(const Film& a, const Film& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) sum += std::abs(double(a.rgba[i][c]) - double(b.rgba[i][c]));
    return sum / double(3 * a.rgba.size());
}

std::string error_of(const std::string& text) {
    try {
        build_scene(parse_scene(text, "spectral-path.toml"));
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const char* kGreyWorld = R"(
[film]
width = 32
height = 24
spp = 16
background = 0.2
colour = "rgb"
[camera]
position = [60, -70, 50]
look_at = [0, 0, 0]
[render]
mode = "path"
[[volume]]
phantom = { kind = "sphere", dims = 32, blur = 1.5 }
[volume.opacity]
points = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]
[volume.material]
points = [{ value = 0, color = 0.3 }, { value = 255, color = 0.9 }]
[[csg]]
name = "box"
material = { model = "lambertian", color = 0.6 }
tree = { primitive = "box", min = [-5, -25, -5], max = [25, 5, 8] }
[[light]]
type = "directional"
direction = [0.3, 0.6, -0.7]
intensity = 0.8
[[light]]
type = "environment"
intensity = 0.3
)";

const char* kGlass = R"(
[film]
width = 24
height = 24
spp = 32
colour = "spectral"
[camera]
position = [0, -80, 0]
look_at = [0, 0, 0]
fov = 20
[render]
mode = "path"
[render.path]
max_depth = 1000
[[csg]]
name = "glass"
material = { model = "dielectric", color = 1, roughness = ROUGHNESS, ior = { cauchy = [1.5, 0.03] } }
tree = { primitive = "sphere", radius = 10 }
LIGHTS
)";

std::string glass_scene(const std::string& roughness, const std::string& lights) {
    std::string s = kGlass;
    s.replace(s.find("ROUGHNESS"), 9, roughness);
    s.replace(s.find("LIGHTS"), 6, lights);
    return s;
}

}  // namespace

TEST(SpectralPath, HeroPlanIsStratifiedAndIndependentOfSpp) {
    // Four wavelengths a quarter of the range (100 nm) apart; blocks of four samples alternate
    // between two sequences of set offsets, each stratified in the quarter on its own.
    SpectralSamplingDesc d;
    for (bool rotated : {false, true}) {
        const std::vector<HeroWavelengths> p8 = plan_hero_path_passes(d, 8, 7, rotated),
                                           p256 = plan_hero_path_passes(d, 256, 7, rotated);
        ASSERT_EQ(p256.size(), 256u);
        for (int s = 0; s < 8; ++s)
            for (int c = 0; c < 4; ++c) EXPECT_EQ(p8[size_t(s)].channels[size_t(c)].nm0, p256[size_t(s)].channels[size_t(c)].nm0);
        for (int s = 0; s < 256; ++s) {
            const SpectralChannel& hero = p256[size_t(s)].channels[0];
            for (int c = 1; c < 4; ++c)
                EXPECT_NEAR(std::fmod(p256[size_t(s)].channels[size_t(c)].nm0 - hero.nm0 + 400.0, 400.0), 100.0 * c, 1e-9);
            // The hero is member s mod 4 of its set: it visits the quarters in turn.
            EXPECT_EQ(int((hero.nm0 - d.lo_nm) / 100.0), s % 4) << "sample " << s;
            // Rotated: the four samples of a block are one set, each member the hero once.
            if (rotated && s % 4) EXPECT_NEAR(hero.nm0, p256[size_t(s - 1)].channels[1].nm0, 1e-9);
        }
        // Each half (even blocks, odd blocks) stratifies its set offsets: its first n sets put
        // one offset in each n-th of the quarter (the half's jitter shifts them all alike).
        for (int half = 0; half < 2; ++half) {
            std::vector<double> offsets;  // in quarters, one per distinct set, in the half's order
            for (int s = 0; s < 256; ++s) {
                if ((s / 4) % 2 != half || (rotated && s % 4)) continue;
                offsets.push_back(std::fmod(p256[size_t(s)].channels[0].nm0 - d.lo_nm, 100.0) / 100.0);
            }
            for (int n : rotated ? std::vector<int>{4, 16, 32} : std::vector<int>{4, 16, 128}) {
                ASSERT_LE(size_t(n), offsets.size());
                std::vector<int> hits(size_t(n), 0);
                for (int i = 0; i < n; ++i) {
                    const double u = std::fmod(offsets[size_t(i)] - offsets[0] + 1.0, 1.0);
                    ++hits[size_t(std::min(n - 1, int(u * n + 1e-9)))];
                }
                for (int h : hits) EXPECT_EQ(h, 1) << n << " sets of half " << half << ", rotated " << rotated;
            }
        }
        // The two halves' jitters differ (independent sequences).
        EXPECT_GT(std::abs(std::fmod(p256[4].channels[0].nm0 - p256[0].channels[0].nm0 + 400.0, 100.0)), 1e-6);
    }
}

TEST(SpectralPath, GreyWorldRendersAsInRgb) {
    const Film rgb = render_scene(kGreyWorld);
    const Film rgb_other_seed = render_scene(kGreyWorld, {"film.seed=2"});
    const Film spectral = render_scene(kGreyWorld, {"film.colour=\"spectral\""});
    // Each pixel's spectral value is a weighted mean of the same per-sample path estimates as
    // its rgb mean (weights from the sample's wavelengths, summing to one), so spectral - rgb
    // has mean zero and is independent across pixels: its image mean is 0 within k = 4
    // standard errors, per channel. Pixels whose paths are deterministic (the sky seen
    // directly: equal in two rgb seeds) must agree to float precision.
    const double n = double(rgb.rgba.size());
    for (int c = 0; c < 3; ++c) {
        double sum = 0.0, sum2 = 0.0;
        for (size_t i = 0; i < rgb.rgba.size(); ++i) {
            const double d = double(spectral.rgba[i][c]) - double(rgb.rgba[i][c]);
            sum += d;
            sum2 += d * d;
        }
        const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1));
        std::printf("grey world, path, channel %d: image mean rgb %.4f, spectral - rgb %.5f +- %.5f\n", c, image_mean(rgb, c),
                    mean, se);
        EXPECT_NEAR(mean, 0.0, 4.0 * se) << "channel " << c;
    }
    int deterministic = 0;
    for (size_t i = 0; i < rgb.rgba.size(); ++i) {
        if (rgb.rgba[i] != rgb_other_seed.rgba[i]) continue;
        ++deterministic;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(spectral.rgba[i][c], rgb.rgba[i][c], 2e-4f) << "pixel " << i;
    }
    std::printf("grey world: %d deterministic pixels, mean |spectral - rgb| %.4f, mean |rgb(seed 1) - rgb(seed 2)| %.4f\n",
                deterministic, mean_abs_difference(rgb, spectral), mean_abs_difference(rgb, rgb_other_seed));
    EXPECT_GT(deterministic, 20);
    EXPECT_GT(image_mean(rgb, 1), 0.1);
}

TEST(SpectralPath, SmoothDispersiveGlassTerminatesCompanionsExactly) {
    // Few samples, so that the hero-only sum differs clearly from the full one.
    const std::string text = glass_scene("0", "[[light]]\ntype = \"environment\"\nintensity = 0.5\n");
    const SceneDesc desc = parse_scene(text, "glass.toml", {"film.spp=4"});
    const Film film = render_scene(text, {"film.spp=4"});
    // The plan's sums (XYZ relative to D65), hero only x 4 and all four wavelengths.
    const Spectrum white = uplift_emission(Vec3d(1.0));
    Vec3d hero(0.0), all(0.0);
    for (const HeroWavelengths& p : plan_hero_path_passes(desc.film.spectral, desc.film.spp, desc.film.seed)) {
        hero += 4.0 * p.channels[0].xyz_weight * white(p.channels[0].nm0);
        for (const SpectralChannel& c : p.channels) all += c.xyz_weight * white(c.nm0);
    }
    const Vec3d want = hero / all;
    const Mat3d to_xyz = rgb_to_xyz(ColourSpace::linear_rec709);
    const Vec3d sky = to_xyz * Vec3d(Vec3f(film.rgba[film.pixel_index(0, 0)]));
    for (auto [x, y] : {std::pair{12, 12}, std::pair{10, 13}, std::pair{14, 11}}) {
        const Vec3d got = to_xyz * Vec3d(Vec3f(film.rgba[film.pixel_index(x, y)])) / sky;
        std::printf("smooth BK7-like sphere, pixel (%d, %d): XYZ / sky (%.5f, %.5f, %.5f), plan (%.5f, %.5f, %.5f)\n", x, y,
                    got.x, got.y, got.z, want.x, want.y, want.z);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-3 * want[c]) << "XYZ component " << c;
    }
    EXPECT_GT(std::max({std::abs(want.x - 1.0), std::abs(want.y - 1.0), std::abs(want.z - 1.0)}), 5e-3)
        << "the plan's hero-only sum should differ from the full one (else the test could not fail)";
}

TEST(SpectralPath, RoughDispersiveGlassStrategiesAgree) {
    const std::string text =
        glass_scene("0.4", "[[light]]\ntype = \"sphere\"\nposition = [0, 40, 0]\nradius = 6\nintensity = 4\n"
                           "[[light]]\ntype = \"environment\"\nintensity = 0.1\n");
    const Film mis = render_scene(text, {"film.spp=64"});
    double diff_sum[2] = {0, 0}, diff_sq[2] = {0, 0};
    const char* names[2] = {"bsdf", "light"};
    for (int k = 0; k < 2; ++k) {
        const Film other = render_scene(text, {"film.spp=64", std::string("render.path.strategy=\"") + names[k] + "\""});
        for (size_t i = 0; i < mis.rgba.size(); ++i) {
            const double d = double(mis.rgba[i].g) - double(other.rgba[i].g);
            diff_sum[k] += d;
            diff_sq[k] += d * d;
        }
        // Pixels are independent given the frame's wavelengths (shared by both renders): the
        // mean difference over the image is 0 within k = 4 standard errors.
        const double n = double(mis.rgba.size()), mean = diff_sum[k] / n;
        const double se = std::sqrt(std::max(0.0, diff_sq[k] / n - mean * mean) / (n - 1));
        std::printf("rough dispersive glass, green: mean(mis - %s) %.5f +- %.5f (image mean %.4f)\n", names[k], mean, se,
                    image_mean(mis, 1));
        EXPECT_NEAR(mean, 0.0, 4.0 * se) << names[k];
    }
    EXPECT_GT(image_mean(mis, 1), 0.02);
}

TEST(SpectralPath, RoughDispersiveGlassIsTheIntegralOfPlainGlasses) {
    // Given the frame's wavelengths, the spectral render's expectation is the observer-weighted
    // sum over the plan's wavelengths of what a non-dispersive glass of that wavelength's index
    // shows (grey glass, lights of one spectrum: each wavelength's image is the rgb image at
    // n(l) times the light's spectrum there). So spectral - expected has mean 0 in every
    // pixel, independently: its image mean is 0 within k = 4 standard errors. Exactly so
    // because the plan rotates each set of wavelengths through the hero in a scene with rough
    // dispersive glass (48 spp: 12 sets); with a hero per sample alone the frame is off by ~1 %
    // per channel at 64 spp (2.7 standard errors at 64 x 64 pixels), unbiased only on average
    // over frames. The expected image comes from rgb renders at the plan's 4 x 12 indices.
    const std::string lights = "[[light]]\ntype = \"sphere\"\nposition = [0, 40, 0]\nradius = 6\nintensity = 4\n"
                               "[[light]]\ntype = \"environment\"\nintensity = 0.1\n";
    const std::vector<std::string> small = {"film.width=32", "film.height=32", "film.spp=48"};
    const std::string text = glass_scene("0.4", lights);
    const SceneDesc desc = parse_scene(text, "glass.toml", small);
    const Film spectral = render_scene(text, small);
    const Dispersion glass = *desc.solids.at(0).material.dispersion;
    const Spectrum white = uplift_emission(Vec3d(1.0));
    std::vector<Vec3d> xyz(spectral.rgba.size(), Vec3d(0.0));
    Vec3d white_sum(0.0);
    for (const HeroWavelengths& p : plan_hero_path_passes(desc.film.spectral, desc.film.spp, desc.film.seed, true))
        for (const SpectralChannel& c : p.channels) {
            std::string plain = glass_scene("0.4", lights);
            plain.replace(plain.find("{ cauchy = [1.5, 0.03] }"), 24, std::to_string(glass.index(c.nm0)));
            const Film rgb = render_scene(plain, {"film.width=32", "film.height=32", "film.spp=16", "film.colour=\"rgb\""});
            const Vec3d w = p.share * c.xyz_weight * white(c.nm0);
            white_sum += w;
            for (size_t i = 0; i < xyz.size(); ++i) xyz[i] += w * double(rgb.rgba[i].g);
        }
    const Vec3d d65 = rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0);
    const Mat3d to_rgb = conversion_matrix(ColourSpace::cie_xyz_d65, ColourSpace::linear_rec709);
    for (int k = 0; k < 3; ++k) {
        double sum = 0.0, sum2 = 0.0, level = 0.0;
        for (size_t i = 0; i < xyz.size(); ++i) {
            const double expected = (to_rgb * (xyz[i] * d65 / white_sum))[k];
            const double d = double(spectral.rgba[i][k]) - expected;
            sum += d, sum2 += d * d, level += expected;
        }
        const double n = double(xyz.size()), mean = sum / n, se = std::sqrt(sum2 / n / n);  // E[d] = 0 per pixel
        std::printf("rough dispersive glass vs plain glasses, channel %d: mean(spectral - expected) %.5f +- %.5f "
                    "(expected image mean %.4f)\n", k, mean, se, level / n);
        EXPECT_NEAR(mean, 0.0, 4.0 * se) << "channel " << k;
    }
}

TEST(SpectralPath, SceneErrors) {
    const std::string glass = glass_scene("0", "[[light]]\ntype = \"environment\"\nintensity = 0.5\n");
    EXPECT_EQ(error_of(glass), "");
    std::string five = glass;
    five.replace(five.find("colour = \"spectral\""), 19, "colour = \"spectral\"\nspectral = { wavelengths = 5 }");
    EXPECT_NE(error_of(five).find("carries 4 wavelengths"), std::string::npos) << error_of(five);
    std::string bins = glass;
    bins.replace(bins.find("colour = \"spectral\""), 19, "colour = \"spectral\"\nspectral = { sampling = \"bins\" }");
    EXPECT_NE(error_of(bins).find("needs hero wavelengths"), std::string::npos) << error_of(bins);
    std::string xyz = glass;
    xyz.replace(xyz.find("colour = \"spectral\""), 19, "colour = \"xyz\"");
    EXPECT_NE(error_of(xyz).find("XYZ paths are not implemented"), std::string::npos) << error_of(xyz);
}
