// The path tracer's denoiser features (film.h AovSet, docs/denoising.md) on scenes whose
// values are known: the albedo and normal of a diffuse plane, the same plane seen through a
// smooth glass slab (delta events passed through), a dense medium's scattering albedo and
// gradient normal, and the variance AOV against the closed-form variance of a Bernoulli pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

AovSet features() {
    AovSet a;
    a.albedo = a.feature_normal = a.variance = true;
    return a;
}

// The frame loop with the features on: `spp` samples in passes of 4 (the progressive default).
Film render_features(const PathRig& rig) {
    Film film(rig.scene.desc.film.width, rig.scene.desc.film.height, features());
    RenderOptions o;
    o.quiet = true;
    render(rig.scene, film, o);
    return film;
}

// A 16x16 orthographic view straight down (-z) onto z = 0, 40 mm across.
std::string top_view(int spp) {
    return "[film]\nwidth = 16\nheight = 16\nspp = " + std::to_string(spp) +
           "\n[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 100]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\n"
           "view_height = 40\n[render]\nmode = \"path\"\n";
}

// The plane: the top face (z = 0) of a box wider than the view, Lambertian of `color`.
const std::string kPlane =
    "[[csg]]\nmaterial = { model = \"lambertian\", color = [0.8, 0.5, 0.2] }\n"
    "[csg.tree]\nprimitive = \"box\"\nmin = [-100, -100, -10]\nmax = [100, 100, 0]\n";
const std::string kSun = "[[light]]\ntype = \"directional\"\ndirection = [0.3, 0.2, -1]\nintensity = 2\n";

}  // namespace

TEST(PathFeatures, DiffusePlaneAlbedoAndNormal) {
    // Every sample's first event is the plane: the averaged albedo is its colour and the
    // normal +z (towards the camera), to float rounding.
    const PathRig rig(top_view(8) + kPlane + kSun);
    const Film film = render_features(rig);
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        EXPECT_NEAR(glm::distance(film.albedo[i], Vec3f(0.8f, 0.5f, 0.2f)), 0.f, 1e-6f) << "pixel " << i;
        EXPECT_NEAR(glm::distance(film.feature_normal[i], Vec3f(0.f, 0.f, 1.f)), 0.f, 1e-6f) << "pixel " << i;
    }
}

TEST(PathFeatures, SmoothGlassIsPassedThrough) {
    // A smooth glass slab (z in [5, 15]) over the plane. Each camera ray meets only delta
    // events until it reaches the plane or leaves upwards: a sample's albedo is the plane's
    // (the smooth dielectric's lobes weigh 1 and the 1/eta^2 of going in cancels going out) or
    // 0, its normal +z or 0. At normal incidence R = 0.04 per face, so about 92 % get through.
    const PathRig rig(top_view(1) + kPlane + kSun +
                      "[[csg]]\nmaterial = { model = \"dielectric\", ior = 1.5, roughness = 0, color = 1 }\n"
                      "[csg.tree]\nprimitive = \"box\"\nmin = [-100, -100, 5]\nmax = [100, 100, 15]\n");
    int through = 0, total = 0;
    for (int s = 0; s < 200; ++s)
        for (int x : {3, 8, 12}) {
            const PixelSample p = rig.sample(x, x, s);
            ++total;
            if (p.albedo == Vec3f(0.f)) {
                EXPECT_EQ(p.feature_normal, Vec3f(0.f)) << "sample " << s;
                continue;
            }
            ++through;
            EXPECT_NEAR(glm::distance(p.albedo, Vec3f(0.8f, 0.5f, 0.2f)), 0.f, 1e-4f) << "sample " << s;
            EXPECT_NEAR(glm::distance(p.feature_normal, Vec3f(0.f, 0.f, 1.f)), 0.f, 1e-5f) << "sample " << s;
        }
    std::printf("%d of %d samples reached the plane through the glass\n", through, total);
    // Binomial(600, ~0.92): 0.85 is more than 6 standard errors (0.011) below.
    EXPECT_GT(through, int(0.85 * total));
}

TEST(PathFeatures, MediumScatteringAlbedoAndGradientNormal) {
    // A dense sphere of medium (sigma_t 20 / mm inside, radius 17.85 mm in a 52^3 phantom, albedo
    // [0.7, 0.4, 0.2]): the centre pixels' rays all scatter in it first, so their albedo is the
    // medium's exactly; the gradient normal where they scatter, just inside the boundary,
    // points outwards: about +z at the centre, tilted towards the pixel off centre.
    const PathRig rig(top_view(8) +
                      "[[volume]]\n[volume.phantom]\nkind = \"sphere\"\ndims = 52\ntype = \"f32\"\nbackground = 0\nmaterial = 1\n"
                      "[volume.medium]\nsigma_t = [{ value = 0, sigma_t = 0 }, { value = 1, sigma_t = 20 }]\n"
                      "albedo = [0.7, 0.4, 0.2]\n" + kSun);
    const Film film = render_features(rig);
    for (int y = 6; y <= 9; ++y)
        for (int x = 6; x <= 9; ++x) {
            const size_t i = film.pixel_index(x, y);
            EXPECT_NEAR(glm::distance(film.albedo[i], Vec3f(0.7f, 0.4f, 0.2f)), 0.f, 1e-6f) << x << ", " << y;
            const Vec3f n = film.feature_normal[i];
            EXPECT_GT(n.z / glm::length(n), 0.95f) << x << ", " << y;
        }
    // Pixel (12, 8) is centred at x = +11.25 mm (image x along world +x): the normal tilts to +x.
    const Vec3f n = glm::normalize(film.feature_normal[film.pixel_index(12, 8)]);
    const float r = 11.25f / 17.85f;
    std::printf("normal at x = 11.25 mm: (%.3f, %.3f, %.3f), a sphere's (%.3f, 0, %.3f)\n", n.x, n.y, n.z, r,
                std::sqrt(1 - r * r));
    EXPECT_GT(glm::dot(n, Vec3f(r, 0.f, std::sqrt(1.f - r * r))), 0.95f);
    // A corner pixel misses the sphere: no event, no features.
    EXPECT_EQ(film.albedo[0], Vec3f(0.f));
    EXPECT_EQ(film.feature_normal[0], Vec3f(0.f));
}

TEST(PathFeatures, VarianceAovMatchesTheBernoulliVariance) {
    // A black box of opacity 0.5 before a white background: a sample is 1 if it passes through
    // both the top and the bottom face (probability p = 1/4; independent numbers, not
    // stratified), else 0, so one sample's variance is p (1 - p) = 3/16 and the mean of N = 16
    // has variance 3/256 per channel. The
    // AOV estimates it per pixel from the two half buffers (8 samples each); over the 32 x 32
    // pixels its mean must be within k = 4 standard errors (their spread / sqrt(pixels)).
    const std::string scene = "[film]\nwidth = 32\nheight = 32\nspp = 16\nbackground = 1\n"
                              "[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 100]\nlook_at = [0, 0, 0]\n"
                              "up = [0, 1, 0]\nview_height = 40\n[render]\nmode = \"path\"\n"
                              "[[csg]]\nmaterial = { model = \"lambertian\", color = 0, opacity = 0.5 }\n"
                              "[csg.tree]\nprimitive = \"box\"\nmin = [-100, -100, -10]\nmax = [100, 100, 0]\n" + kSun;
    const PathRig rig(scene);
    const Film film = render_features(rig);
    double sum = 0, sum2 = 0;
    for (const Vec3f& v : film.variance) {
        EXPECT_EQ(v.x, v.y);  // the channels are one Bernoulli variable
        sum += v.x, sum2 += double(v.x) * v.x;
    }
    const double n = double(film.variance.size()), mean = sum / n;
    const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    const double expected = 3.0 / 256;
    std::printf("variance AOV mean %.6f, expected %.6f, standard error %.6f\n", mean, expected, se);
    EXPECT_NEAR(mean, expected, 4 * se);
    EXPECT_GT(se, 0.0);

    // One pass (spp = 4) has only one half: no estimate, NaN.
    const PathRig one_pass(scene, {"film.spp=4"});
    const Film f1 = render_features(one_pass);
    EXPECT_TRUE(std::isnan(f1.variance[0].x));
}
