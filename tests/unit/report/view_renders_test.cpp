// report::ViewRenders: the views of one mesh from one built scene, each the image a scene built
// for that view alone gives; a view with other settings gets a scene of its own.
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/report/view_renders.h"
#include "voxray/scene/scene_desc.h"

namespace voxray {
namespace {

MeshDesc wedge() {
    auto m = std::make_shared<TriangleMesh>();
    m->positions = {{0, 0, 0}, {8, 0, 0}, {0, 5, 0}, {0, 0, 3}};
    m->triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    MeshDesc d;
    d.name = "wedge";
    d.file = "<memory>";
    d.mesh = m;
    return d;
}

SceneDesc view_text(int width, const char* dir, int spp = 1) {
    return parse_scene("[film]\nwidth = " + std::to_string(width) + "\nheight = 24\nspp = " + std::to_string(spp) +
                           "\n[camera]\nfov = 30\nview_dir = " + dir + "\n",
                       "<view test>");
}

Film alone(SceneDesc d) {
    d.meshes.push_back(wedge());
    return report::render_film(build_scene(d, std::vector<Volume>{}));
}

bool same_pixels(const Film& a, const Film& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        if (a.rgba[i] != b.rgba[i]) return false;
    return true;
}

TEST(ViewRenders, EachViewIsWhatItsOwnSceneRenders) {
    report::ViewRenders renders({wedge()});
    const char* dirs[] = {"[0, 1, 0]", "[-1, 0, 0]", "[0, 0, -1]"};
    for (const char* dir : dirs) EXPECT_TRUE(same_pixels(renders.render(view_text(32, dir)), alone(view_text(32, dir)))) << dir;
    // Other settings (film width, samples per pixel) cannot reuse the scene: built anew.
    EXPECT_TRUE(same_pixels(renders.render(view_text(40, dirs[0])), alone(view_text(40, dirs[0]))));
    EXPECT_TRUE(same_pixels(renders.render(view_text(40, dirs[1], 4)), alone(view_text(40, dirs[1], 4))));
    EXPECT_FALSE(same_pixels(alone(view_text(32, dirs[0])), alone(view_text(32, dirs[1])))) << "the views must differ";
}

}  // namespace
}  // namespace voxray
