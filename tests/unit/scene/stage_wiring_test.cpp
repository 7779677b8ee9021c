// The scene builder wires the stages together: a gradient-dependent classifier gets the
// volume's gradient scale, filters run before classification, sampling choices reach the
// sampler. Checked through build_scene and a render, from scene text.
#include <gtest/gtest.h>

#include "../render_core/test_volumes.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kSphereScene = R"(
[film]
width = 48
height = 48
transparent = true
[camera]
projection = "orthographic"
position = [0, 0, 100]
look_at = [0, 0, 0]
up = [0, 1, 0]
view_height = 40
[[volume]]
file = "in-memory"
shading = false
)";

float centre_alpha(const std::string& extra, Volume volume) {
    SceneDesc d = parse_scene(std::string(kSphereScene) + extra, "wiring.toml");
    std::vector<Volume> vols;
    vols.push_back(std::move(volume));
    RenderScene scene = build_scene(d, std::move(vols));
    Film film(48, 48, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film.rgba[film.pixel_index(24, 24)].a;
}

}  // namespace

TEST(StageWiring, LevoyIsovalueShellIsVisibleThroughARender) {
    // The centre ray crosses the iso-50 shell of the sphere twice; with the gradient scale
    // missing the classifier would see |grad f| = 0 everywhere and draw (almost) nothing.
    const float a = centre_alpha("[volume.opacity]\nmethod = \"levoy-isovalue\"\nisovalues = [{ value = 50, alpha = 0.5, thickness = 1.5 }]\n",
                                 test_fields::sphere_volume(48, 1.0, 15.0, 4.0));
    EXPECT_GT(a, 0.3f);
    // Inside the homogeneous core (value 100, far from 50) nothing is added: a pure-core
    // volume is transparent.
    const float empty = centre_alpha("[volume.opacity]\nmethod = \"levoy-isovalue\"\nisovalues = [{ value = 50 }]\n",
                                     test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d&) { return 100.0; }));
    EXPECT_EQ(empty, 0.f);
}

TEST(StageWiring, LevoyBoundaryShowsOnlyTheTransition) {
    // Region boundary opacity is proportional to |grad f|: the sphere's edge shows, a constant
    // volume does not.
    const std::string tf = "[volume.opacity]\nmethod = \"levoy-boundary\"\nh = 0.5\npoints = [{ value = 0, alpha = 1 }, { value = 100, alpha = 1 }]\n";
    EXPECT_GT(centre_alpha(tf, test_fields::sphere_volume(48, 1.0, 15.0, 4.0)), 0.3f);
    EXPECT_EQ(centre_alpha(tf, test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d&) { return 50.0; })), 0.f);
}

TEST(StageWiring, FiltersRunBeforeClassification) {
    // One bright voxel in an empty volume: opaque without filtering, removed by a median.
    Volume spike = test_fields::sample_field(9, 1.0, VoxelType::u8, [](const Vec3d&) { return 0.0; });
    spike.set_value(4, 4, 4, 255);
    const std::string tf = "[volume.opacity]\npoints = [{ value = 0, alpha = 0 }, { value = 100, alpha = 1 }, { value = 255, alpha = 1 }]\n";
    EXPECT_GT(centre_alpha(tf, spike), 0.5f);
    EXPECT_EQ(centre_alpha("filters = [{ type = \"median\", radius = 1 }]\n" + tf, spike), 0.f);
}

TEST(StageWiring, DefaultClassificationOfAConstantVolumeIsValid) {
    // Default opacity/material points are spread over the value range; a constant volume has
    // none, which must not make the points collide (they must increase strictly).
    for (double v : {0.0, 100.0, -1024.0, 3.0e6}) {
        EXPECT_NO_THROW(default_opacity(v, v)) << v;
        EXPECT_NO_THROW(default_material(v, v)) << v;
    }
}
