// Two-level volume rendering (seed 001 §III) against pixels computed by hand. The data is an
// in-memory 8 x 8 x 40 volume with 1 mm voxels, nearest reconstruction, step 1 voxel, no
// shading, seen along +z by a ray through voxel column (3, 3) starting at z = -10: the samples
// fall on the voxel centres z = 0..39 (t = 10..49). Slab A is z = 0..19, slab B z = 20..39.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kHeader = R"(
[film]
width = 4
height = 4
[camera]
projection = "orthographic"
position = [3, 3, -10]
look_at = [3, 3, 10]
up = [0, 1, 0]
view_height = 2
[render]
mode = "two_level"
[render.two_level]
global = "GLOBAL"
[[volume]]
phantom = { kind = "sphere", dims = 8 }
reconstruction = "nearest"
step = 1
shading = false
termination = 1
[volume.opacity]
points = [{ value = 0, alpha = 0.1 }, { value = 1000, alpha = 0.1 }]
)";

std::string scene_text(const std::string& global, const std::string& objects) {
    std::string s = kHeader;
    s.replace(s.find("GLOBAL"), 6, global);
    return s + objects;
}

// f(i, j, k) = a for k < 20, b for k >= 20.
Volume slabs(float a, float b, VoxelType type = VoxelType::f32) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 40);
    Volume v(g, type);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v.set_value(i, j, k, k < 20 ? a : b);
    v.update_range();
    return v;
}

PixelSample trace_scene(const SceneDesc& desc, Volume volume, Ray ray = Ray{Vec3f(3, 3, -10), Vec3f(0, 0, 1)}) {
    std::vector<Volume> volumes;
    volumes.push_back(std::move(volume));
    const RenderScene scene = build_scene(desc, std::move(volumes));
    const Camera camera(scene.camera, desc.film.width, desc.film.height);
    const auto integrator = make_integrator(scene, camera);
    Rng rng(1, 0, 0);
    SampleCounters counters;
    return integrator->trace(ray, rng, counters);
}

PixelSample trace_text(const std::string& text, Volume volume) {
    return trace_scene(parse_scene(text, "two_level.toml"), std::move(volume));
}

void expect_pixel(const PixelSample& got, Vec4f want, const char* what, float tol = 1e-5f) {
    std::printf("  %-34s rendered (%.6f %.6f %.6f %.6f)  by hand (%.6f %.6f %.6f %.6f)\n", what, got.rgba.r, got.rgba.g, got.rgba.b,
                got.rgba.a, want.r, want.g, want.b, want.a);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got.rgba[c], want[c], tol) << what << " channel " << c;
}

// Slab A (value 100) in MIP, red, window [0, 200]: representative g = 0.5.
const char* kMipA = R"(
[[volume.object]]
name = "a"
range = [50, 150]
mode = "mip"
color = [1, 0, 0]
window = [0, 200]
OPACITY_A
)";

// Slab B (value 200) in DVR with alpha 0.1 per sample, green: 20 samples.
const char* kDvrB = R"(
[[volume.object]]
name = "b"
range = [150, 250]
mode = "dvr"
EXTRA_B
[volume.object.material]
points = [{ value = 0, color = [0, 1, 0] }, { value = 1000, color = [0, 1, 0] }]
)";

std::string objects(const std::string& opacity_a = "", const std::string& extra_b = "") {
    std::string a = kMipA, b = kDvrB;
    a.replace(a.find("OPACITY_A"), 9, opacity_a);
    b.replace(b.find("EXTRA_B"), 7, extra_b);
    return a + b;
}

}  // namespace

TEST(TwoLevel, MipObjectInFrontOfDvrObjectCompositesRepresentatives) {
    const float a_b = 1.f - std::pow(0.9f, 20.f);  // B's own DVR composite
    const PixelSample px = trace_text(scene_text("dvr", objects()), slabs(100, 200));
    expect_pixel(px, Vec4f(0.5f, 0.5f * a_b, 0.f, 0.5f + 0.5f * a_b), "MIP(A) over DVR(B), global dvr");
    EXPECT_NEAR(px.depth, 10.f, 1e-4f);  // A's maximum: its first sample (all equal)
}

TEST(TwoLevel, MipOfMipShowsTheLargestRepresentative) {
    const std::string b = R"(
[[volume.object]]
name = "b"
range = [150, 250]
mode = "mip"
color = [0, 1, 0]
window = [0, 200]
opacity = 0.7
)";
    std::string a = kMipA;
    a.replace(a.find("OPACITY_A"), 9, "");
    expect_pixel(trace_text(scene_text("mip", a + b), slabs(100, 200)), Vec4f(0.f, 0.7f, 0.f, 0.7f), "MIP of MIP: B (0.7) beats A (0.5)");
    expect_pixel(trace_text(scene_text("dvr", a + b), slabs(100, 200)), Vec4f(0.5f, 0.35f, 0.f, 0.85f), "same objects, global dvr");
}

TEST(TwoLevel, ObjectOpacityWeighsTheRepresentative) {
    const float a_b = 1.f - std::pow(0.9f, 20.f);
    const PixelSample px = trace_text(scene_text("dvr", objects("opacity = 0.5")), slabs(100, 200));
    // A: 0.5 * (0.5 red, 0.5); then B behind 1 - 0.25.
    expect_pixel(px, Vec4f(0.25f, 0.75f * a_b, 0.f, 0.25f + 0.75f * a_b), "A at opacity 0.5");
}

TEST(TwoLevel, XrayIntegratesAConstantSlab) {
    const std::string a = R"(
[[volume.object]]
name = "a"
range = [50, 150]
mode = "xray"
color = [1, 1, 1]
window = [0, 4000]
)";
    // 20 samples of 100 at 1 mm: S = 2000 value x mm = 100 x the 20 mm slab; g = 0.5.
    expect_pixel(trace_text(scene_text("dvr", a), slabs(100, 0)), Vec4f(0.5f, 0.5f, 0.5f, 0.5f), "xray of a 20 mm slab of 100");
}

TEST(TwoLevel, IsosurfaceObjectHitsAtTheRefinedDepth) {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 40);
    Volume ramp(g, VoxelType::f32);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) ramp.set_value(i, j, k, 10.0 * k);
    ramp.update_range();
    const std::string a = R"(
[[volume.object]]
name = "a"
range = [0, 1000]
mode = "isosurface"
iso = 155
color = [1, 1, 1]
)";
    const PixelSample px = trace_text(scene_text("dvr", a), std::move(ramp));
    // f = 10 z crosses 155 at z = 15.5, i.e. t = 25.5 from the ray origin at z = -10.
    std::printf("  isosurface depth: rendered %.6f, by hand 25.5\n", px.depth);
    EXPECT_NEAR(px.depth, 25.5f, 1e-4f);
    EXPECT_FLOAT_EQ(px.rgba.a, 1.f);
}

TEST(TwoLevel, ModulationByValueScalesEachSampleOpacity) {
    // m = (200 - 100) / (300 - 100) = 0.5: B's samples have alpha 0.05.
    const float a_b = 1.f - std::pow(0.95f, 20.f);
    const PixelSample px = trace_text(scene_text("dvr", objects("", "modulate = { by = \"value\", range = [100, 300] }")), slabs(100, 200));
    expect_pixel(px, Vec4f(0.5f, 0.5f * a_b, 0.f, 0.5f + 0.5f * a_b), "B modulated by value");
}

TEST(TwoLevel, ModulationByDistanceToAnotherObject) {
    // B's sample at z = 20 + i lies i + 1 mm from A (z <= 19): m = 1 - (i + 1) / 40 (inverted ramp).
    float transmitted = 1.f;
    for (int i = 0; i < 20; ++i) transmitted *= 1.f - 0.1f * (1.f - float(i + 1) / 40.f);
    const float a_b = 1.f - transmitted;
    const PixelSample px =
        trace_text(scene_text("dvr", objects("", "modulate = { by = \"distance\", object = \"a\", range = [0, 40], invert = true }")), slabs(100, 200));
    expect_pixel(px, Vec4f(0.5f, 0.5f * a_b, 0.f, 0.5f + 0.5f * a_b), "B modulated by distance to A");
}

TEST(TwoLevel, ClippedPartIsHiddenOrDrawnInAnotherMode) {
    // B cut at z = 30 (normal +z): z = 20..30 stays DVR (11 samples), z = 31..39 is cut.
    const float a1 = 1.f - std::pow(0.9f, 11.f);
    const PixelSample hidden =
        trace_text(scene_text("dvr", objects("", "clip = [{ point = [0, 0, 30], normal = [0, 0, 1] }]")), slabs(100, 200));
    expect_pixel(hidden, Vec4f(0.5f, 0.5f * a1, 0.f, 0.5f + 0.5f * a1), "B clipped at z = 30, cut part hidden");
    // The cut part in MIP (window [0, 200]: g = 1) in B's colour, blue.
    const PixelSample other = trace_text(
        scene_text("dvr", objects("", "color = [0, 0, 1]\nwindow = [0, 200]\nclip = [{ point = [0, 0, 30], normal = [0, 0, 1], mode = \"mip\" }]")),
        slabs(100, 200));
    expect_pixel(other, Vec4f(0.5f, 0.5f * a1, 0.5f * (1.f - a1), 1.f), "B clipped at z = 30, cut part in MIP");
}

TEST(TwoLevel, LabelVolumeOnItsOwnGridPicksTheObjects) {
    // All data is 100 (no threshold could split it); a u8 label volume with 2 mm voxels, its
    // origin half a data voxel off, labels 1 for z < 19.5 and 2 beyond (nearest lookup).
    GridGeometry g;
    g.dims = Vec3i(4, 4, 20);
    g.spacing = Vec3d(2.0);
    g.origin = Vec3d(0.5);
    auto labels = std::make_shared<Volume>(g, VoxelType::u8);
    for (int k = 0; k < 20; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) labels->set_value(i, j, k, k < 10 ? 1 : 2);
    labels->update_range();
    std::string text = scene_text("dvr", R"(
[[volume.object]]
name = "a"
label = 1
mode = "mip"
color = [1, 0, 0]
window = [0, 200]
[[volume.object]]
name = "b"
label = 2
mode = "dvr"
[volume.object.material]
points = [{ value = 0, color = [0, 1, 0] }, { value = 1000, color = [0, 1, 0] }]
)");
    SceneDesc desc = parse_scene(text, "two_level.toml");
    desc.volumes[0].label_volume = labels;
    // Data voxel z maps to label index (z - 0.5) / 2: label 1 up to z = 19 (index 9.25), 2 from z = 20 (9.75).
    const float a_b = 1.f - std::pow(0.9f, 20.f);
    expect_pixel(trace_scene(desc, slabs(100, 100)), Vec4f(0.5f, 0.5f * a_b, 0.f, 0.5f + 0.5f * a_b), "label volume 1 = MIP, 2 = DVR");

    auto floats = std::make_shared<Volume>(g, VoxelType::f32);
    desc.volumes[0].label_volume = floats;
    try {
        trace_scene(desc, slabs(100, 100));
        ADD_FAILURE() << "an f32 label volume must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("u8 or u16, got f32"), std::string::npos) << e.what();
    }
}

TEST(TwoLevel, ContourIsBrightAtTheSilhouetteAndDarkAtTheCentre) {
    const std::string text = R"(
[film]
width = 4
height = 4
[camera]
projection = "orthographic"
position = [0, 0, -100]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 2
[render]
mode = "two_level"
[[volume]]
phantom = { kind = "sphere", dims = 48, blur = 2 }
step = 0.25
[[volume.object]]
name = "ball"
range = [1, 1000]
mode = "contour"
color = [1, 1, 1]
sharpness = 4
)";
    const SceneDesc desc = parse_scene(text, "two_level.toml");
    const RenderScene scene = build_scene(desc);
    const Camera camera(scene.camera, 4, 4);
    const auto integrator = make_integrator(scene, camera);
    const Bounds3f b = scene.volumes[0].volume.geometry().world_bounds();
    const Vec3f c = b.center();
    const float radius = 0.5f * (b.hi.x - b.lo.x);
    Rng rng(1, 0, 0);
    SampleCounters counters;
    const float centre = integrator->trace(Ray{Vec3f(c.x, c.y, -100), Vec3f(0, 0, 1)}, rng, counters).rgba.a;
    // The sphere phantom's surface radius is a fraction of the grid half-width; scan outwards
    // for the brightest ray: it lies near the silhouette, where v . n -> 0.
    float best = 0.f, best_x = 0.f;
    for (float x = 0.f; x < radius; x += radius / 64.f) {
        const float g = integrator->trace(Ray{Vec3f(c.x + x, c.y, -100), Vec3f(0, 0, 1)}, rng, counters).rgba.a;
        if (g > best) { best = g; best_x = x; }
    }
    std::printf("  contour: centre %.4f, brightest %.4f at %.2f of the half-width\n", centre, best, best_x / radius);
    EXPECT_LT(centre, 0.02f);       // (1 - |v.n|)^4 = 0 head-on
    EXPECT_GT(best, 0.3f);
    EXPECT_GT(best_x, 0.3f * radius);
}

TEST(TwoLevel, ObjectsNeedTheTwoLevelMode) {
    std::string text = scene_text("dvr", objects());
    text.replace(text.find("mode = \"two_level\""), 18, "mode = \"dvr\"");
    try {
        trace_text(text, slabs(100, 200));
        ADD_FAILURE() << "objects under mode = dvr must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("two_level"), std::string::npos) << e.what();
    }
}
