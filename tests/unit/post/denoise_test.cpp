// The feature-guided denoiser ([[post]] filter = "denoise", post/denoise_atrous.h) on path-traced
// renders of scenes with a closed form: it lowers the RMSE of a smooth, noisy image by a stated
// factor, and it keeps an albedo step edge sharp (its 10-90 % width stays within a stated
// number of pixels); the kernel keeps a constant image and a film without features is an error.
#include <gtest/gtest.h>

#include <cmath>

#include "../path/path_test_util.h"
#include "voxray/post/apply_post.h"
#include "voxray/post/denoise_atrous.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr int kSize = 64;
constexpr double kView = 40.0;  // mm across the orthographic view

std::string top_view(int spp, const std::string& rest) {
    return "[film]\nwidth = 64\nheight = 64\nspp = " + std::to_string(spp) +
           "\n[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 100]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\n"
           "view_height = 40\n[render]\nmode = \"path\"\n" + rest;
}

Film render_with_features(const std::string& scene) {
    const PathRig rig(scene);
    AovSet aovs;
    aovs.albedo = aovs.feature_normal = aovs.variance = true;
    Film film(kSize, kSize, aovs);
    RenderOptions o;
    o.quiet = true;
    render(rig.scene, film, o);
    return film;
}

PostStep denoise_step(const DenoiseParams& p = {}) {
    PostStep s;
    s.kind = PostStep::Kind::denoise;
    s.space = PostStep::Space::linear;
    s.denoise = p;
    return s;
}

// The world point at the centre of sub-pixel (x + u, y + v) of the top view (image y down = world -y).
Vec3d world_at(double x, double y) {
    const double px = kView / kSize;
    return Vec3d(-kView / 2 + x * px, kView / 2 - y * px, 0.0);
}

double rmse(const Film& f, const std::vector<double>& truth) {
    double s = 0;
    for (size_t i = 0; i < f.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) s += (f.rgba[i][c] - truth[i]) * (f.rgba[i][c] - truth[i]);
    return std::sqrt(s / (3.0 * double(f.rgba.size())));
}

// The 10-90 % width, in pixels, of a rising step in a profile: between the linearly
// interpolated crossings of lo + 0.1 (hi - lo) and lo + 0.9 (hi - lo).
double rise_width(const std::vector<double>& profile, double lo, double hi) {
    auto crossing = [&](double level) {
        for (size_t i = 1; i < profile.size(); ++i)
            if (profile[i - 1] < level && profile[i] >= level)
                return double(i - 1) + (level - profile[i - 1]) / (profile[i] - profile[i - 1]);
        return -1e9;
    };
    return crossing(lo + 0.9 * (hi - lo)) - crossing(lo + 0.1 * (hi - lo));
}

// Each column's mean over the rows, of channel 0.
std::vector<double> column_profile(const Film& f) {
    std::vector<double> p(size_t(f.width()), 0.0);
    for (int y = 0; y < f.height(); ++y)
        for (int x = 0; x < f.width(); ++x) p[size_t(x)] += f.rgba[f.pixel_index(x, y)].r / f.height();
    return p;
}

}  // namespace

TEST(Denoise, LowersTheRmseOfASmoothNoisyRender) {
    // A Lambertian plane (albedo 0.6) lit by a sphere light of radius 30 mm and radiance 2 at
    // (70, 0, 50), out of the view and wholly above the horizon, so at every point
    // L = rho Le sin^2(alpha) cos(theta) exactly (sin alpha = r / D, theta between the normal and
    // the light's centre) -- nothing else lights or occludes it. The truth per pixel is a 4x4
    // midpoint rule over its area (L is smooth: error < 1e-4). 8 spp in two passes (so the
    // variance AOV has an estimate), with the light sampled by MIS (mild noise) and by the BSDF
    // alone (strong noise, as indirect light has). Metric: RMSE over pixels and RGB against
    // the truth. Asserted: denoised below raw / 2 with MIS, below raw / 4 with BSDF sampling.
    const double rho = 0.6, Le = 2.0, r = 30.0;
    const Vec3d c(70.0, 0.0, 50.0);
    std::vector<double> truth(size_t(kSize) * kSize, 0.0);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) {
                    const Vec3d p = world_at(x + (i + 0.5) / 4, y + (j + 0.5) / 4);
                    const double D = glm::length(c - p);
                    truth[size_t(y) * kSize + size_t(x)] += rho * Le * (r * r) / (D * D) * (c - p).z / D / 16.0;
                }
    for (const char* strategy : {"mis", "bsdf"}) {
        const Film raw = render_with_features(
            top_view(8, std::string("[render.path]\nstrategy = \"") + strategy + "\"\n"
                        "[[csg]]\nmaterial = { model = \"lambertian\", color = 0.6 }\n"
                        "[csg.tree]\nprimitive = \"box\"\nmin = [-100, -100, -10]\nmax = [100, 100, 0]\n"
                        "[[light]]\ntype = \"sphere\"\nposition = [70, 0, 50]\nradius = 30\nintensity = 2\n"));
        Film denoised = raw;
        apply_post({denoise_step()}, denoised);
        const double e_raw = rmse(raw, truth), e_denoised = rmse(denoised, truth);
        std::printf("smooth plane, 8 spp, %s: RMSE raw %.5f, denoised %.5f (%.1fx lower)\n", strategy, e_raw, e_denoised,
                    e_raw / e_denoised);
        EXPECT_LT(e_denoised, e_raw / (std::string(strategy) == "mis" ? 2.0 : 4.0)) << strategy;
    }
}

TEST(Denoise, KeepsAnAlbedoEdge) {
    // Two Lambertian boxes, albedo 0.2 for x < 0 and 0.8 beyond, under a uniform sky of
    // radiance 1: L = rho exactly on each side, a step at the column boundary in the image's
    // centre. The profile is the column means over the 64 rows; the truth's 10-90 % width is
    // 0.8 px (between pixel centres). Asserted: the denoised width is at most 2 px. (Printed for
    // comparison: the luminance weights alone, features off, keep this high-contrast edge too.)
    const std::string scene = top_view(
        8, "[[csg]]\nmaterial = { model = \"lambertian\", color = 0.2 }\n"
           "[csg.tree]\nprimitive = \"box\"\nmin = [-100, -100, -10]\nmax = [0, 100, 0]\n"
           "[[csg]]\nmaterial = { model = \"lambertian\", color = 0.8 }\n"
           "[csg.tree]\nprimitive = \"box\"\nmin = [0, -100, -10]\nmax = [100, 100, 0]\n"
           "[[light]]\ntype = \"environment\"\nintensity = 1\n");
    const Film raw = render_with_features(scene);
    Film denoised = raw;
    apply_post({denoise_step()}, denoised);
    DenoiseParams blind;
    blind.sigma_albedo = blind.sigma_normal = 1e3;  // no feature weights: luminance weights only
    blind.demodulate = false;
    Film blurred = raw;
    apply_post({denoise_step(blind)}, blurred);
    const double w_raw = rise_width(column_profile(raw), 0.2, 0.8);
    const double w_denoised = rise_width(column_profile(denoised), 0.2, 0.8);
    const double w_blind = rise_width(column_profile(blurred), 0.2, 0.8);
    std::printf("albedo edge 10-90 %% width: raw %.2f px, denoised %.2f px, without features %.2f px\n", w_raw, w_denoised,
                w_blind);
    EXPECT_GT(w_denoised, 0.0);
    EXPECT_LE(w_denoised, 2.0);
    // The plateaus stay where they were: mean of columns well away from the edge.
    const std::vector<double> p = column_profile(denoised);
    EXPECT_NEAR(p[8], 0.2, 0.01);
    EXPECT_NEAR(p[56], 0.8, 0.02);
}

TEST(Denoise, KeepsAConstantImage) {
    // Normalised weights: a constant image with constant features comes back unchanged,
    // whatever the variance (here estimated from the neighbourhood: 0).
    DenoiseInput in;
    in.width = 9, in.height = 7;
    in.colour.assign(63, Vec3f(0.3f, 0.5f, 2.f));
    in.albedo.assign(63, Vec3f(0.5f));
    in.normal.assign(63, Vec3f(0.f, 0.f, 1.f));
    const std::vector<Vec3f> out = denoise_atrous(in, DenoiseParams{});
    for (const Vec3f& v : out) EXPECT_NEAR(glm::distance(v, Vec3f(0.3f, 0.5f, 2.f)), 0.f, 1e-6f);
}

TEST(Denoise, FilmWithoutFeaturesIsAnError) {
    Film f(4, 4, AovSet{});
    try {
        apply_post({denoise_step()}, f);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("albedo.R/G/B and normal.X/Y/Z"), std::string::npos) << e.what();
    }
}
