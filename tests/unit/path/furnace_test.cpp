// White furnaces: a closed medium or surface that absorbs nothing, in a uniform environment of
// radiance L, shows L in every pixel -- whatever the light transport inside, energy is
// conserved and nothing is counted twice (MIS weights sum to one). A camera ray that misses
// sees L directly. Each pixel is a mean of n samples; the test allows k = 4 standard errors.
#include <gtest/gtest.h>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr double kSigmas = 4.0;
constexpr float kSky = 0.5f;

std::string furnace_header() {
    return "[film]\nwidth = 16\nheight = 16\n"
           "[camera]\nposition = [0, -120, 30]\nlook_at = [0, 0, 0]\nfov = 20\n"
           "[render]\nmode = \"path\"\n[render.path]\nmax_depth = 1000\n"
           "[[light]]\ntype = \"environment\"\nintensity = " + std::to_string(kSky) + "\n";
}

// Checks a 4x4 grid of pixels across the image (some on the object, some beside it).
void expect_furnace(const PathRig& rig, int n, const std::string& what) {
    for (int y = 1; y < 16; y += 4)
        for (int x = 1; x < 16; x += 4)
            for (int c = 0; c < 3; ++c) {
                const Estimate e = rig.pixel(x, y, n, c);
                EXPECT_NEAR(e.mean, kSky, kSigmas * e.stderr_ + 1e-5)
                    << what << " pixel (" << x << ", " << y << ") channel " << c << ": " << e.mean << " +- " << e.stderr_;
            }
}

// A 24 mm box of homogeneous medium of albedo 1 (a constant phantom), sigma_t per mm.
std::string white_box(double sigma_t, const std::string& extra = "") {
    return "[[volume]]\n[volume.phantom]\nkind = \"sphere\"\ndims = 25\nbackground = 10\nmaterial = 10\n"
           "[volume.medium]\nsigma_t = [{ value = 0, sigma_t = " + std::to_string(sigma_t) + " }]\nalbedo = [1, 1, 1]\n" + extra;
}

// A CSG sphere of the given material (table body) and radius.
std::string sphere(const std::string& material, double radius = 12) {
    return "[[csg]]\n[csg.material]\n" + material + "\n[csg.tree]\nprimitive = \"sphere\"\nradius = " + std::to_string(radius) + "\n";
}

}  // namespace

TEST(PathFurnace, ScatteringMediumOfAlbedoOne) {
    // A 24 mm box of sigma_t = 0.3 per mm (optical depth 7 across): many scattering events per path.
    const PathRig rig(furnace_header() + white_box(0.3));
    expect_furnace(rig, 600, "medium");
}

TEST(PathFurnace, HenyeyGreensteinMediumOfAlbedoOne) {
    const PathRig rig(furnace_header() + white_box(0.03, "phase = \"henyey-greenstein\"\ng = 0.7\n"));
    expect_furnace(rig, 600, "HG medium");
}

TEST(PathFurnace, LambertianSphereOfAlbedoOne) {
    const PathRig rig(furnace_header() + sphere("model = \"lambertian\"\ncolor = [1, 1, 1]"));
    expect_furnace(rig, 400, "lambertian");
}

TEST(PathFurnace, SmoothDielectricSphere) {
    // R + T = 1 at every interface: a glass ball disappears in a uniform sky.
    const PathRig rig(furnace_header() + sphere("model = \"dielectric\"\nior = 1.5\nroughness = 0\ncolor = [1, 1, 1]"));
    expect_furnace(rig, 400, "smooth dielectric");
}

TEST(PathFurnace, SmoothMirrorSphere) {
    const PathRig rig(furnace_header() + sphere("model = \"conductor\"\nroughness = 0\ncolor = [1, 1, 1]"));
    expect_furnace(rig, 50, "mirror");
}

TEST(PathFurnace, GlassSphereInsideScatteringMedium) {
    // The nesting rule: the medium goes on inside the glass, so the furnace still holds.
    const PathRig rig(furnace_header() + white_box(0.04) +
                      sphere("model = \"dielectric\"\nior = 1.4\nroughness = 0.2\ncolor = [1, 1, 1]", 7));
    // A rough dielectric loses a little energy to single-scattering microfacets; allow 3 %.
    for (int y = 5; y < 12; y += 3)
        for (int x = 5; x < 12; x += 3) {
            const Estimate e = rig.pixel(x, y, 500, 1);
            EXPECT_LE(e.mean, kSky + kSigmas * e.stderr_) << "pixel " << x << ", " << y;
            EXPECT_GE(e.mean, 0.97 * kSky - kSigmas * e.stderr_) << "pixel " << x << ", " << y;
        }
}
