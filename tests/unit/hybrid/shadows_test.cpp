// Shadows in the hybrid integrator: surfaces shadow surfaces and the volume, the volume
// attenuates light to surfaces, and clipped-away parts cast nothing. Expected values are
// computed from the shading formula by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "../render_core/test_volumes.h"
#include "render_pixels.h"

using namespace voxray;
using test_hybrid::pixel;
using test_hybrid::render_text;

namespace {

// Looking down (-z) at a white floor at z = 0 (a box z in [-1, 0]); a directional light
// straight down (intensity 1) and an ambient light of 0.25. Floor material: ambient 1,
// diffuse 1, specular 0, so lit = 0.25 + 1, in shadow = 0.25.
const char* kFloor = R"(
[film]
width = 16
height = 16
transparent = true
[camera]
projection = "orthographic"
position = [0, 0, 100]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 16
[[light]]
type = "directional"
direction = [0, 0, -1]
[[light]]
type = "ambient"
intensity = 0.25
[[csg]]
name = "floor"
[csg.material]
color = 1
ambient = 1
diffuse = 1
specular = 0
[csg.tree]
primitive = "box"
min = [-50, -50, -1]
max = [50, 50, 0]
)";

// An opaque occluder over the left half of the view (x < 0), 10 mm above the floor.
const char* kOccluder = R"(
[[csg]]
name = "occluder"
[csg.material]
color = 0.5
[csg.tree]
primitive = "box"
min = [-50, -50, 10]
max = [0, 50, 11]
)";

constexpr float kLit = 1.25f, kShadow = 0.25f;

}  // namespace

TEST(HybridShadows, SurfaceShadowsSurface) {
    // The camera sees the occluder's top on the left; look at the right half and at the
    // occluder-free scene for the lit value, and put the occluder out of view for the shadow.
    const Film lit = render_text(kFloor);
    EXPECT_NEAR(pixel(lit, 4, 8).r, kLit, 1e-4f);
    EXPECT_NEAR(pixel(lit, 12, 8).r, kLit, 1e-4f);
    // The occluder moved up out of the orthographic view's way is still above the left half:
    // render with the camera below it (it is 1 mm thick at z = 10..11, camera at z = 5).
    std::string text = kFloor;
    text.replace(text.find("position = [0, 0, 100]"), 22, "position = [0, 0, 5]  ");
    const Film shadowed = render_text(text + kOccluder);
    EXPECT_NEAR(pixel(shadowed, 3, 8).r, kShadow, 1e-4f) << "left half is under the occluder";
    EXPECT_NEAR(pixel(shadowed, 12, 8).r, kLit, 1e-4f) << "right half is lit";
    // shadows = false: everything lit.
    const Film off = render_text(text + kOccluder + "[render]\nshadows = false\n");
    EXPECT_NEAR(pixel(off, 3, 8).r, kLit, 1e-4f);
}

TEST(HybridShadows, ClippedAwayOccluderCastsNoShadow) {
    std::string text = kFloor;
    text.replace(text.find("position = [0, 0, 100]"), 22, "position = [0, 0, 5]  ");
    // A clip cutting away everything above z = 5 from surfaces removes the occluder; the floor
    // is lit everywhere.
    const Film f = render_text(text + kOccluder + "[[clip]]\npoint = [0, 0, 5]\nnormal = [0, 0, 1]\nsurfaces = true\n");
    EXPECT_NEAR(pixel(f, 3, 8).r, kLit, 1e-4f);
    // The same clip without surfaces = true leaves the occluder and its shadow.
    const Film g = render_text(text + kOccluder + "[[clip]]\npoint = [0, 0, 5]\nnormal = [0, 0, 1]\n");
    EXPECT_NEAR(pixel(g, 3, 8).r, kShadow, 1e-4f);
}

namespace {

// A slab volume above the floor: 41^3 voxels of constant value, spacing 1, centred on
// (0, 0, 30.2), i.e. z in [10.2, 50.2]; constant opacity 0.05 per voxel. The shadow ray from
// the floor (z = 0) straight up samples it at t = 0.5 k: t = 10.5 .. 50, 80 samples.
// The camera at z = 5 looking down sees only the floor.
std::string slab_scene(const std::string& extra) {
    std::string text = kFloor;
    text.replace(text.find("position = [0, 0, 100]"), 22, "position = [0, 0, 5]  ");
    return text + R"(
[[volume]]
file = "in-memory"
translate = [0, 0, 30.2]
[volume.opacity]
points = [{ value = 0, alpha = 0.05 }, { value = 200, alpha = 0.05 }]
)" + extra;
}

}  // namespace

TEST(HybridShadows, VolumeAttenuatesLightToSurfaces) {
    auto slab = [] { return test_fields::sample_field(41, 1.0, VoxelType::f32, [](const Vec3d&) { return 100.0; }); };
    std::vector<Volume> v;
    v.push_back(slab());
    const Film f = render_text(slab_scene(""), std::move(v));
    const float transmitted = std::pow(std::sqrt(1.f - 0.05f), 80.f);  // (1 - a_corrected)^80
    EXPECT_NEAR(pixel(f, 8, 8).r, 0.25f + transmitted, 2e-4f) << "transmittance " << transmitted;
    // Clipping the slab away (clips cut volumes by default) removes its shadow.
    std::vector<Volume> w;
    w.push_back(slab());
    const Film g = render_text(slab_scene("[[clip]]\npoint = [0, 0, 5]\nnormal = [0, 0, 1]\n"), std::move(w));
    EXPECT_NEAR(pixel(g, 8, 8).r, kLit, 1e-4f);
}

TEST(HybridShadows, SurfaceShadowsTheVolume) {
    // A volume f = 100 - x (gradient -x, so the shading normal is +x) seen from -z, lit by a
    // light travelling along -x. An occluder at x in [40, 45], out of the camera's view, sits
    // between the light and the volume. Shadowed, the volume must look exactly as if the
    // directional light were not there; unshadowed it is brighter.
    const std::string base = R"(
[film]
width = 8
height = 8
transparent = true
[camera]
projection = "orthographic"
position = [0, 0, -30.2]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 4
[[volume]]
file = "in-memory"
[volume.opacity]
points = [{ value = 0, alpha = 0.05 }, { value = 200, alpha = 0.05 }]
[[light]]
type = "ambient"
intensity = 0.3
)";
    const std::string light = "[[light]]\ntype = \"directional\"\ndirection = [-1, 0, 0]\n";
    const std::string occluder = "[[csg]]\n[csg.tree]\nprimitive = \"box\"\nmin = [40, -60, -60]\nmax = [45, 60, 60]\n";
    const std::string far_box = "[[csg]]\n[csg.tree]\nprimitive = \"box\"\nmin = [40, -60, 100]\nmax = [45, 60, 110]\n";
    auto ramp = [] { return test_fields::sample_field(41, 1.0, VoxelType::f32, [](const Vec3d& p) { return 100.0 - p.x; }); };
    auto render_with = [&](const std::string& extra) {
        std::vector<Volume> v;
        v.push_back(ramp());
        return pixel(render_text(base + extra, std::move(v)), 4, 4);
    };
    // The box behind the camera's far side in every case, so all three use the hybrid path.
    const Vec4f shadowed = render_with(light + occluder);
    const Vec4f unlit = render_with(far_box);
    const Vec4f lit = render_with(light + far_box);
    EXPECT_NEAR(shadowed.r, unlit.r, 1e-5f);
    EXPECT_NEAR(shadowed.a, unlit.a, 1e-6f);
    EXPECT_GT(lit.r, unlit.r + 0.05f) << "the light must matter where it is not blocked";
}
