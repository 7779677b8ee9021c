// CsgSolid: bounds and the unbounded-tree error, transforms, operands, mesh operands through a
// brute-force tracer, and the csg50 plate's cost per ray.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "csg_test_util.h"

using namespace voxray;
using namespace voxray::csg_test;

namespace {

std::string error_of(const CsgNode& n) {
    try {
        CsgSolid s(n);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(CsgSolid, BoundsFollowTheOperations) {
    const CsgSolid u(node(CsgOp::union_, {leaf(CsgSphere{Vec3f(0.f), 1.f}), leaf(box(Vec3f(2.f), Vec3f(3.f)))}));
    EXPECT_EQ(u.bounds().lo, Vec3f(-1.f));
    EXPECT_EQ(u.bounds().hi, Vec3f(3.f));
    const CsgSolid i(node(CsgOp::intersection, {leaf(CsgSphere{Vec3f(0.f), 1.f}), leaf(box(Vec3f(0.f), Vec3f(3.f)))}));
    EXPECT_EQ(i.bounds().lo, Vec3f(0.f));
    EXPECT_EQ(i.bounds().hi, Vec3f(1.f));
    const CsgSolid d(node(CsgOp::difference, {leaf(box(Vec3f(0.f), Vec3f(3.f))), leaf(CsgSphere{Vec3f(0.f), 5.f})}));
    EXPECT_EQ(d.bounds().hi, Vec3f(3.f));
    // A half-space bounded by what it is intersected with.
    const CsgSolid h(node(CsgOp::intersection, {leaf(CsgHalfSpace{Vec3f(0.f), {0, 0, 1}}), leaf(box(Vec3f(-1.f), Vec3f(1.f)))}));
    EXPECT_EQ(h.bounds().hi, Vec3f(1.f));
    // The cylinder's box is the hull of its caps: along a diagonal axis.
    const CsgSolid c(leaf(CsgCylinder{{0.f, 0.f, 0.f}, {1.f, 1.f, 0.f}, 1.f}));
    EXPECT_NEAR(c.bounds().lo.x, -std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(c.bounds().lo.z, -1.f, 1e-6f);
    EXPECT_NEAR(c.bounds().hi.y, 1.f + std::sqrt(0.5f), 1e-6f);
    // The torus' box.
    const CsgSolid t(leaf(CsgTorus{Vec3f(0.f), {0.f, 0.f, 1.f}, 2.f, 0.5f}));
    EXPECT_NEAR(t.bounds().hi.x, 2.5f, 1e-6f);
    EXPECT_NEAR(t.bounds().hi.z, 0.5f, 1e-6f);
}

TEST(CsgSolid, UnboundedTreeIsAnErrorNamingTheOperand) {
    const std::string e =
        error_of(node(CsgOp::union_, {leaf(CsgSphere{Vec3f(0.f), 1.f}, 3), leaf(CsgHalfSpace{}, 4)}, 2));
    EXPECT_NE(e.find("test.toml:2:1"), std::string::npos) << e;
    EXPECT_NE(e.find("unbounded"), std::string::npos) << e;
    EXPECT_NE(e.find("half-space at test.toml:4:1"), std::string::npos) << e;
    EXPECT_NE(error_of(leaf(CsgHalfSpace{}, 7)).find("test.toml:7:1"), std::string::npos);
    // Subtracting a half-space keeps the first operand's bounds.
    EXPECT_EQ(error_of(node(CsgOp::difference, {leaf(CsgSphere{}), leaf(CsgHalfSpace{})})), "(no error)");
    EXPECT_NE(error_of(node(CsgOp::difference, {leaf(CsgHalfSpace{}), leaf(CsgSphere{})})), "(no error)");
}

TEST(CsgSolid, InvalidPrimitivesAreErrorsAtConstruction) {
    EXPECT_NE(error_of(leaf(CsgSphere{Vec3f(0.f), -1.f}, 5)).find("test.toml:5:1: sphere radius: must be > 0, got -1"),
              std::string::npos);
    EXPECT_NE(error_of(leaf(CsgCylinder{Vec3f(1.f), Vec3f(1.f), 1.f})).find("p1"), std::string::npos);
    EXPECT_NE(error_of(leaf(CsgTorus{Vec3f(0.f), {0, 0, 1}, 1.f, 1.f})).find("minor"), std::string::npos);
    EXPECT_NE(error_of(leaf(CsgMeshRef{0, "a.stl"})).find("MeshSpanTracer"), std::string::npos);
}

TEST(CsgSolid, TransformKeepsTheWorldTAndTransformsNormals) {
    // A unit sphere scaled by (2, 1, 1) and moved to x = 10: an ellipsoid with semi-axes 2, 1, 1.
    Mat4d m = glm::translate(Mat4d(1.0), Vec3d(10, 0, 0)) * glm::scale(Mat4d(1.0), Vec3d(2, 1, 1));
    const CsgSolid s(with_transform(leaf(CsgSphere{Vec3f(0.f), 1.f}), m));
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({0.f, 0.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, 8.f, 1e-5f);
    EXPECT_NEAR(h.normal.x, -1.f, 1e-6f);
    // Off-axis: the point (10 + 2 cos a, sin a, 0) has the normal (cos a / 2, sin a, 0) normalised.
    const float a = -2.f;  // on the lower half, which the upward ray meets first
    const Vec3f p(10.f + 2.f * std::cos(a), std::sin(a), 0.f);
    const Ray r{p - Vec3f(0, 5, 0), Vec3f(0, 1, 0)};
    ASSERT_TRUE(s.first_boundary(r, 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, 5.f, 1e-5f);
    const Vec3f want = glm::normalize(Vec3f(std::cos(a) / 2.f, std::sin(a), 0.f));
    EXPECT_GT(glm::dot(h.normal, want), 1.f - 1e-6f);
    EXPECT_NEAR(glm::length(h.normal), 1.f, 1e-6f);
    // A transform on an inner node applies to every leaf below it.
    const CsgSolid u(with_transform(node(CsgOp::union_, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(CsgSphere{Vec3f(3.f, 0.5f, 0.5f), 0.5f})}),
                                    glm::translate(Mat4d(1.0), Vec3d(0, 0, 5))));
    ASSERT_TRUE(u.first_boundary(ray({3.f, 0.5f, 0.f}, {0, 0, 1}), 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, 5.f, 1e-5f);
    EXPECT_EQ(h.operand, 1u);
    EXPECT_NEAR(u.bounds().lo.z, 5.f, 1e-6f);
}

TEST(CsgSolid, OperandsAreNumberedDepthFirst) {
    const CsgSolid s(node(CsgOp::difference,
                          {leaf(box(Vec3f(-2.f), Vec3f(2.f)), 2),
                           node(CsgOp::union_, {leaf(CsgSphere{}, 4), leaf(CsgTorus{}, 5)}, 3),
                           leaf(CsgCone{}, 6)},
                          1));
    ASSERT_EQ(s.operand_count(), 4u);
    EXPECT_EQ(s.operand(0).kind, "box");
    EXPECT_EQ(s.operand(1).kind, "sphere");
    EXPECT_EQ(s.operand(2).kind, "torus");
    EXPECT_EQ(s.operand(3).kind, "cone");
    EXPECT_EQ(s.operand(3).loc.str(), "test.toml:6:1");
}

TEST(CsgSolid, SpansAreClippedToTheQueryRange) {
    const CsgSolid s(node(CsgOp::union_, {leaf(CsgSphere{Vec3f(0.f), 1.f}), leaf(CsgSphere{Vec3f(4.f, 0.f, 0.f), 1.f})}));
    SpanList sp;
    s.spans(ray({-5.f, 0.f, 0.f}, {1, 0, 0}), 0.f, 7.f, sp);
    ASSERT_EQ(sp.size(), 1u);
    EXPECT_NEAR(sp[0].enter.t, 4.f, 1e-5f);
    s.spans(ray({-5.f, 0.f, 0.f}, {1, 0, 0}), 0.f, 100.f, sp);
    ASSERT_EQ(sp.size(), 2u);
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({-5.f, 0.f, 0.f}, {1, 0, 0}), 4.f, 100.f, h));  // tmin < t
    EXPECT_NEAR(h.t, 6.f, 1e-5f);
    EXPECT_FALSE(s.first_boundary(ray({-5.f, 0.f, 0.f}, {1, 0, 0}), 0.f, 3.5f, h));
}

TEST(CsgSolid, ManyOperandsThroughTheChildBvhMatchNestedPairs) {
    // 24 spheres in a union and subtracted from a box: flat nodes use a BVH over their
    // children, nested binary nodes do not; both must give the same spans.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::vector<CsgNode> flat_union, flat_diff{leaf(box(Vec3f(-3.f), Vec3f(3.f)))};
    CsgNode nested_union, nested_diff = leaf(box(Vec3f(-3.f), Vec3f(3.f)));
    for (int i = 0; i < 24; ++i) {
        const CsgSphere s{Vec3f(u(rng), u(rng), u(rng)) * 3.f, 0.3f + 0.5f * std::abs(u(rng))};
        flat_union.push_back(leaf(s));
        flat_diff.push_back(leaf(s));
        nested_union = i == 0 ? leaf(s) : node(CsgOp::union_, {nested_union, leaf(s)});
        nested_diff = node(CsgOp::difference, {nested_diff, leaf(s)});
    }
    const CsgSolid a(node(CsgOp::union_, flat_union)), b(nested_union);
    const CsgSolid c(node(CsgOp::difference, flat_diff)), d(nested_diff);
    int spans = 0;
    for (int i = 0; i < 3000; ++i) {
        const Ray r{Vec3f(u(rng), u(rng), u(rng)) * 5.f, glm::normalize(Vec3f(u(rng), u(rng), u(rng)))};
        for (const auto& [x, y] : {std::pair{&a, &b}, std::pair{&c, &d}}) {
            SpanList sx, sy;
            x->spans(r, -kInfinity, kInfinity, sx);
            y->spans(r, -kInfinity, kInfinity, sy);
            ASSERT_EQ(sx.size(), sy.size()) << "ray " << i;
            for (size_t k = 0; k < sx.size(); ++k) {
                EXPECT_EQ(sx[k].enter.t, sy[k].enter.t);
                EXPECT_EQ(sx[k].exit.t, sy[k].exit.t);
                EXPECT_EQ(sx[k].enter.operand, sy[k].enter.operand);
            }
            spans += int(sx.size());
        }
    }
    EXPECT_GT(spans, 3000);
}

TEST(CsgMesh, MeshCubeOperandMatchesTheBoxPrimitive) {
    BruteMeshTracer tracer;
    tracer.meshes.push_back(cube_mesh(Vec3f(-0.5f), Vec3f(0.5f, 0.5f, 3.f)));
    const CsgSolid with_mesh(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))), leaf(CsgMeshRef{0, "cube.stl"})}),
                             &tracer);
    const CsgSolid with_box(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))), leaf(box(Vec3f(-0.5f), Vec3f(0.5f, 0.5f, 3.f)))}));
    EXPECT_EQ(with_mesh.operand(1).kind, "mesh cube.stl");
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    int compared = 0;
    for (int i = 0; i < 2000; ++i) {
        const Ray r{Vec3f(u(rng), u(rng), u(rng)) * 6.f, glm::normalize(Vec3f(u(rng), u(rng), u(rng)))};
        SpanList a, b;
        with_mesh.spans(r, -kInfinity, kInfinity, a);
        with_box.spans(r, -kInfinity, kInfinity, b);
        ASSERT_EQ(a.size(), b.size()) << "ray " << i;
        for (size_t k = 0; k < a.size(); ++k) {
            EXPECT_NEAR(a[k].enter.t, b[k].enter.t, 1e-5f);
            EXPECT_NEAR(a[k].exit.t, b[k].exit.t, 1e-5f);
            EXPECT_GT(glm::dot(a[k].enter.normal, b[k].enter.normal), 0.9999f);
            EXPECT_GT(glm::dot(a[k].exit.normal, b[k].exit.normal), 0.9999f);
            EXPECT_EQ(a[k].enter.operand, b[k].enter.operand);
            EXPECT_EQ(a[k].exit.operand, b[k].exit.operand);
        }
        compared += int(a.size());
    }
    EXPECT_GT(compared, 300);
    // The coincident-face case with the mesh operand: the cube's top face on the box's z = 2.
    tracer.meshes.push_back(cube_mesh(Vec3f(-0.5f, -0.5f, 0.f), Vec3f(0.5f, 0.5f, 2.f)));
    const CsgSolid flush(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))), leaf(CsgMeshRef{1, "flush.stl"})}), &tracer);
    SpanList sp;
    flush.spans(ray({0.1f, 0.2f, 5.f}, {0, 0, -1}), 0.f, kInfinity, sp);
    ASSERT_EQ(sp.size(), 1u);
    EXPECT_NEAR(sp[0].enter.t, 5.f, 1e-5f);  // the floor of the pocket, z = 0
    EXPECT_NEAR(sp[0].enter.normal.z, 1.f, 1e-6f);
    EXPECT_EQ(sp[0].enter.operand, 1u);
}

TEST(CsgMesh, MeshOperandUnderATransformGetsTheObjectSpaceRay) {
    BruteMeshTracer tracer;
    tracer.meshes.push_back(cube_mesh(Vec3f(0.f), Vec3f(1.f)));
    const Mat4d m = glm::translate(Mat4d(1.0), Vec3d(5, 0, 0)) * glm::scale(Mat4d(1.0), Vec3d(2.0));
    const CsgSolid s(with_transform(leaf(CsgMeshRef{0, "cube.stl"}), m), &tracer);
    EXPECT_NEAR(s.bounds().hi.x, 7.f, 1e-5f);
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({0.f, 1.f, 1.f}, {1, 0, 0}), 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, 5.f, 1e-5f);
    EXPECT_NEAR(h.normal.x, -1.f, 1e-6f);
    EXPECT_TRUE(s.contains(Vec3f(6.f, 1.f, 1.f)));
    EXPECT_FALSE(s.contains(Vec3f(4.f, 1.f, 1.f)));
}

namespace {

// The csg50 plate: a box minus 49 cylinders of radius 0.3..1.2 in a 7 x 7 grid, along z from
// -3 to 3 through the plate's z in [-2, 2].
struct Csg50 {
    std::vector<CsgCylinder> holes;
    CsgNode tree;
    Csg50() {
        std::vector<CsgNode> children{leaf(box({-10.f, -10.f, -2.f}, {10.f, 10.f, 2.f}))};
        for (int j = 0; j < 7; ++j)
            for (int i = 0; i < 7; ++i) {
                const float r = 0.3f + 0.9f * float(j * 7 + i) / 48.f;
                const Vec3f c(-7.8f + 2.6f * float(i), -7.8f + 2.6f * float(j), 0.f);
                holes.push_back(CsgCylinder{c - Vec3f(0, 0, 3), c + Vec3f(0, 0, 3), r});
                children.push_back(leaf(holes.back()));
            }
        tree = node(CsgOp::difference, std::move(children));
    }
    bool solid_at(double x, double y) const {
        if (std::abs(x) > 10.0 || std::abs(y) > 10.0) return false;
        for (const CsgCylinder& c : holes) {
            const double dx = x - c.p0.x, dy = y - c.p0.y;
            if (dx * dx + dy * dy <= double(c.radius) * c.radius) return false;
        }
        return true;
    }
};

}  // namespace

TEST(CsgPerf, Csg50PlateNsPerRay) {
    const Csg50 plate;
    const CsgSolid s(plate.tree);
    const int n = 512;
    int hits = 0, wrong = 0;
    std::vector<Ray> rays;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            rays.push_back(Ray{Vec3f(-12.f + 24.f * (i + 0.5f) / n, -12.f + 24.f * (j + 0.5f) / n, -10.f), Vec3f(0, 0, 1)});
    // Correctness first (outside the timing): every ray hits z = -2 at t = 8 unless it falls in
    // a hole or off the plate; rays within 1e-4 of a hole's rim are not judged.
    for (const Ray& r : rays) {
        BoundaryHit h;
        const bool hit = s.first_boundary(r, 0.f, kInfinity, h);
        const bool near_rim = plate.solid_at(r.origin.x + 1e-4, r.origin.y) != plate.solid_at(r.origin.x - 1e-4, r.origin.y);
        if (near_rim) continue;
        if (hit != plate.solid_at(r.origin.x, r.origin.y) || (hit && (std::abs(h.t - 8.f) > 1e-5f || h.normal.z != -1.f)))
            ++wrong;
    }
    EXPECT_EQ(wrong, 0);
    const int repeats = 4;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k)
        for (const Ray& r : rays) {
            BoundaryHit h;
            hits += s.first_boundary(r, 0.f, kInfinity, h);
        }
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                      (double(repeats) * rays.size());
    std::printf("[ csg50 ] box minus 49 cylinders, %d orthographic rays along +z: %.1f ns/ray (first_boundary), "
                "%.1f%% hit\n", n * n, ns, 100.0 * hits / (double(repeats) * rays.size()));
    // The spans query through the whole plate, for comparison.
    const auto t1 = std::chrono::steady_clock::now();
    size_t count = 0;
    SpanList sp;
    for (const Ray& r : rays) {
        s.spans(r, -kInfinity, kInfinity, sp);
        count += sp.size();
    }
    const double ns_spans =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t1).count() / rays.size();
    std::printf("[ csg50 ] spans(): %.1f ns/ray (%zu spans)\n", ns_spans, count);
    // The same plate as a chain of 49 binary differences, which has no BVH to skip cylinders
    // with: the ratio to it says what the culling buys, whatever the machine's load.
    CsgNode chain = plate.tree.children[0];
    for (size_t i = 1; i < plate.tree.children.size(); ++i) chain = node(CsgOp::difference, {chain, plate.tree.children[i]});
    const CsgSolid linear(chain);
    const auto t2 = std::chrono::steady_clock::now();
    int hits_linear = 0;
    for (const Ray& r : rays) {
        BoundaryHit h;
        hits_linear += linear.first_boundary(r, 0.f, kInfinity, h);
    }
    const double ns_linear =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t2).count() / rays.size();
    std::printf("[ csg50 ] as 49 nested binary differences (no BVH): %.1f ns/ray\n", ns_linear);
    EXPECT_EQ(hits_linear * repeats, hits);
}
