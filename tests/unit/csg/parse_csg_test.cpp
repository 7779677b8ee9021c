// [csg.tree] parsing: every kind of node, transforms, mesh paths, and errors at file:line:col
// with expected-vs-got and did-you-mean.
#include <gtest/gtest.h>

#include "voxray/csg/csg_solid.h"
#include "voxray/csg/parse_csg.h"

using namespace voxray;

namespace {

CsgNode parse_tree(const std::string& text, std::vector<std::string>* meshes = nullptr) {
    const toml::table t = toml::parse(std::string_view(text), std::string_view("dir/scene.toml"));
    std::vector<std::string> local;
    return parse_csg_node(t, "dir/scene.toml", "dir", meshes ? *meshes : local);
}

std::string error_of(const std::string& text) {
    try {
        parse_tree(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(CsgParse, DifferenceOfBoxAndCylinders) {
    const CsgNode n = parse_tree(R"(
op = "difference"
children = [
  { primitive = "box", min = [-10, -10, -2], max = [10, 10, 2] },
  { primitive = "cylinder", p0 = [0, 0, -3], p1 = [0, 0, 3], radius = 1.5 },
  { op = "union", children = [
      { primitive = "sphere", center = [5, 5, 2], radius = 1 },
      { primitive = "torus", major = 2, minor = 0.5, axis = [0, 0, 2], translate = [-5, 5, 2] },
  ] },
]
)");
    EXPECT_FALSE(n.is_leaf);
    EXPECT_EQ(n.op, CsgOp::difference);
    ASSERT_EQ(n.children.size(), 3u);
    const auto& b = std::get<CsgBox>(n.children[0].primitive);
    EXPECT_EQ(b.lo, Vec3f(-10, -10, -2));
    EXPECT_EQ(b.hi, Vec3f(10, 10, 2));
    const auto& c = std::get<CsgCylinder>(n.children[1].primitive);
    EXPECT_EQ(c.p1, Vec3f(0, 0, 3));
    EXPECT_EQ(c.radius, 1.5f);
    EXPECT_EQ(n.children[1].loc.line, 5);
    const CsgNode& u = n.children[2];
    EXPECT_EQ(u.op, CsgOp::union_);
    const auto& t = std::get<CsgTorus>(u.children[1].primitive);
    EXPECT_EQ(t.axis, Vec3f(0, 0, 1));  // normalised
    EXPECT_TRUE(u.children[1].has_transform);
    EXPECT_EQ(u.children[1].world_from_object[3][0], -5.0);
    // It makes a valid solid.
    const CsgSolid s(n);
    EXPECT_EQ(s.operand_count(), 4u);
}

TEST(CsgParse, ArrayOfTablesChildrenAndEveryPrimitive) {
    const CsgNode n = parse_tree(R"(
op = "intersection"
[[children]]
primitive = "cone"
p0 = [0, 0, 0]
p1 = [0, 0, 2]
r0 = 1
r1 = 0
[[children]]
primitive = "half-space"
point = [0, 0, 1]
normal = [0, 0, 3]
[[children]]
primitive = "sphere"
radius = 4
scale = 2
)");
    ASSERT_EQ(n.children.size(), 3u);
    const auto& cone = std::get<CsgCone>(n.children[0].primitive);
    EXPECT_EQ(cone.r0, 1.f);
    EXPECT_EQ(cone.r1, 0.f);
    const auto& h = std::get<CsgHalfSpace>(n.children[1].primitive);
    EXPECT_EQ(h.normal, Vec3f(0, 0, 1));
    EXPECT_EQ(std::get<CsgSphere>(n.children[2].primitive).center, Vec3f(0.f));  // the default
    EXPECT_EQ(n.children[2].world_from_object[0][0], 2.0);
    EXPECT_EQ(n.children[2].loc.line, 13);
}

TEST(CsgParse, MeshOperandsResolveAgainstTheSceneFolder) {
    std::vector<std::string> meshes{"earlier.stl"};
    const CsgNode n = parse_tree(R"(
op = "difference"
children = [{ mesh = "stock.stl", units = "cm" }, { mesh = "/abs/tool.obj" }]
)",
                            &meshes);
    ASSERT_EQ(meshes.size(), 3u);
    EXPECT_EQ(meshes[1], "dir/stock.stl");
    EXPECT_EQ(meshes[2], "/abs/tool.obj");
    const auto& m = std::get<CsgMeshRef>(n.children[0].primitive);
    EXPECT_EQ(m.mesh, 1u);
    EXPECT_EQ(m.file, "dir/stock.stl");
    EXPECT_EQ(m.mm_per_unit, 10.0);
    EXPECT_EQ(std::get<CsgMeshRef>(n.children[1].primitive).mesh, 2u);
}

TEST(CsgParse, UnknownKeysGetDidYouMeanAtTheirPosition) {
    std::string e = error_of("primitive = \"sphere\"\nradus = 1\n");
    EXPECT_NE(e.find("dir/scene.toml:2:1"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown key 'radus'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'radius'"), std::string::npos) << e;
    // Keys of another primitive are unknown for this one.
    e = error_of("primitive = \"box\"\nmin = [0, 0, 0]\nmax = [1, 1, 1]\nradius = 2\n");
    EXPECT_NE(e.find("dir/scene.toml:4:1"), std::string::npos) << e;
    EXPECT_NE(e.find("(box)"), std::string::npos) << e;
    e = error_of("primitive = \"sphre\"\nradius = 1\n");
    EXPECT_NE(e.find("dir/scene.toml:1:13"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'sphere'"), std::string::npos) << e;
    e = error_of("op = \"unoin\"\nchildren = []\n");
    EXPECT_NE(e.find("did you mean 'union'"), std::string::npos) << e;
    // Inside a child: the child's own position and path.
    e = error_of("op = \"union\"\nchildren = [\n {primitive = \"sphere\", radius = 1},\n {primitive = \"box\", min = [0,0,0], mx = [1,1,1]},\n]\n");
    EXPECT_NE(e.find("dir/scene.toml:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("children[1]"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'max'"), std::string::npos) << e;
}

TEST(CsgParse, InvalidValuesSayExpectedAndGot) {
    struct Case {
        const char* text;
        const char* want;
    };
    const Case cases[] = {
        {"primitive = \"sphere\"\nradius = -1\n", "dir/scene.toml:2:10: [csg.tree] (sphere) radius: must be > 0, got -1"},
        {"primitive = \"sphere\"\nradius = 0\n", "radius: must be > 0, got 0"},
        {"primitive = \"box\"\nmin = [0, 0, 0]\nmax = [1, -1, 1]\n", "max: must be > min on every axis, got min = [0, 0, 0], max = [1, -1, 1]"},
        {"primitive = \"cylinder\"\np0 = [1, 2, 3]\np1 = [1, 2, 3]\nradius = 1\n", "p1: must differ from p0, got p0 = p1 = [1, 2, 3]"},
        {"primitive = \"cone\"\np0 = [0, 0, 0]\np1 = [0, 0, 1]\nr0 = 0\nr1 = 0\n", "r0 and r1 must not both be 0"},
        {"primitive = \"cone\"\np0 = [0, 0, 0]\np1 = [0, 0, 1]\nr0 = -1\nr1 = 0\n", "r0: must be >= 0, got -1"},
        {"primitive = \"torus\"\nmajor = 1\nminor = 1\n", "minor: must be in (0, major) = (0, 1), got 1"},
        {"primitive = \"torus\"\nmajor = 2\nminor = 0.5\naxis = [0, 0, 0]\n", "axis: must be a non-zero vector, got [0, 0, 0]"},
        {"primitive = \"half-space\"\nnormal = [0, 0, 0]\n", "dir/scene.toml:2:10: [csg.tree] (half-space) normal: must be a non-zero vector"},
        {"primitive = \"sphere\"\n", "radius: is required"},
        {"primitive = \"sphere\"\nradius = \"big\"\n", "radius: expected a number, got a string"},
        {"primitive = \"box\"\nmin = [0, 0]\nmax = [1, 1, 1]\n", "min: expected 3 numbers, got 2"},
        {"op = \"union\"\nchildren = [{primitive = \"sphere\", radius = 1}]\n", "children: needs at least 2 nodes, got 1"},
        {"op = \"union\"\n", "children: is required"},
        {"op = \"union\"\nchildren = [1, 2]\n", "children[0]: expected a table {...}, got"},
        {"radius = 1\n", "dir/scene.toml:1:1: [csg.tree]: needs one of op"},
        {"op = \"union\"\nprimitive = \"box\"\n", "primitive: a node is one of op, primitive or mesh, not several"},
        {"primitive = \"sphere\"\nradius = 1\nscale = 0\n", "scale: must not be 0"},
        {"mesh = \"a.stl\"\nunits = \"furlong\"\n", "units: unknown value \"furlong\""},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.text);
        EXPECT_NE(e.find(c.want), std::string::npos) << "scene:\n" << c.text << "error: " << e << "\nwanted: " << c.want;
    }
}
