// The hybrid integrator composites surfaces and volume in depth order. Every expected pixel is
// computed here by hand from the compositing equations, not by the renderer.
#include <gtest/gtest.h>

#include <cmath>

#include "../render_core/test_volumes.h"
#include "render_pixels.h"

using namespace voxray;

namespace {

// A 41^3 volume of constant value centred on the origin (z in [-20, 20]) with a constant
// opacity of 0.05 per voxel and an unshaded grey colour; an orthographic camera at z = -30.2
// looking along +z, so the centre ray meets the volume over t in [10.2, 50.2]: with the default
// step of 0.5 mm its samples are t = 10.5, 11, ..., 50 (80 samples). Surfaces are lit by an
// ambient light only, with ambient = 1, so a surface's colour is its material colour.
const char* kScene = R"(
[film]
width = 9
height = 9
transparent = true
[camera]
projection = "orthographic"
position = [0, 0, -30.2]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 4
[render]
shadows = false
[[volume]]
file = "in-memory"
shading = false
termination = 1.0
[volume.opacity]
points = [{ value = 0, alpha = 0.05 }, { value = 200, alpha = 0.05 }]
[volume.material]
points = [{ value = 0, color = [0.2, 0.4, 0.6] }, { value = 200, color = [0.2, 0.4, 0.6] }]
[[light]]
type = "ambient"
intensity = 1
)";

const Vec3f kVolumeColor(0.2f, 0.4f, 0.6f);
const Vec3f kBoxColor(1.0f, 0.5f, 0.0f);

// The box's material: its colour under the ambient light only.
std::string box(const std::string& lo, const std::string& hi, float opacity) {
    return "[[csg]]\nname = \"box\"\n[csg.material]\ncolor = [1.0, 0.5, 0.0]\nambient = 1\ndiffuse = 0\nspecular = 0\nopacity = " +
           std::to_string(opacity) + "\n[csg.tree]\nprimitive = \"box\"\nmin = " + lo + "\nmax = " + hi + "\n";
}

struct Composite {
    Vec3f color{0.f};
    float alpha = 0.f;
    void over(const Vec3f& c, float a) {
        color += (1.f - alpha) * a * c;
        alpha += (1.f - alpha) * a;
    }
    void volume_samples(int n) {
        const float a = 1.f - std::sqrt(1.f - 0.05f);  // 0.05 per voxel at half-voxel steps
        for (int i = 0; i < n; ++i) over(kVolumeColor, a);
    }
};

Vec4f centre_pixel(const std::string& extra, bool with_volume = true) {
    std::string text = kScene;
    if (!with_volume) {
        const size_t v = text.find("[[volume]]"), l = text.find("[[light]]");
        text.erase(v, l - v);
    }
    std::vector<Volume> vols;
    if (with_volume) vols.push_back(test_fields::sample_field(41, 1.0, VoxelType::f32, [](const Vec3d&) { return 100.0; }));
    return test_hybrid::pixel(test_hybrid::render_text(text + extra, std::move(vols)), 4, 4);
}

void expect_pixel(const Vec4f& got, const Composite& want, float tol = 2e-4f) {
    EXPECT_NEAR(got.r, want.color.r, tol);
    EXPECT_NEAR(got.g, want.color.g, tol);
    EXPECT_NEAR(got.b, want.color.b, tol);
    EXPECT_NEAR(got.a, want.alpha, tol);
}

}  // namespace

TEST(HybridCompositing, VolumeAloneMatchesTheHandComputedSlab) {
    // A [[clip]] that cuts nothing routes the volume through the hybrid integrator.
    Composite want;
    want.volume_samples(80);
    expect_pixel(centre_pixel("[[clip]]\nnormal = [0, 0, 1]\npoint = [0, 0, 100]\n"), want);
}

TEST(HybridCompositing, TranslucentBoxHalfInsideTheVolume) {
    // The box spans z in [0.25, 40]: its front face (t = 30.45) lies inside the volume, its back
    // face (t = 70.2) beyond it. Front to back: 40 volume samples (t = 10.5 .. 30), the front
    // face, 40 samples (t = 30.5 .. 50) seen through it, then the back face.
    Composite want;
    want.volume_samples(40);
    want.over(kBoxColor, 0.4f);
    want.volume_samples(40);
    want.over(kBoxColor, 0.4f);
    const Vec4f got = centre_pixel(box("[-1, -1, 0.25]", "[1, 1, 40]", 0.4f));
    expect_pixel(got, want);

    // What a depth-buffer merge gives (VTK's mappers: the volume composited in front of the
    // first surface, surfaces behind it drawn opaque or not at all) differs by far more than
    // the tolerance: the test would catch that ordering.
    Composite depth_buffer;
    depth_buffer.volume_samples(40);
    depth_buffer.over(kBoxColor, 1.f);
    EXPECT_GT(std::abs(got.r - depth_buffer.color.r) + std::abs(got.a - depth_buffer.alpha), 0.05f);
}

TEST(HybridCompositing, OpaqueSurfaceInsideTheVolumeHidesWhatIsBehind) {
    Composite want;
    want.volume_samples(40);
    want.over(kBoxColor, 1.f);
    expect_pixel(centre_pixel(box("[-1, -1, 0.25]", "[1, 1, 40]", 1.f)), want);
}

TEST(HybridCompositing, TranslucentBoxInFrontOfTheVolume) {
    // Box z in [-29, -25] (t = 1.2 .. 5.2), entirely before the volume: two faces, then the slab.
    Composite want;
    want.over(kBoxColor, 0.3f);
    want.over(kBoxColor, 0.3f);
    want.volume_samples(80);
    expect_pixel(centre_pixel(box("[-1, -1, -29]", "[1, 1, -25]", 0.3f)), want);
}

TEST(HybridCompositing, TranslucentBoxBehindTheVolume) {
    Composite want;
    want.volume_samples(80);
    want.over(kBoxColor, 0.3f);
    want.over(kBoxColor, 0.3f);
    expect_pixel(centre_pixel(box("[-1, -1, 25]", "[1, 1, 30]", 0.3f)), want);
}

TEST(HybridCompositing, SurfacesWithoutAVolume) {
    Composite want;
    want.over(kBoxColor, 0.5f);
    want.over(kBoxColor, 0.5f);
    expect_pixel(centre_pixel(box("[-1, -1, 0]", "[1, 1, 1]", 0.5f), false), want);
}

TEST(HybridCompositing, ClipPlaneCutsTheVolumeAndOptionallySurfaces) {
    // Cut away z > 0 (t > 30.2) from the volume: samples t = 10.5 .. 30 remain (40).
    Composite want;
    want.volume_samples(40);
    expect_pixel(centre_pixel("[[clip]]\nnormal = [0, 0, 1]\npoint = [0, 0, 0]\n" + box("[-1, -1, 5]", "[1, 1, 6]", 1.f)),
                 [&] { Composite c = want; c.over(kBoxColor, 1.f); return c; }());
    // With surfaces = true the box (z in [5, 6]) is cut away too.
    expect_pixel(centre_pixel("[[clip]]\nnormal = [0, 0, 1]\npoint = [0, 0, 0]\nsurfaces = true\n" +
                              box("[-1, -1, 5]", "[1, 1, 6]", 1.f)),
                 want);
}

TEST(HybridCompositing, ClipBoxKeepsOutsideOrInside) {
    // Box clip z in [-10, 10] (t = 20.2 .. 40.2) cut away: samples t = 10.5..20 (20) and
    // 40.5..50 (20) remain.
    Composite outside;
    outside.volume_samples(40);
    expect_pixel(centre_pixel("[[clip]]\nshape = \"box\"\nmin = [-30, -30, -10]\nmax = [30, 30, 10]\n"), outside);
    // keep = "inside": samples t = 20.5 .. 40 (40).
    Composite inside;
    inside.volume_samples(40);
    expect_pixel(centre_pixel("[[clip]]\nshape = \"box\"\nmin = [-30, -30, -10]\nmax = [30, 30, 10]\nkeep = \"inside\"\n"), inside);
}
