// One transfer function, two integrators (DESIGN): the path tracer's extinction is
// sigma_t = -ln(1 - alpha) / l, so a camera ray's transmittance -- the path-traced image's
// alpha, 1 where the ray meets a real collision -- equals the ray caster's accumulated opacity
// in the limit of a fine step. And with the opacity unit distance in mm, one phantom at two
// resolutions has the same transmittance in the path tracer too.
#include <gtest/gtest.h>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

constexpr double kSigmas = 4.0;

// A blurred sphere phantom with a two-level opacity classifier, unshaded, no early termination;
// `mode` and `extra` set the rest.
std::string sphere_scene(const std::string& mode, int dims, double spacing, const std::string& extra) {
    return "[film]\nwidth = 8\nheight = 8\n"
           "[camera]\nprojection = \"orthographic\"\nposition = [0, -100, 0]\nlook_at = [0, 0, 0]\nview_height = 28\n"
           "[render]\nmode = \"" + mode + "\"\n"
           "[[volume]]\nshading = false\ntermination = 1.0\n" + extra +
           "\n[volume.phantom]\nkind = \"sphere\"\nblur = 2\ndims = " + std::to_string(dims) +
           "\nspacing = " + std::to_string(spacing) + "\n"
           "[volume.opacity]\npoints = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.02 }, { value = 200, alpha = 0.08 }, "
           "{ value = 255, alpha = 0.12 }]\n";
}

}  // namespace

TEST(PathTransmittance, AlphaEqualsTheFineStepRayCaster) {
    const PathRig caster(sphere_scene("dvr", 48, 0.6, "step = 0.02"));
    const PathRig path(sphere_scene("path", 48, 0.6, ""));
    int checked = 0;
    for (int y = 1; y < 8; y += 2)
        for (int x = 1; x < 8; x += 2) {
            // The ray caster's ray goes through the pixel centre; the path tracer jitters over the
            // pixel, so compare against the caster's mean over the same jitter (16 x 16 centres).
            double caster_mean = 0.0;
            {
                SampleCounters c;
                for (int j = 0; j < 16; ++j)
                    for (int i = 0; i < 16; ++i) {
                        const Ray ray = caster.camera->generate(float(x) + (i + 0.5f) / 16.f, float(y) + (j + 0.5f) / 16.f);
                        Rng rng(1, 0, 0);
                        caster_mean += caster.integrator->trace(ray, rng, c).rgba.a;
                    }
                caster_mean /= 256.0;
            }
            const Estimate a = path.pixel(x, y, 8000, 3);
            EXPECT_NEAR(a.mean, caster_mean, kSigmas * a.stderr_ + 2e-3) << "pixel " << x << ", " << y;
            if (caster_mean > 0.05) ++checked;
        }
    EXPECT_GT(checked, 6);
}

TEST(PathTransmittance, SameOpacityAtTwoResolutions) {
    // The same 15.5 mm-half-extent grid sampled at 0.5 mm and 1 mm, opacity per mm.
    const PathRig coarse(sphere_scene("path", 32, 1.0, "opacity_unit_distance = 1.0"));
    const PathRig fine(sphere_scene("path", 63, 0.5, "opacity_unit_distance = 1.0"));
    for (int x : {2, 4}) {
        const Estimate a = coarse.pixel(x, 4, 8000, 3), b = fine.pixel(x, 4, 8000, 3);
        // Partial-volume edges fall differently on the two grids: allow 0.01 besides the noise.
        EXPECT_NEAR(a.mean, b.mean, kSigmas * std::hypot(a.stderr_, b.stderr_) + 0.01) << "pixel " << x;
        EXPECT_GT(a.mean, 0.3);
    }
}
