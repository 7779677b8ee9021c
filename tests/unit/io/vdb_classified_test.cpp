// voxray render --save-volume: the drawn volume's extinction as the renderer classifies it,
// against sigma_t computed here from the scene's own numbers -- -ln(1 - alpha) / l for the ray
// caster's linear opacity, the medium's sigma_t curve times density_scale for the path tracer --
// and read back from the VDB written by save_classified_volume.
#include <cmath>

#include "io_test_util.h"
#include "voxray/scene/classified_extinction.h"
#include "voxray/scene/scene_desc.h"

namespace voxray {
namespace {

const char* kVolume = R"(
[[volume]]
name = "ball"
opacity_unit_distance = 2.0
[volume.phantom]
kind = "sphere"
dims = 12
spacing = 0.5
[volume.opacity]
points = [ { value = 0, alpha = 0 }, { value = 255, alpha = 0.8 } ]
)";

TEST(VdbSaveVolume, RayCasterExtinctionIsMinusLogOneMinusAlphaOverTheUnitDistance) {
    const RenderScene scene = build_scene(parse_scene(kVolume, "<test>"));
    const Volume sigma = classified_extinction(scene.volumes.at(0));
    const Volume& v = scene.volumes.at(0).volume;
    ASSERT_EQ(sigma.dims(), v.dims());
    double max_rel = 0, top = 0;
    for (int k = 0; k < v.dims().z; ++k)
        for (int j = 0; j < v.dims().y; ++j)
            for (int i = 0; i < v.dims().x; ++i) {
                const double alpha = 0.8 * v.value(i, j, k) / 255.0;
                const double expect = -std::log1p(-alpha) / 2.0;
                top = std::max(top, expect);
                max_rel = std::max(max_rel, std::abs(sigma.value(i, j, k) - expect) / std::max(expect, 1e-3));
            }
    EXPECT_LT(max_rel, 1e-5);
    EXPECT_GT(top, 0.5);  // the sphere's inside: -ln(0.2) / 2 = 0.80 per mm

    test::TempDir dir;
    save_classified_volume(scene, dir.file("sigma.vdb"));
    const Volume back = read_volume(dir.file("sigma.vdb"));
    EXPECT_EQ(back.value_unit, "1/mm");
    EXPECT_EQ(back.geometry().origin, v.geometry().origin);
    EXPECT_EQ(back.geometry().spacing, v.geometry().spacing);
    uint64_t differ = 0;
    for (int k = 0; k < v.dims().z; ++k)
        for (int j = 0; j < v.dims().y; ++j)
            for (int i = 0; i < v.dims().x; ++i) differ += back.value(i, j, k) != sigma.value(i, j, k);
    EXPECT_EQ(differ, 0u);
}

TEST(VdbSaveVolume, PathTracerExtinctionIsTheMediumCurveTimesDensityScale) {
    const std::string text = std::string("[render]\nmode = \"path\"\n") + kVolume + R"(
[volume.medium]
density_scale = 3.0
sigma_t = [ { value = 0, sigma_t = 0 }, { value = 255, sigma_t = 2 } ]
)";
    const RenderScene scene = build_scene(parse_scene(text, "<test>"));
    const Volume sigma = classified_extinction(scene.volumes.at(0));
    const Volume& v = scene.volumes.at(0).volume;
    double max_err = 0;
    for (int k = 0; k < v.dims().z; ++k)
        for (int j = 0; j < v.dims().y; ++j)
            for (int i = 0; i < v.dims().x; ++i)
                max_err = std::max(max_err, std::abs(sigma.value(i, j, k) - 3.0 * 2.0 * v.value(i, j, k) / 255.0));
    EXPECT_LT(max_err, 1e-5);
    EXPECT_GT(sigma.max_value(), 5.0);
}

TEST(VdbSaveVolume, ASceneWithoutAVolumeIsAnError) {
    const RenderScene scene = build_scene(parse_scene("[[csg]]\nname = \"b\"\ntree = { primitive = \"sphere\", center = [0, 0, 0], radius = 1 }\n", "<test>"));
    test::TempDir dir;
    EXPECT_THROW(save_classified_volume(scene, dir.file("x.vdb")), Error);
}

}  // namespace
}  // namespace voxray
