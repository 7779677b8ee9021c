// The automatic scene of `voxray render FILE` (issue 16): asserted on the rendered image -- the
// air stays transparent and the dense material opaque -- for a two-material part, a signed
// distance (material below the iso value) and a CT-like volume (air, soft tissue, a small dense
// core: a translucent layer over an opaque one); and what counts as a volume, a mesh or a scene.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "voxray/core/error.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/auto_scene.h"
#include "voxray/scene/render_scene.h"
#include "auto_look_util.h"

namespace voxray {
namespace {

// A 64^3 grid of 0.5 mm voxels about the origin with value f(|x|).
template <class F>
Volume radial_volume(F&& f) {
    GridGeometry g;
    g.dims = Vec3i(64);
    g.spacing = Vec3d(0.5);
    g.origin = Vec3d(-15.75);
    Volume v(g, VoxelType::f32);
    float* d = v.data<float>();
    for (int k = 0; k < 64; ++k)
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) d[v.index(i, j, k)] = float(f(glm::length(g.world_from_index(Vec3d(i, j, k)))));
    v.update_range();
    return v;
}

// A smooth step from a (inside r) to b (outside), 0.5 mm wide: a scan's partial-volume edge.
double edge(double r, double radius, double inside, double outside) {
    const double t = 0.5 * (1.0 + std::tanh((r - radius) / 0.5));
    return inside + (outside - inside) * t;
}

Film render_auto(const Volume& v, std::string* text_out = nullptr, SceneDesc* desc_out = nullptr,
                 AutoRender integrator = AutoRender::ray_cast) {
    const std::string text = auto_volume_scene("scan.nrrd", v, "", integrator);
    if (text_out) *text_out = text;
    const SceneDesc desc = parse_scene(text, "<automatic scene>", {"film.width=48", "film.height=48"});
    if (desc_out) *desc_out = desc;
    return test::render_48(desc, {v});
}

using test::brightness;
using test::expect_air_clear_and_core_opaque;

TEST(AutoScene, TwoMaterialPartIsOneOpaqueSurface) {
    const Volume part = radial_volume([](double r) { return edge(r, 10.0, 1000.0, 0.0); });
    std::string text;
    expect_air_clear_and_core_opaque(render_auto(part, &text), "part");
    EXPECT_NE(text.find("Two peaks: one surface at ISO-50"), std::string::npos) << text;
    EXPECT_NE(text.find("the material lies above"), std::string::npos);
}

TEST(AutoScene, SignedDistanceHasItsMaterialBelow) {
    const Volume sdf = radial_volume([](double r) { return std::clamp(r - 10.0, -2.0, 2.0); });
    std::string text;
    expect_air_clear_and_core_opaque(render_auto(sdf, &text), "signed distance");
    EXPECT_NE(text.find("the material lies below"), std::string::npos) << text;
}

TEST(AutoScene, CtGetsATranslucentLayerOverAnOpaqueCore) {
    // Air -1000, soft tissue 40 out to 12 mm, a dense core 1500 of 4 mm radius (a few voxels:
    // no peak of its own, a tail above the soft peak).
    const Volume ct = radial_volume([](double r) { return edge(r, 12.0, edge(r, 4.0, 1500.0, 40.0), -1000.0); });
    std::string text;
    SceneDesc desc;
    const Film f = render_auto(ct, &text, &desc);
    expect_air_clear_and_core_opaque(f, "CT");
    EXPECT_NE(text.find("a CT"), std::string::npos) << text;
    // The classification: air clear, soft tissue a faint layer, the dense core opaque.
    ASSERT_TRUE(desc.volumes.size() == 1 && desc.volumes[0].opacity);
    const OpacityClassifier& tf = *desc.volumes[0].opacity;
    std::printf("CT: alpha %.3f at air, %.3f at soft tissue, %.3f at the core\n", tf(-1000.f, 0.f), tf(40.f, 0.f), tf(1500.f, 0.f));
    EXPECT_EQ(tf(-1000.f, 0.f), 0.f);
    EXPECT_GT(tf(40.f, 0.f), 0.0f);
    EXPECT_LT(tf(40.f, 0.f), 0.1f);
    EXPECT_GT(tf(1500.f, 0.f), 0.8f);
    // Beside the core the soft layer shows: dimmer than the core, brighter than the air.
    float layer = 0;
    for (int x = 2; x < 14; ++x) layer = std::max(layer, brightness(f, x, 24));
    std::printf("CT: the soft layer beside the core: brightness up to %.3f\n", layer);
    EXPECT_GT(layer, 0.005f);
    EXPECT_LT(layer, brightness(f, 24, 24));
}

// Path traced: the same classification as a medium under a key light and a sky. The corners
// see the unlit background through air; the centre the lit material (surface-like scattering on
// the dense surface). 64 spp of a 48^2 film: the centre pixel's noise is a few per cent, far
// below the margins asserted.
TEST(AutoScene, PathTracedLookKeepsAirClearAndMaterialLit) {
    const Volume part = radial_volume([](double r) { return edge(r, 10.0, 1000.0, 0.0); });
    const Volume ct = radial_volume([](double r) { return edge(r, 12.0, edge(r, 4.0, 1500.0, 40.0), -1000.0); });
    for (const Volume* v : {&part, &ct}) {
        std::string text;
        SceneDesc desc;
        const Film f = render_auto(*v, &text, &desc, AutoRender::path);
        EXPECT_EQ(desc.render.mode, RayMode::path);
        EXPECT_NE(text.find("[volume.medium]"), std::string::npos) << text;
        // The centre: the mean of a 5x5 block (Monte Carlo noise averages down).
        float centre = 0;
        for (int y = 22; y < 27; ++y)
            for (int x = 22; x < 27; ++x) centre += brightness(f, x, y) / 25.f;
        const float corner = std::max({brightness(f, 0, 0), brightness(f, 47, 0), brightness(f, 0, 47), brightness(f, 47, 47)});
        std::printf("%s path traced: corner %.4f, centre %.4f\n", v == &part ? "part" : "CT", corner, centre);
        EXPECT_LT(corner, 0.005f) << "the air must stay transparent";
        EXPECT_GT(centre, 0.1f) << "the material must be opaque and lit";
    }
}

TEST(AutoScene, InputKindByNameAndContent) {
    EXPECT_EQ(input_kind("a/b/part.STL"), InputKind::mesh);
    EXPECT_EQ(input_kind("x.ply.gz"), InputKind::mesh);
    EXPECT_EQ(input_kind("ct.nhdr"), InputKind::volume);
    EXPECT_EQ(input_kind("t1.nii.gz"), InputKind::volume);
    EXPECT_EQ(input_kind("scene.toml"), InputKind::scene);
    const auto dir = std::filesystem::temp_directory_path() / "voxray-auto-scene-test";
    std::filesystem::create_directories(dir);
    std::ofstream((dir / "my.scene").string()) << "# a scene\n[film]\nwidth = 8\n";
    std::ofstream((dir / "scan.dat").string()) << "\x01\x02\x03 binary";
    EXPECT_EQ(input_kind((dir / "my.scene").string()), InputKind::scene);
    // DICOM: a folder, a .dcm, and a file known only by "DICM" at byte 128.
    EXPECT_EQ(input_kind(dir.string()), InputKind::volume);
    EXPECT_EQ(input_kind("slice.dcm"), InputKind::volume);
    std::ofstream((dir / "IM0001").string()) << std::string(128, '\0') << "DICM";
    EXPECT_EQ(input_kind((dir / "IM0001").string()), InputKind::volume);
    try {
        input_kind((dir / "scan.dat").string());
        ADD_FAILURE() << "a file of no known kind must be an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("volumes .nrrd .nhdr"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("meshes .stl"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace voxray

namespace voxray {
namespace {

TEST(AutoScene, KeepsTheDicomSeriesAndTheVdbGridItDrew) {
    // The reader's choice goes into the scene, so rendering the written scene reads the same data.
    Volume v = radial_volume([](double r) { return edge(r, 10.0, 1000.0, 0.0); });
    v.metadata["SeriesInstanceUID"] = "1.2.3.4";
    v.metadata["vdb_grid"] = "density (the default, of density, temperature)";
    const std::string text = auto_volume_scene("ct/", v);
    EXPECT_NE(text.find("series = \"1.2.3.4\""), std::string::npos) << text;
    EXPECT_NE(text.find("grid = \"density\""), std::string::npos) << text;
    EXPECT_NE(text.find("name = \"ct\""), std::string::npos) << "a folder's name, not an empty stem";
    const SceneDesc desc = parse_scene(text, "<automatic scene>", {});
    ASSERT_EQ(desc.volumes.size(), 1u);
}

}  // namespace
}  // namespace voxray
