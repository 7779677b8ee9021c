// Spectral paths in passes (integrator/progressive/spectral_passes.h): hero-wavelength paths
// take the RGB path tracer's budgets, adaptive sampling and resume. On the heterogeneous
// scattering scene, spectral:
//  - the budgets stop where they say (noise, time, a sample count that ends in a short pass);
//  - the error estimate tracks the true relative RMSE against a converged spectral render (its
//    own seed, 2048 spp) within the factor the RGB test states;
//  - adaptive sampling stays unbiased: its image mean is the reference's within k = 4 standard
//    errors;
//  - a render continued from its state equals one run bit for bit, AOVs included, and a white
//    reflector under white light stays white at any sample count (the white balance per
//    pixel's sample count).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "path_test_util.h"
#include "voxray/integrator/progressive.h"
#include "voxray/scene/scene_fingerprint.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

std::string source(const std::string& rel) { return std::string(VOXRAY_SOURCE_DIR) + "/" + rel; }

struct Rendered {
    Film film{32, 32, AovSet{}};
    RenderStats stats;
};

Rendered render_spectral(std::vector<std::string> overrides, RenderBudget budget = {}, ProgressiveState* state = nullptr,
                         AovSet aovs = {}) {
    overrides.push_back("film.colour=\"spectral\"");
    const PathRig rig(load_scene_file(source("tests/data/path/heterogeneous.toml"), overrides));
    Rendered r;
    r.film = Film(32, 32, aovs);
    RenderOptions o;
    o.quiet = true;
    o.budget = budget;
    o.progressive_state = state;
    r.stats = render(rig.scene, r.film, o);
    return r;
}

// The converged spectral image, rendered once (its own seed: a render sharing its samples
// would look closer than it is).
const Film& reference() {
    static const Film ref = render_spectral({"film.seed=7919", "film.spp=2048"}).film;
    return ref;
}

struct Errors {
    double rmse = 0, relative_rmse = 0, mean_difference = 0;
};

Errors against_reference(const Film& f) {
    const Film& ref = reference();
    double se = 0, d_sum = 0, value = 0;
    const double n = 3.0 * double(f.rgba.size());
    for (size_t i = 0; i < f.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(f.rgba[i][c]) - double(ref.rgba[i][c]);
            se += d * d;
            d_sum += d;
            value += ref.rgba[i][c];
        }
    return Errors{std::sqrt(se / n), std::sqrt(se / n) / (value / n), d_sum / n};
}

}  // namespace

TEST(SpectralProgressive, BudgetsStopWhereTheySay) {
    RenderBudget noise;
    noise.noise = 0.05;
    Rendered r = render_spectral({"film.spp=4096"}, noise);
    std::printf("spectral, noise 5 %%: stopped at %d spp, estimate %.4f\n", r.stats.passes.back().spp, r.stats.error_estimate);
    EXPECT_EQ(r.stats.stopped_by, "noise");
    EXPECT_LE(r.stats.error_estimate, 0.05);
    ASSERT_GE(r.stats.passes.size(), 3u);
    EXPECT_GT(r.stats.passes[r.stats.passes.size() - 2].error, 0.05);

    RenderBudget time;
    time.seconds = 0.3;
    r = render_spectral({"film.spp=65536"}, time);
    EXPECT_EQ(r.stats.stopped_by, "time");
    EXPECT_GE(r.stats.passes.back().seconds, 0.3);
    if (r.stats.passes.size() > 1) EXPECT_LT(r.stats.passes[r.stats.passes.size() - 2].seconds, 0.3);

    r = render_spectral({"film.spp=10"});
    ASSERT_EQ(r.stats.passes.size(), 3u);
    EXPECT_EQ(r.stats.passes.back().spp, 10);
}

TEST(SpectralProgressive, ErrorEstimateMatchesTheTrueRmse) {
    // The reference's own noise (2048 spp) adds under 2 % to the RMSE at 64 spp.
    for (int spp : {16, 64}) {
        const Rendered r = render_spectral({"film.seed=7", "film.spp=" + std::to_string(spp)});
        const Errors e = against_reference(r.film);
        std::printf("spectral, %d spp: estimated relative RMSE %.4f, true %.4f (ratio %.3f)\n", spp, r.stats.error_estimate,
                    e.relative_rmse, r.stats.error_estimate / e.relative_rmse);
        EXPECT_GT(r.stats.error_estimate / e.relative_rmse, 0.75);
        EXPECT_LT(r.stats.error_estimate / e.relative_rmse, 1.33);
    }
}

TEST(SpectralProgressive, AdaptiveSamplingStaysUnbiased) {
    // A wavelength triple per sample makes a pixel's RGB far noisier than an RGB path's, so
    // the per-pixel target is 10 % (5 % is not met by 4096 spp in the darkest pixels).
    RenderBudget b;
    b.noise = 0.1;
    b.adaptive = true;
    const Rendered a = render_spectral({"film.seed=7", "film.spp=4096"}, b);
    ASSERT_EQ(a.stats.stopped_by, "noise");
    const Errors e = against_reference(a.film);
    // The image mean's standard error: the pixel channels' errors as independent, over their
    // count. (The wavelength noise is shared by all pixels of a sample index, not independent;
    // the radical-inverse heroes make that shared part fall faster than 1/sqrt(n).)
    const double se_mean = e.rmse / std::sqrt(3.0 * 1024.0);
    std::printf("spectral adaptive: %zu passes to %d spp, RMSE %.5f, mean difference %.2e (se %.2e)\n", a.stats.passes.size(),
                a.stats.passes.back().spp, e.rmse, e.mean_difference, se_mean);
    EXPECT_LT(a.stats.passes.back().active, 1.0) << "some pixels stopped";
    EXPECT_LT(std::abs(e.mean_difference), 4 * se_mean) << "the adaptive image's mean is biased";
}

TEST(SpectralProgressive, ContinuedRenderEqualsOneRunBitForBit) {
    AovSet aovs;
    aovs.depth = aovs.normal = aovs.object_id = aovs.albedo = aovs.feature_normal = aovs.variance = true;
    ProgressiveState one_run, split;
    const Rendered full = render_spectral({"film.spp=24"}, {}, &one_run, aovs);
    render_spectral({"film.spp=8"}, {}, &split, aovs);
    EXPECT_EQ(split.spp, 8);
    const Rendered rest = render_spectral({"film.spp=24"}, {}, &split, aovs);
    EXPECT_EQ(split.spp, 24);
    size_t differ = 0;
    for (size_t i = 0; i < full.film.rgba.size(); ++i) differ += std::memcmp(&full.film.rgba[i], &rest.film.rgba[i], sizeof(Vec4f)) != 0;
    EXPECT_EQ(differ, 0u) << "pixels whose colour differs in some bit";
    EXPECT_EQ(full.film.pack_aovs(), rest.film.pack_aovs());
    EXPECT_EQ(0, std::memcmp(full.film.albedo.data(), rest.film.albedo.data(), full.film.albedo.size() * sizeof(Vec3f)));
    EXPECT_EQ(full.stats.error_estimate, rest.stats.error_estimate);
    // The albedo feature is a colour, as in RGB, not the wavelengths' reflectances: its image
    // mean is the RGB render's within 3 % per channel (the uplift's round trip and noise).
    const PathRig rgb_rig(load_scene_file(source("tests/data/path/heterogeneous.toml"), {"film.spp=24"}));
    Film rgb(32, 32, aovs);
    RenderOptions o;
    o.quiet = true;
    render(rgb_rig.scene, rgb, o);
    for (int c = 0; c < 3; ++c) {
        double s = 0, r = 0;
        for (size_t i = 0; i < rgb.albedo.size(); ++i) s += full.film.albedo[i][c], r += rgb.albedo[i][c];
        std::printf("albedo channel %d: image mean spectral %.4f, rgb %.4f\n", c, s / 1024.0, r / 1024.0);
        EXPECT_NEAR(s / r, 1.0, 0.03) << "channel " << c;
    }
}

TEST(SpectralProgressive, WhiteStaysWhiteAtAnySampleCount) {
    // A white sky seen directly: every sample of a pixel is the same unit white light, so the
    // spectral pixel must be the RGB one exactly -- after 1, 3 and 10 samples (a short last
    // pass) -- though each sample's own wavelengths weigh to another XYZ. Without the balance
    // by the pixel's own samples (resolved again with the table cleared), it is not.
    const char* scene = R"(
[film]
width = 8
height = 8
colour = "spectral"
[camera]
position = [0, 0, 5]
look_at = [0, 0, 10]
up = [0, 1, 0]
fov = 20
[render]
mode = "path"
[[csg]]
name = "floor"
material = { model = "lambertian", color = 1.0 }
tree = { primitive = "box", min = [-10, -10, -1], max = [10, 10, 0] }
[[light]]
type = "environment"
intensity = 1.0
)";
    for (int spp : {1, 3, 10}) {
        const PathRig rig(scene, {"film.spp=" + std::to_string(spp)});
        Film f(8, 8, AovSet{});
        ProgressiveState st;
        RenderOptions o;
        o.quiet = true;
        o.progressive_state = &st;
        render(rig.scene, f, o);
        const Film rgb = PathRig(scene, {"film.spp=" + std::to_string(spp), "film.colour=\"rgb\""}).render();
        for (size_t i = 0; i < f.rgba.size(); ++i)
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(f.rgba[i][c], rgb.rgba[i][c], 2e-4f * rgb.rgba[i][c]) << spp << " spp, pixel " << i;
        st.white_balance.clear();
        Film fixed(8, 8, AovSet{});
        resolve_state(st, fixed);
        double off = 0;
        for (int c = 0; c < 3; ++c) off = std::max(off, std::abs(double(fixed.rgba[0][c]) - double(rgb.rgba[0][c])));
        std::printf("%d spp: white sky (%.5f, %.5f, %.5f), with the fixed balance alone off by %.4f\n", spp, f.rgba[0].r,
                    f.rgba[0].g, f.rgba[0].b, off);
        EXPECT_GT(off, 1e-3) << "the per-sample-count balance should matter at " << spp << " spp (else the test could not fail)";
    }
}

TEST(SpectralProgressive, AStateOfAnotherWavelengthPlanIsRefused) {
    // The hero plan is the code's, not the scene's: the fingerprint carries it for spectral
    // paths (only), so a state written when paths carried three wavelengths -- its fingerprint
    // without this entry -- is refused, naming the plan.
    const std::string path = source("tests/data/path/heterogeneous.toml");
    const PathRig spectral(load_scene_file(path, {"film.colour=\"spectral\""}));
    const PathRig rgb(load_scene_file(path, {}));
    auto plan = [](const SceneFingerprint& f) {
        int n = 0;
        for (const FingerprintEntry& e : f) n += e.what.rfind("the spectral path plan", 0) == 0;
        return n;
    };
    const SceneFingerprint now = scene_fingerprint(spectral.scene);
    EXPECT_EQ(plan(now), 1);
    EXPECT_EQ(plan(scene_fingerprint(rgb.scene)), 0);
    SceneFingerprint older = now;
    std::erase_if(older, [](const FingerprintEntry& e) { return e.what.rfind("the spectral path plan", 0) == 0; });
    const std::string differs = fingerprint_differences(older, now);
    std::printf("a three-wavelength state: %s\n", differs.c_str());
    EXPECT_NE(differs.find("the spectral path plan (hero paths of 4 wavelengths"), std::string::npos) << differs;
}
