// Multifield classification against hand-computed pixels. The drawn volume is 16^3 with 1 mm
// voxels at the origin (index = world), seen along +z by rays from z = -10; step 1 voxel, no
// shading, so a ray composites 16 samples. The fields lie on other grids (other spacing and
// origin) and hold linear functions of world x, which trilinear reconstruction reproduces
// exactly: the colour or opacity a ray sees at (x, y) is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "../io/io_test_util.h"
#include "voxray/film/film.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/phantom/phantom.h"

using namespace voxray;

namespace {

Volume constant_volume(float value) {
    GridGeometry g;
    g.dims = Vec3i(16);
    Volume v(g, VoxelType::f32);
    for (size_t i = 0; i < v.voxel_count(); ++i) v.data<float>()[i] = value;
    v.update_range();
    return v;
}

// value = c0 + c1 * world x on a grid of `dims` samples at `spacing` from `origin`.
void write_ramp(const std::string& path, Vec3i dims, double spacing, Vec3d origin, double c0, double c1) {
    GridGeometry g;
    g.dims = dims;
    g.spacing = Vec3d(spacing);
    g.origin = origin;
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.set_value(i, j, k, c0 + c1 * g.world_from_index(Vec3d(i, j, k)).x);
    v.update_range();
    write_nrrd(v, path, false);
}

const char* kHeader = R"(
[film]
width = 4
height = 4
[camera]
projection = "orthographic"
position = [8, 8, -10]
look_at = [8, 8, 10]
up = [0, 1, 0]
view_height = 2
[render]
mode = "MODE"
absorption_length = 10
)";

std::string header(const std::string& mode = "dvr") {
    std::string s = kHeader;
    s.replace(s.find("MODE"), 4, mode);
    return s;
}

struct Traced {
    PixelSample px;
    uint64_t samples = 0;
};

Traced trace(const std::string& text, Volume volume, Vec3f at) {
    std::vector<Volume> volumes;
    volumes.push_back(std::move(volume));
    const SceneDesc desc = parse_scene(text, "<test>");
    const RenderScene scene = build_scene(desc, std::move(volumes));
    const Camera camera(scene.camera, desc.film.width, desc.film.height);
    const auto integrator = make_integrator(scene, camera);
    Rng rng(1, 0, 0);
    SampleCounters counters;
    Traced out;
    out.px = integrator->trace(Ray{Vec3f(at.x, at.y, -10.f), Vec3f(0, 0, 1)}, rng, counters);
    out.samples = counters.volume_samples;
    return out;
}

// Constant alpha 0.05 per sample; colour = value / 20 * (1, 0.5, 0.25) of the field "heat"
// read from `path` (with `field_keys` added to its [[field]] table).
std::string colour_from_heat(const std::string& path, const std::string& field_keys) {
    return header() + R"(
[[volume]]
name = "part"
file = "in memory"
step = 1
shading = false
termination = 1
[volume.opacity]
points = [{ value = 0, alpha = 0.05 }, { value = 2, alpha = 0.05 }]
[volume.material]
field = "heat"
points = [{ value = 0, color = [0, 0, 0] }, { value = 20, color = [1, 0.5, 0.25] }]
[[field]]
name = "heat"
)" + field_keys + "file = \"" + path + "\"\n";
}

}  // namespace

TEST(MultifieldRender, ColourComesFromAFieldOnAnotherGrid) {
    test::TempDir dir;
    // 9^3 samples at 2.5 mm from (-3, -2, -1): covers the drawn grid; value = 10 + 0.5 x.
    write_ramp(dir.file("ramp.nrrd"), Vec3i(9), 2.5, Vec3d(-3, -2, -1), 10.0, 0.5);
    const std::string text = colour_from_heat(dir.file("ramp.nrrd"), "");
    for (const Vec3f at : {Vec3f(5.3f, 7.7f, 0), Vec3f(0.4f, 12.f, 0), Vec3f(14.9f, 2.2f, 0)}) {
        const Traced t = trace(text, constant_volume(1.f), at);
        EXPECT_EQ(t.samples, 16u);
        const float alpha = 1.f - std::pow(0.95f, 16.f);
        ASSERT_NEAR(t.px.rgba.a, alpha, 1e-5);
        const float w = (10.f + 0.5f * at.x) / 20.f;  // material position of the field value at x
        const Vec3f want = w * Vec3f(1, 0.5f, 0.25f);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(t.px.rgba[c] / t.px.rgba.a, want[c], 2e-5) << "x " << at.x << " channel " << c;
    }
}

TEST(MultifieldRender, OutsideItsGridAFieldReadsOutside) {
    test::TempDir dir;
    // Covers x in [-3, 7] only; beyond, the value `outside` = 4.
    write_ramp(dir.file("ramp.nrrd"), Vec3i(5, 9, 9), 2.5, Vec3d(-3, -2, -1), 10.0, 0.5);
    const std::string text = colour_from_heat(dir.file("ramp.nrrd"), "outside = 4\n");
    const Traced in = trace(text, constant_volume(1.f), Vec3f(6.f, 8.f, 0));
    EXPECT_NEAR(in.px.rgba.r / in.px.rgba.a, (10.f + 3.f) / 20.f, 2e-5);
    const Traced out = trace(text, constant_volume(1.f), Vec3f(10.f, 8.f, 0));
    EXPECT_NEAR(out.px.rgba.r / out.px.rgba.a, 4.f / 20.f, 2e-5);
}

TEST(MultifieldRender, OpacityAndShadingNormalComeFromAnotherField) {
    test::TempDir dir;
    // The drawn volume is 0 everywhere (its own values classify as empty: every macrocell would
    // be skipped); the density field, on a 1.5 mm grid, is 0.02 x. Alpha per sample 0.02 x / 2.
    write_ramp(dir.file("density.nrrd"), Vec3i(13), 1.5, Vec3d(-1, -1, -1), 0.0, 0.02);
    const std::string text = header() + R"(
[[volume]]
name = "part"
file = "in memory"
step = 1
shading = false
termination = 1
[volume.opacity]
field = "density"
points = [{ value = 0, alpha = 0 }, { value = 2, alpha = 1 }]
[volume.material]
points = [{ value = 0, color = [0.3, 0.6, 0.9] }, { value = 1, color = [0.3, 0.6, 0.9] }]
[[field]]
name = "density"
file = ")" + dir.file("density.nrrd") + "\"\n";
    for (const float x : {2.5f, 9.f, 14.f}) {
        const Traced t = trace(text, constant_volume(0.f), Vec3f(x, 6.f, 0));
        EXPECT_EQ(t.samples, 16u) << "the field's values must open the macrocells";
        const float a = 0.02f * x / 2.f;
        EXPECT_NEAR(t.px.rgba.a, 1.f - std::pow(1.f - a, 16.f), 1e-5) << "x " << x;
        EXPECT_NEAR(t.px.rgba.g / t.px.rgba.a, 0.6f, 1e-5);  // the material reads the volume itself
    }
    // The normal AOV follows the opacity field: grad = +x, normal -x (alpha 0.78 > aov_threshold).
    const Traced t = trace(text, constant_volume(0.f), Vec3f(9.f, 6.f, 0));
    EXPECT_NEAR(t.px.normal.x, -1.f, 1e-5);
    EXPECT_NEAR(t.px.normal.y, 0.f, 1e-5);
}

namespace {
// The same image with the classification reading the volume itself and reading a [[field]]
// that holds the same data on the same grid: must agree (the field path changes only where
// values come from).
double identity_difference(const std::string& mode, const std::string& classify, bool opacity, bool material) {
    test::TempDir dir;
    PhantomSpec spec;
    spec.kind = PhantomKind::sphere;
    spec.dims = Vec3i(24);
    spec.type = VoxelType::f32;
    spec.background = 0;
    spec.material = 100;
    write_nrrd(make_phantom(spec), dir.file("sphere.nrrd"), false);
    const std::string base = std::string("[film]\nwidth = 24\nheight = 24\n[render]\nmode = \"") + mode + "\"\niso = 50\n" +
                             "[[volume]]\nname = \"sphere\"\nfile = \"" + dir.file("sphere.nrrd") + "\"\n" + classify;
    auto render_text = [&](const std::string& text) {
        const SceneDesc desc = parse_scene(text, "<test>");
        const RenderScene scene = build_scene(desc);
        Film film(24, 24, AovSet{});
        RenderOptions o;
        o.quiet = true;
        render(scene, film, o);
        return film;
    };
    std::string with = base;
    auto add_field = [&](const char* table) {
        const size_t at = with.find(table);
        if (at == std::string::npos) with += std::string(table) + "\nfield = \"copy\"\n";
        else with.insert(with.find('\n', at) + 1, "field = \"copy\"\n");
    };
    if (opacity) add_field("[volume.opacity]");
    if (material) add_field("[volume.material]");
    with += "[[field]]\nname = \"copy\"\nfile = \"" + dir.file("sphere.nrrd") + "\"\n";
    const Film a = render_text(base), b = render_text(with);
    double worst = 0.0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 4; ++c) worst = std::max(worst, double(std::abs(a.rgba[i][c] - b.rgba[i][c])));
    double sum = 0.0;
    for (const Vec4f& p : a.rgba) sum += p.a + p.r;
    EXPECT_GT(sum, 1.0) << "the image must show something";
    return worst;
}
}  // namespace

TEST(MultifieldRender, AFieldHoldingTheVolumeItselfChangesNothing) {
    const std::string linear = "[volume.opacity]\npoints = [{ value = 20, alpha = 0 }, { value = 80, alpha = 0.4 }]\n"
                               "[volume.material]\npoints = [{ value = 0, color = [1, 0.2, 0.1] }, { value = 100, color = [0.1, 0.4, 1] }]\n";
    const std::string tf2d = "[volume.opacity]\nmethod = \"tf2d\"\n"
                             "widgets = [{ shape = \"box\", value = [10, 90], gradient = [0.2, 1], alpha = 0.5 }]\n";
    EXPECT_LT(identity_difference("dvr", linear, true, true), 2e-6);
    EXPECT_LT(identity_difference("dvr", linear, true, false), 2e-6);
    EXPECT_LT(identity_difference("dvr", linear, false, true), 2e-6);
    EXPECT_LT(identity_difference("dvr", tf2d, true, false), 2e-6);
    EXPECT_LT(identity_difference("absorption", linear, true, true), 2e-6);
    EXPECT_LT(identity_difference("isosurface", linear, false, true), 2e-6);
}
