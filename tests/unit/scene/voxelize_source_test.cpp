// [volume.voxelize]: a volume made from one of the scene's own [[csg]] solids, checked against
// the solid's closed-form volume, and the error for a name the scene does not have.
#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/scene/render_scene.h"

namespace voxray {
namespace {

const char* kScene = R"(
[[csg]]
name = "ball"
tree = { primitive = "sphere", center = [1, 2, 3], radius = 8 }

[[volume]]
voxelize = { object = "%s", spacing = 1, mode = "antialiased" }
)";

std::string scene_text(const std::string& object) {
    std::string s = kScene;
    s.replace(s.find("%s"), 2, object);
    return s;
}

TEST(VoxelizeSource, VolumeOfTheNamedSolid) {
    const SceneDesc desc = parse_scene(scene_text("ball"), "vox.toml");
    ASSERT_TRUE(desc.volumes[0].voxelize);
    const RenderScene scene = build_scene(desc, VolumeReadOptions{});
    const Volume& v = scene.volumes.at(0).volume;
    ASSERT_EQ(v.type(), VoxelType::f32);
    double sum = 0.0;
    for (uint64_t i = 0; i < v.voxel_count(); ++i) sum += v.data<float>()[i];
    const double truth = 4.0 / 3.0 * kPi * 512.0;
    std::printf("voxelized CSG ball r=8 h=1: coverage sum %.2f mm^3 vs %.2f (%.3f%%)\n", sum, truth,
                100 * (sum / truth - 1));
    EXPECT_NEAR(sum / truth, 1.0, 0.005);
    // The grid covers the solid where it is: its world bounds contain the sphere's box.
    const Bounds3f b = v.geometry().world_bounds();
    EXPECT_LE(b.lo.x, 1 - 8);
    EXPECT_GE(b.hi.z, 3 + 8);
}

TEST(VoxelizeSource, UnknownObjectSaysWhatThereIs) {
    const SceneDesc desc = parse_scene(scene_text("bal"), "vox.toml");
    try {
        build_scene(desc, VolumeReadOptions{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("vox.toml:7:"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'ball'"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace voxray
