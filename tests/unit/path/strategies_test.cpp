// Determinism and the light-gathering strategies. The same image for any thread count, bit for
// bit; a pixel's sample N the same whatever the sample count. And light sampling alone, BSDF
// sampling alone and their MIS combination converge to the same image -- which checks every
// light's pdf against its sampling, the BSDFs' and phase functions' pdfs against theirs, the
// environment map's importance sampling and the MIS weights, end to end. Means over n samples,
// k = 4 standard errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr double kSigmas = 4.0;

// A lat-long sky, 64 x 32: dim blue above the horizon, a bright warm patch (a low sun-like blob)
// and a dark ground, so importance sampling has something to find.
std::string write_sky(const std::string& dir) {
    const int w = 64, h = 32;
    std::vector<float> px(size_t(w * h * 3));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = &px[size_t((y * w + x) * 3)];
            const bool above = y < h / 2;
            p[0] = above ? 0.2f : 0.05f;
            p[1] = above ? 0.3f : 0.05f;
            p[2] = above ? 0.5f : 0.04f;
            if (std::abs(x - 40) <= 2 && std::abs(y - 11) <= 1) p[0] = 10.f, p[1] = 8.f, p[2] = 6.f;
        }
    // One file per test and process: ctest runs this file's tests in parallel, and a shared
    // name let one test read the sky while another rewrote it.
    const std::string path = dir + "/sky-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" +
                             std::to_string(getpid()) + ".exr";
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
    out->open(path, spec);
    out->write_image(OIIO::TypeDesc::FLOAT, px.data());
    out->close();
    return path;
}

std::string lit_scene(const std::string& sky, const std::string& strategy) {
    return "[film]\nwidth = 12\nheight = 12\n"
           "[camera]\nposition = [0, -90, 25]\nlook_at = [0, 0, 0]\nfov = 30\n"
           "[render]\nmode = \"path\"\n[render.path]\nmax_depth = 6\nstrategy = \"" + strategy + "\"\n"
           "[[light]]\ntype = \"environment\"\nfile = \"" + sky + "\"\nintensity = 1\nrotation = 30\n"
           "[[light]]\ntype = \"sphere\"\nposition = [-30, -20, 40]\nradius = 6\nintensity = 3\n"
           "[[light]]\ntype = \"rect\"\nposition = [30, 0, 35]\nedge_u = [0, 20, 0]\nedge_v = [-10, 0, -10]\nintensity = 2\n"
           "[[volume]]\n[volume.phantom]\nkind = \"torus\"\ndims = 40\n"
           "[volume.medium]\nsigma_t = [{ value = 0, sigma_t = 0 }, { value = 255, sigma_t = 0.15 }]\nalbedo = [0.9, 0.7, 0.5]\n"
           "phase = \"henyey-greenstein\"\ng = 0.4\n"
           "[[csg]]\nname = \"floor\"\n[csg.material]\nmodel = \"plastic\"\ncolor = [0.5, 0.6, 0.5]\nroughness = 0.3\n"
           "[csg.tree]\nprimitive = \"box\"\nmin = [-60, -60, -24]\nmax = [60, 60, -21]\n"
           "[[csg]]\nname = \"ball\"\n[csg.material]\nmodel = \"conductor\"\nmetal = \"gold\"\nroughness = 0.4\n"
           "[csg.tree]\nprimitive = \"sphere\"\ncenter = [12, 10, -12]\nradius = 8\n";
}

}  // namespace

TEST(PathDeterminism, SameImageForAnyThreadCount) {
    const std::string dir = ::testing::TempDir();
    const PathRig rig(lit_scene(write_sky(dir), "mis"), {"film.spp=3"});
    const Film one = rig.render(1), two = rig.render(2);
    ASSERT_EQ(one.rgba.size(), two.rgba.size());
    for (size_t i = 0; i < one.rgba.size(); ++i) ASSERT_EQ(one.rgba[i], two.rgba[i]) << "pixel " << i;
}

TEST(PathDeterminism, SampleDoesNotDependOnTheSampleCount) {
    const std::string dir = ::testing::TempDir();
    const PathRig four(lit_scene(write_sky(dir), "mis"), {"film.spp=4"});
    const PathRig many(lit_scene(write_sky(dir), "mis"), {"film.spp=256"});
    for (int s = 0; s < 4; ++s)
        for (int x = 0; x < 12; x += 5) EXPECT_EQ(four.sample(x, 6, s).rgba, many.sample(x, 6, s).rgba) << "sample " << s;
}

TEST(PathStrategies, LightBsdfAndMisConvergeToTheSameImage) {
    const std::string dir = ::testing::TempDir();
    const std::string sky = write_sky(dir);
    const PathRig mis(lit_scene(sky, "mis")), light(lit_scene(sky, "light")), bsdf(lit_scene(sky, "bsdf"));
    const int n = 3000;
    double worst = 0.0, var_mis = 0.0, var_light = 0.0, var_bsdf = 0.0;
    int compared = 0;
    for (int y = 0; y < 12; y += 2)
        for (int x = 0; x < 12; x += 2) {
            const auto me = mis.pixel_rgba(x, y, n), le = light.pixel_rgba(x, y, n), be = bsdf.pixel_rgba(x, y, n);
            for (int c = 0; c < 3; c += 2) {
                const Estimate &m = me[size_t(c)], &l = le[size_t(c)], &b = be[size_t(c)];
                const double zl = (l.mean - m.mean) / std::hypot(l.stderr_, m.stderr_, 1e-9);
                const double zb = (b.mean - m.mean) / std::hypot(b.stderr_, m.stderr_, 1e-9);
                EXPECT_LT(std::abs(zl), kSigmas) << "light vs mis at " << x << ", " << y << " channel " << c << ": " << l.mean << " vs " << m.mean;
                EXPECT_LT(std::abs(zb), kSigmas) << "bsdf vs mis at " << x << ", " << y << " channel " << c << ": " << b.mean << " vs " << m.mean;
                var_mis += m.variance;
                var_light += l.variance;
                var_bsdf += b.variance;
                worst = std::max({worst, std::abs(zl), std::abs(zb)});
                ++compared;
            }
        }
    EXPECT_EQ(compared, 72);
    // Over the image MIS is less noisy than either strategy alone (not a theorem per pixel: a
    // pixel mostly seeing the sky directly can favour one strategy).
    EXPECT_LT(var_mis, var_light);
    EXPECT_LT(var_mis, var_bsdf);
    std::printf("largest |z| over %d pixel channels: %.2f; summed sample variance mis %.4f, light %.4f, bsdf %.4f\n",
                compared, worst, var_mis, var_light, var_bsdf);
}

