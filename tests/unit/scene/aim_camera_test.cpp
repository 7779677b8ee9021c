// aim_camera: a built scene aimed at another view renders exactly what a scene built for that
// view renders (the compare report builds its mesh's BVH once for four views).
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/core/error.h"
#include "voxray/report/view_renders.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/scene/render_scene.h"

namespace voxray {
namespace {

// An irregular tetrahedron (no view of it looks like another) over a small ramp volume.
std::shared_ptr<TriangleMesh> tetrahedron() {
    auto m = std::make_shared<TriangleMesh>();
    m->positions = {{0, 0, 0}, {10, 0, 0}, {2, 7, 0}, {3, 2, 9}};
    m->triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    return m;
}

Volume ramp_volume() {
    GridGeometry g;
    g.dims = Vec3i(16);
    g.spacing = Vec3d(1.0);
    g.origin = Vec3d(-2.0);
    Volume v(g, VoxelType::u8);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) v.set_value(i, j, k, 16.0 * i);
    v.update_range();
    return v;
}

SceneDesc view(const char* dir, const char* up, bool with_volume) {
    std::string text = std::string("[film]\nwidth = 40\nheight = 30\n[camera]\nfov = 30\nview_dir = ") + dir + "\nup = " + up + "\n";
    if (with_volume) text += "[[volume]]\nname = \"v\"\nfile = \"<memory>\"\nstep = 0.5\n";
    SceneDesc d = parse_scene(text, "<aim test>");
    MeshDesc m;
    m.name = "tet";
    m.file = "<memory>";
    m.mesh = tetrahedron();
    d.meshes.push_back(m);
    return d;
}

std::vector<Volume> volumes(bool with_volume) {
    std::vector<Volume> v;
    if (with_volume) v.push_back(ramp_volume());
    return v;
}

Film render_scene(const RenderScene& scene) { return report::render_film(scene); }

double max_abs_difference(const Film& a, const Film& b) {
    double m = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(a.rgba[i][c] - b.rgba[i][c])));
    return m;
}

TEST(AimCamera, AnAimedSceneRendersWhatOneBuiltForTheViewRenders) {
    for (bool with_volume : {false, true}) {
        const SceneDesc front = view("[0, 1, 0]", "[0, 0, 1]", with_volume);
        const SceneDesc top = view("[0, 0, -1]", "[0, 1, 0]", with_volume);
        RenderScene scene = build_scene(front, volumes(with_volume));
        const Film front_image = render_scene(scene);
        aim_camera(scene, top);
        const Film aimed = render_scene(scene);
        const Film built = render_scene(build_scene(top, volumes(with_volume)));
        // Bit for bit: the camera is all that differs, and it is placed by the same code.
        EXPECT_EQ(max_abs_difference(aimed, built), 0.0) << "with volume " << with_volume;
        EXPECT_GT(max_abs_difference(aimed, front_image), 0.1) << "the views must differ, or the test says nothing";
    }
}

TEST(AimCamera, PathTracedScenesToo) {
    // The path tracer turns its headlight along the camera when its integrator is made, so an
    // aimed scene lights the new view as a fresh build does.
    SceneDesc front = view("[0, 1, 0]", "[0, 0, 1]", true), top = view("[0, 0, -1]", "[0, 1, 0]", true);
    for (SceneDesc* d : {&front, &top}) d->render.mode = RayMode::path, d->film.spp = 2;
    RenderScene scene = build_scene(front, volumes(true));
    const Film front_image = render_scene(scene);
    aim_camera(scene, top);
    const Film aimed = render_scene(scene);
    const Film built = render_scene(build_scene(top, volumes(true)));
    EXPECT_EQ(max_abs_difference(aimed, built), 0.0);
    EXPECT_GT(max_abs_difference(aimed, front_image), 0.1);
}

}  // namespace
}  // namespace voxray
