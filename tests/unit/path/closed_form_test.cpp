// The path tracer against closed forms: Beer-Lambert transmission through an absorbing slab,
// single scattering in a thin homogeneous slab under a sun (isotropic and Henyey-Greenstein),
// and a Lambertian sphere under a sun across its terminator. Each pixel is a mean of n samples;
// assertions allow k = 4 standard errors (plus the stated quadrature error where there is one).
#include <gtest/gtest.h>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr double kSigmas = 4.0;
constexpr double kPiD = 3.14159265358979323846;

// A homogeneous slab: a constant phantom of 61 x 61 x (thickness + 1) voxels of 1 mm, i.e.
// z in [-thickness/2, thickness/2], 60 mm wide; seen from above by an orthographic camera.
std::string slab_scene(int thickness, const std::string& medium, const std::string& lights, int max_depth) {
    return "[film]\nwidth = 8\nheight = 8\n"
           "[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 100]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\n"
           "view_height = 8\n"
           "[render]\nmode = \"path\"\n[render.path]\nmax_depth = " + std::to_string(max_depth) + "\n"
           "[[volume]]\n[volume.phantom]\nkind = \"sphere\"\ndims = [61, 61, " + std::to_string(thickness + 1) + "]\n"
           "background = 1\nmaterial = 1\n[volume.medium]\n" + medium + "\n" + lights;
}

}  // namespace

TEST(PathClosedForm, BeerLambertThroughAbsorbingSlab) {
    // Albedo 0, sigma_t = 0.1 / mm, 10 mm thick, in a sky of radiance 1: L = exp(-1), and the
    // camera ray's alpha (1 where it is absorbed) is 1 - exp(-1).
    const PathRig rig(slab_scene(10, "sigma_t = [{ value = 0, sigma_t = 0.1 }]\nalbedo = [0, 0, 0]",
                                 "[[light]]\ntype = \"environment\"\nintensity = 1\n", 16));
    const double t = std::exp(-1.0);
    for (int x : {1, 4, 6}) {
        const Estimate l = rig.pixel(x, x, 4000, 1);
        const Estimate a = rig.pixel(x, x, 4000, 3);
        EXPECT_NEAR(l.mean, t, kSigmas * l.stderr_) << "radiance";
        EXPECT_NEAR(a.mean, 1.0 - t, kSigmas * a.stderr_) << "alpha";
    }
}

TEST(PathClosedForm, SingleScatteringInThinSlabUnderSun) {
    // Camera looking down (-z), sun from 40 degrees off the zenith, irradiance E; one scattering
    // event (max_depth = 1). Along the camera ray, depth s below the top face:
    //   L = int_0^d sigma e^{-sigma s} a p E e^{-sigma s / mu} ds
    //     = a p E (1 - e^{-sigma d (1 + 1/mu)}) / (1 + 1/mu),   mu = cos 40 deg,
    // p the phase function at the scattering angle between the sun's travel and -z.
    const double sigma = 0.2, d = 4.0, a = 0.8, E = 10.0, theta = 40.0 * kPiD / 180.0, mu = std::cos(theta);
    const std::string sun = "[[light]]\ntype = \"directional\"\nintensity = 10\ndirection = [" +
                            std::to_string(-std::sin(theta)) + ", 0, " + std::to_string(-mu) + "]\n";
    const double depth_factor = (1.0 - std::exp(-sigma * d * (1.0 + 1.0 / mu))) / (1.0 + 1.0 / mu);
    struct Case {
        std::string phase;
        double p;
    };
    // The scattering angle: the sun's light travels along (-sin, 0, -mu), leaves along +z.
    const double cos_scatter = -mu;
    const double g = 0.5;
    const double hg = (1 - g * g) / (4 * kPiD * std::pow(1 + g * g - 2 * g * cos_scatter, 1.5));
    const Case cases[] = {{"", 1.0 / (4 * kPiD)}, {"phase = \"henyey-greenstein\"\ng = 0.5", hg}};
    for (const Case& c : cases) {
        const PathRig rig(slab_scene(4, "sigma_t = [{ value = 0, sigma_t = 0.2 }]\nalbedo = [0.8, 0.8, 0.8]\n" + c.phase, sun, 1));
        const double expected = a * c.p * E * depth_factor;
        for (int x : {2, 5}) {
            const Estimate e = rig.pixel(x, x, 6000, 0);
            EXPECT_NEAR(e.mean, expected, kSigmas * e.stderr_) << (c.phase.empty() ? "isotropic" : c.phase);
        }
    }
}

TEST(PathClosedForm, LambertianSphereUnderSunAcrossTheTerminator) {
    // A sphere of radius 10, albedo 0.7, sun of irradiance 5 travelling along -l; orthographic
    // view along +y. Radiance rho / pi E max(0, n . l) at each visible point; the pixel's
    // expectation is its area average, by a 32 x 32 midpoint rule (error < 1e-4 here: the
    // radiance is continuous, with a kink at the terminator). Only pixels wholly on the disk.
    const int size = 24;
    const double view = 24.0, R = 10.0, rho = 0.7, E = 5.0;
    const Vec3d l = glm::normalize(Vec3d(1.0, -0.4, 0.3));  // towards the sun, lit from the camera's right
    const std::string scene =
        "[film]\nwidth = 24\nheight = 24\n"
        "[camera]\nprojection = \"orthographic\"\nposition = [0, -100, 0]\nlook_at = [0, 0, 0]\nup = [0, 0, 1]\nview_height = 24\n"
        "[render]\nmode = \"path\"\n"
        "[[light]]\ntype = \"directional\"\nintensity = 5\ndirection = [" +
        std::to_string(-l.x) + ", " + std::to_string(-l.y) + ", " + std::to_string(-l.z) + "]\n"
        "[[csg]]\n[csg.material]\nmodel = \"lambertian\"\ncolor = [0.7, 0.7, 0.7]\n[csg.tree]\nprimitive = \"sphere\"\nradius = 10\n";
    const PathRig rig(scene);
    const double px = view / size;
    int checked = 0, lit = 0, dark = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // Image x runs along world +x, image y down along world -z.
            const double x0 = -view / 2 + x * px, z0 = view / 2 - (y + 1) * px;
            bool inside = true;
            for (int c = 0; c < 4; ++c) {
                const double cx = x0 + (c & 1) * px, cz = z0 + (c >> 1) * px;
                inside = inside && cx * cx + cz * cz < (R - 0.05) * (R - 0.05);
            }
            if (!inside) continue;
            double truth = 0.0;
            for (int j = 0; j < 32; ++j)
                for (int i = 0; i < 32; ++i) {
                    const double wx = x0 + (i + 0.5) * px / 32, wz = z0 + (j + 0.5) * px / 32;
                    const Vec3d n(wx / R, -std::sqrt(std::max(0.0, 1.0 - (wx * wx + wz * wz) / (R * R))), wz / R);
                    truth += rho / kPiD * E * std::max(0.0, glm::dot(n, l));
                }
            truth /= 32.0 * 32.0;
            const Estimate e = rig.pixel(x, y, 256, 0);
            EXPECT_NEAR(e.mean, truth, kSigmas * e.stderr_ + 1e-4) << "pixel " << x << ", " << y;
            ++checked;
            (truth > 0.05 ? lit : dark) += 1;
        }
    EXPECT_GT(checked, 200);
    EXPECT_GT(lit, 50);
    EXPECT_GT(dark, 20);  // the terminator crosses the disk
}
