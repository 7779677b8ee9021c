// The [mill] table: what it accepts and how it fails.
#include <gtest/gtest.h>

#include "voxray/mill/simulate/mill_job.h"
#include "voxray/scene/scene_desc.h"

using namespace voxray;
using namespace voxray::mill;

namespace {
const std::string kBase = R"([mill]
gcode = "p.nc"
part = "block"
[mill.stock]
box = { min = [0, 0, -5], max = [10, 10, 0] }
[[csg]]
name = "block"
[csg.tree]
primitive = "box"
min = [0, 0, -5]
max = [10, 10, -1]
)";

std::string error_of(const std::string& text) {
    try {
        parse_mill_job(text, "dir/mill.toml");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST(MillJob, ReadsTheMillTableAndResolvesThePathsAgainstTheScene) {
    const MillJob job = parse_mill_job(kBase + "[[tool]]\nnumber = 3\ntype = \"ball\"\ndiameter = 4\nflute_length = 8\nshank_length = 10\n",
                                       "dir/mill.toml", {"mill.voxel=0.25"});
    EXPECT_EQ(job.gcode, "dir/p.nc");
    EXPECT_EQ(job.part, "block");
    EXPECT_EQ(job.voxel, 0.25);
    EXPECT_EQ(job.chords(), 0.025);  // voxel / 10 by default
    EXPECT_EQ(job.tolerance, 0.1);
    ASSERT_EQ(job.tools.tools.size(), 1u);
    EXPECT_EQ(job.tools.tools[0].number, 3);
    EXPECT_EQ(job.stock.bounds_hi(), Vec3d(10, 10, 0));
    ASSERT_EQ(job.scene.solids.size(), 1u);
}

TEST(MillJob, ErrorsCiteTheKeyWithASuggestion) {
    EXPECT_NE(error_of(kBase + "[mill.extra]\n").find("unknown key 'extra'"), std::string::npos);
    EXPECT_NE(error_of("[mill]\ngcode = \"p.nc\"\npart = \"blok\"\n[mill.stock]\nbox = { min = [0, 0, -5], max = [10, 10, 0] }\n"
                       "[[csg]]\nname = \"block\"\n[csg.tree]\nprimitive = \"box\"\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n")
                  .find("dir/mill.toml:3:8: [mill] part = \"blok\": no [[csg]] or [[mesh]] has this name; did you mean 'block'?"),
              std::string::npos);
    EXPECT_NE(error_of("[mill]\ngcode = \"p.nc\"\npart = \"block\"\nvoxl = 0.1\n[mill.stock]\nbox = { min = [0, 0, 0], max = [1, 1, 1] }\n").find("dir/mill.toml:4:1: [mill]: unknown key 'voxl'; did you mean 'voxel'?"),
              std::string::npos);
    EXPECT_NE(error_of("[mill]\ngcode = \"p.nc\"\npart = \"b\"\n[mill.stock]\nbox = { min = [0, 0, 0], max = [1, 1, -1] }\n")
                  .find("must exceed min on every axis"),
              std::string::npos);
    EXPECT_NE(error_of("[mill]\npart = \"b\"\n").find("gcode: is required"), std::string::npos);
    EXPECT_NE(error_of("[[csg]]\nname = \"b\"\n[csg.tree]\nprimitive = \"box\"\nmin = [0, 0, 0]\nmax = [1, 1, 1]\n").find("needs a [mill] table"),
              std::string::npos);
}

TEST(MillJob, RenderRefusesAMillSceneWithAHint) {
    try {
        parse_scene(kBase, "dir/mill.toml");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("[mill] is read by `voxray mill SCENE -o DIR`"), std::string::npos) << e.what();
    }
}
