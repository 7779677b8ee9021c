// The opacity unit distance: a classifier's alpha is the opacity of a length in mm, so one
// phantom scanned at two resolutions looks the same. Without the key the unit is one voxel
// (the old behaviour, kept for existing scenes), and the finer scan is more opaque.
#include <gtest/gtest.h>

#include <string>

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

// A sphere phantom of radius 0.7 x 15.5 = 10.85 mm (the same at both resolutions), unshaded,
// alpha 0.05 in full material; `unit` is the opacity_unit_distance line, or empty.
std::string sphere_scene(int dims, double spacing, const std::string& unit) {
    return "[film]\nwidth = 8\nheight = 8\n"
           "[camera]\nprojection = \"orthographic\"\nposition = [0, -100, 0]\nlook_at = [0, 0, 0]\nview_height = 40\n"
           "[[volume]]\nstep = 0.25\nshading = false\ntermination = 1.0\n" + unit +
           "\n[volume.phantom]\nkind = \"sphere\"\ndims = " + std::to_string(dims) + "\nspacing = " + std::to_string(spacing) +
           "\n[volume.opacity]\npoints = [{ value = 0, alpha = 0 }, { value = 127, alpha = 0 }, { value = 128, alpha = 0.05 }, "
           "{ value = 255, alpha = 0.05 }]\n";
}

// The accumulated opacity of the ray through the sphere's centre.
float centre_alpha(const std::string& text) {
    const RenderScene scene = build_scene(parse_scene(text, "<test>"));
    const Camera camera(scene.camera, 8, 8);
    const auto integrator = make_integrator(scene, camera);
    Rng rng(1, 0, 0);
    SampleCounters counters;
    return integrator->trace(Ray{Vec3f(0.f, -100.f, 0.f), Vec3f(0.f, 1.f, 0.f)}, rng, counters).rgba.a;
}

}  // namespace

TEST(OpacityUnitDistance, SameOpacityAtTwoResolutions) {
    const float coarse = centre_alpha(sphere_scene(32, 1.0, "opacity_unit_distance = 1.0"));
    const float fine = centre_alpha(sphere_scene(63, 0.5, "opacity_unit_distance = 1.0"));
    // About 21.7 mm of material at alpha 0.05 per mm: 1 - 0.95^21.7 = 0.672. The two scans
    // differ only in where their partial-volume edges fall (a fraction of a voxel per side).
    EXPECT_NEAR(coarse, 1.f - std::pow(0.95f, 21.7f), 0.02f);
    EXPECT_NEAR(fine, coarse, 0.01f) << "coarse " << coarse << ", fine " << fine;
}

TEST(OpacityUnitDistance, DefaultIsOneVoxel) {
    const float coarse = centre_alpha(sphere_scene(32, 1.0, ""));
    const float fine = centre_alpha(sphere_scene(63, 0.5, ""));
    // Per voxel: the 0.5 mm scan has twice the voxels through the same sphere.
    EXPECT_NEAR(coarse, 1.f - std::pow(0.95f, 21.7f), 0.02f);
    EXPECT_NEAR(fine, 1.f - std::pow(0.95f, 2.f * 21.7f), 0.02f);
    // The default equals giving the smallest spacing explicitly, bit for bit.
    EXPECT_EQ(fine, centre_alpha(sphere_scene(63, 0.5, "opacity_unit_distance = 0.5")));
}

TEST(OpacityUnitDistance, RejectsNonPositive) {
    EXPECT_THROW(parse_scene(sphere_scene(32, 1.0, "opacity_unit_distance = 0"), "<test>"), Error);
}
