// The path tracer's coloured absorber ([volume.medium] absorption_length; path/coloured_absorber.h)
// on the colour issue's backlit slab of two band-pass filters (tests/unit/colour/filter_slab.h),
// against Beer-Lambert per channel and per wavelength:
//  - rgb: the centre pixel's mean over n samples (ratio tracking) is background x tau1^1.95 x
//    tau2^1.95 per channel, tau the filters' RGB colours (clamped to [0, 1]), within k = 4
//    standard errors;
//  - spectral (hero paths): the film's mean over its 16 pixels (independent given the frame's
//    wavelengths) is, within k = 4 standard errors, the exact expectation given the hero plan
//    -- each sample's four wavelengths' T(l) = tau1(l)^1.95 tau2(l)^1.95 weighed into XYZ as the
//    renderer does -- and that expectation is the 1 nm closed form within 5e-3 (the wavelength
//    sampling of 256 stratified heroes); rgb misses the closed form by far more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../colour/filter_slab.h"
#include "path_test_util.h"
#include "voxray/colour/rgb_uplift.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/scene/scene_palette.h"

using namespace voxray;
using namespace voxray::test_slab;

namespace {

constexpr double kSigmas = 4.0;
const char* kPathTail = "[volume.medium]\nabsorption_length = 1.0\n[render]\nmode = \"path\"\n";

RenderScene slab(const SceneDesc& desc) {
    std::vector<Volume> v;
    v.push_back(two_layers());
    return build_scene(desc, std::move(v));
}

}  // namespace

TEST(PathColouredAbsorption, RgbSlabMatchesBeerLambertPerChannel) {
    const SceneDesc desc = parse_scene(slab_scene("rgb", "", kPathTail), "slab.toml");
    const RenderScene scene = slab(desc);
    const ScenePalette palette = scene_palette(scene);
    const Vec3f tau1 = palette.volume_materials[0].points()[0].material.color;
    const Vec3f tau2 = palette.volume_materials[0].points()[2].material.color;
    const Camera camera(scene.camera, desc.film.width, desc.film.height);
    const std::unique_ptr<Integrator> integrator = make_integrator(scene, camera);
    const int n = 4000;
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
    for (int s = 0; s < n; ++s) {
        SampleCounters c;
        const Vec4f v = render_pixel_sample(scene, camera, *integrator, 2, 2, s, c).rgba;
        for (int k = 0; k < 3; ++k) sum[k] += v[k], sum2[k] += double(v[k]) * v[k];
    }
    for (int k = 0; k < 3; ++k) {
        // A filter's RGB can leave the gamut (negative red and blue here): clamped to opaque,
        // as render.mode = "absorption" clamps it.
        auto t = [](float tau) { return std::pow(std::clamp(double(tau), 1e-30, 1.0), 1.95); };
        const double want = t(tau1[k]) * t(tau2[k]);
        const double mean = sum[k] / n, se = std::sqrt(std::max(0.0, sum2[k] / n - mean * mean) / (n - 1));
        std::printf("slab, rgb path, channel %d: %.5f +- %.5f, Beer-Lambert %.5f\n", k, mean, se, want);
        EXPECT_NEAR(mean, want, kSigmas * se + 1e-6) << "channel " << k;
    }
    EXPECT_GT(sum[1] / n, 0.1) << "the green pass band lets light through";
}

TEST(PathColouredAbsorption, SpectralSlabMatchesBeerLambertPerWavelength) {
    const SceneDesc desc = parse_scene(slab_scene("spectral", "spp = 256", kPathTail), "slab.toml");
    const RenderScene scene = slab(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);

    // The expectation given the plan's wavelengths, converted as render_spectral converts.
    const Spectrum light = uplift_emission(Vec3d(1.0));  // background = 1, lifted
    auto table = [](double (*f)(double)) {
        std::vector<std::pair<double, double>> t;
        for (int nm = 360; nm <= 830; nm += 10) t.push_back({double(nm), f(nm)});
        return Spectrum::from_table(t);
    };
    const Spectrum tau1 = table(filter1), tau2 = table(filter2);
    Vec3d xyz(0.0), white(0.0);
    for (const HeroWavelengths& p : plan_hero_path_passes(desc.film.spectral, desc.film.spp, desc.film.seed))
        for (const SpectralChannel& c : p.channels) {
            const double e = light(c.nm0), t = std::pow(tau1(c.nm0), 1.95) * std::pow(tau2(c.nm0), 1.95);
            xyz += p.share * c.xyz_weight * e * t;
            white += p.share * c.xyz_weight * e;
        }
    const Vec3d d65 = rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0);
    const Vec3d expected = conversion_matrix(ColourSpace::cie_xyz_d65, ColourSpace::linear_rec709) * (xyz * d65 / white);
    const Vec3d closed = closed_form_rgb(1.95, 1.95);

    for (int k = 0; k < 3; ++k) {
        double sum = 0.0, sum2 = 0.0;
        for (const Vec4f& v : film.rgba) sum += v[k], sum2 += double(v[k]) * v[k];
        const double n = double(film.rgba.size()), mean = sum / n;
        const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1));
        std::printf("slab, spectral path, channel %d: %.5f +- %.5f, plan's expectation %.5f, 1 nm closed form %.5f\n", k, mean,
                    se, expected[k], closed[k]);
        EXPECT_NEAR(mean, expected[k], kSigmas * se + 1e-5) << "channel " << k;
        EXPECT_NEAR(expected[k], closed[k], 5e-3) << "channel " << k;
    }
}
