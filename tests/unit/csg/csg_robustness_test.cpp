// The cases ray-CSG gets wrong when done naively: coincident and coplanar faces, tangent rays,
// rays through edges and vertices, rays starting inside, very thin walls. Each states the
// expected hit (t and normal) or no hit.
#include <gtest/gtest.h>

#include "csg_test_util.h"

using namespace voxray;
using namespace voxray::csg_test;

namespace {

constexpr float kTol = 1e-5f;

void expect_normal(const Vec3f& n, const Vec3f& want) {
    EXPECT_NEAR(n.x, want.x, 1e-5f);
    EXPECT_NEAR(n.y, want.y, 1e-5f);
    EXPECT_NEAR(n.z, want.z, 1e-5f);
}

void expect_hit(const BoundaryHit& h, float t, const Vec3f& normal, float tol = kTol) {
    EXPECT_NEAR(h.t, t, tol);
    expect_normal(h.normal, normal);
}

// The list of spans as "[t0, t1]" pairs, for messages.
std::string dump(const SpanList& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i)
        out += "[" + std::to_string(s[i].enter.t) + ", " + std::to_string(s[i].exit.t) + "] ";
    return out.empty() ? "(none)" : out;
}

SpanList spans_of(const CsgSolid& s, const Ray& r, float tmin = -kInfinity, float tmax = kInfinity) {
    SpanList out;
    s.spans(r, tmin, tmax, out);
    return out;
}

CsgNode unit_box_minus_half() {
    return node(CsgOp::difference, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(box(Vec3f(0.5f, 0.f, 0.f), Vec3f(1.f)))});
}

}  // namespace

TEST(CsgRobustness, BoxMinusBoxSharingThreeFacesAlongX) {
    const CsgSolid s(unit_box_minus_half());
    // +x: enters A at x = 0, leaves at B's face x = 0.5 (B's normal flipped); the coincident
    // faces at x = 1 leave no sliver.
    SpanList sp = spans_of(s, ray({-1.f, 0.5f, 0.5f}, {1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    expect_hit(sp[0].enter, 1.f, {-1, 0, 0});
    EXPECT_EQ(sp[0].enter.operand, 0u);
    expect_hit(sp[0].exit, 1.5f, {1, 0, 0});
    EXPECT_EQ(sp[0].exit.operand, 1u);
    // -x: first boundary is the cut face x = 0.5 at t = 1.5.
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({2.f, 0.5f, 0.5f}, {-1, 0, 0}), 0.f, kInfinity, h));
    expect_hit(h, 1.5f, {1, 0, 0});
}

TEST(CsgRobustness, BoxMinusBoxCoincidentFacesGiveNoSlivers) {
    const CsgSolid s(unit_box_minus_half());
    // Inside the removed half, A's and B's faces coincide at z = 0 and z = 1 (and y = 0, 1).
    for (const Ray& r : {ray({0.75f, 0.5f, -1.f}, {0, 0, 1}), ray({0.75f, 0.5f, 2.f}, {0, 0, -1}),
                         ray({0.75f, -1.f, 0.5f}, {0, 1, 0}), ray({0.9f, 0.1f, -1.f}, {0, 0, 1})}) {
        SpanList sp = spans_of(s, r);
        EXPECT_TRUE(sp.empty()) << dump(sp);
        BoundaryHit h;
        EXPECT_FALSE(s.first_boundary(r, 0.f, kInfinity, h));
    }
    // In the kept half: the full thickness.
    SpanList sp = spans_of(s, ray({0.25f, 0.5f, -1.f}, {0, 0, 1}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    expect_hit(sp[0].enter, 1.f, {0, 0, -1});
    expect_hit(sp[0].exit, 2.f, {0, 0, 1});
}

TEST(CsgRobustness, BoxMinusCylinderWithCapsExactlyOnTheFaces) {
    // Caps at z = +-2 on the box's faces, and the csg50 case of caps beyond them (z = +-3).
    for (float zc : {2.f, 3.f}) {
        const CsgSolid s(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))),
                                                  leaf(CsgCylinder{{0.f, 0.f, -zc}, {0.f, 0.f, zc}, 1.f})}));
        SCOPED_TRACE("caps at +-" + std::to_string(zc));
        for (Vec3f o : {Vec3f(0.5f, 0.f, -5.f), Vec3f(0.f, 0.f, -5.f), Vec3f(-0.3f, 0.6f, -5.f)}) {
            SpanList sp = spans_of(s, ray(o, {0, 0, 1}));
            EXPECT_TRUE(sp.empty()) << dump(sp);
            sp = spans_of(s, ray(o + Vec3f(0, 0, 10), {0, 0, -1}));
            EXPECT_TRUE(sp.empty()) << dump(sp);
        }
        SpanList sp = spans_of(s, ray({1.5f, 0.f, -5.f}, {0, 0, 1}));
        ASSERT_EQ(sp.size(), 1u) << dump(sp);
        expect_hit(sp[0].enter, 3.f, {0, 0, -1});
        // Across the hole: in at x = -2, out at the hole x = -1 (cylinder normal flipped), in
        // again at x = 1, out at x = 2.
        sp = spans_of(s, ray({-5.f, 0.f, 0.5f}, {1, 0, 0}));
        ASSERT_EQ(sp.size(), 2u) << dump(sp);
        expect_hit(sp[0].enter, 3.f, {-1, 0, 0});
        expect_hit(sp[0].exit, 4.f, {1, 0, 0});
        expect_hit(sp[1].enter, 6.f, {-1, 0, 0});
        expect_hit(sp[1].exit, 7.f, {1, 0, 0});
    }
}

TEST(CsgRobustness, RotatedBoxMinusCoplanarRotatedCylinder) {
    // The same cut, with both operands rotated by 30 degrees about x: the coplanar faces are now
    // computed through a transform and may round differently; still no slivers.
    const double a = glm::radians(30.0);
    Mat4d rot(1.0);
    rot[1][1] = std::cos(a), rot[1][2] = std::sin(a), rot[2][1] = -std::sin(a), rot[2][2] = std::cos(a);
    const CsgSolid s(with_transform(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))),
                                                             leaf(CsgCylinder{{0.f, 0.f, -2.f}, {0.f, 0.f, 2.f}, 1.f})}),
                                    rot));
    const Vec3f axis = Vec3f(rot * glm::dvec4(0, 0, 1, 0));
    for (float x : {0.f, 0.3f, -0.7f}) {
        const Vec3f o = Vec3f(rot * glm::dvec4(x, 0.2, -6.0, 1.0));
        SpanList sp = spans_of(s, ray(o, axis));
        EXPECT_TRUE(sp.empty()) << dump(sp);
    }
}

TEST(CsgRobustness, UnionOfBoxesSharingAFaceHasNoInternalBoundary) {
    const CsgSolid s(node(CsgOp::union_, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(box({1.f, 0.f, 0.f}, {2.f, 1.f, 1.f}))}));
    SpanList sp = spans_of(s, ray({-1.f, 0.3f, 0.6f}, {1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    expect_hit(sp[0].enter, 1.f, {-1, 0, 0});
    EXPECT_EQ(sp[0].enter.operand, 0u);
    expect_hit(sp[0].exit, 3.f, {1, 0, 0});
    EXPECT_EQ(sp[0].exit.operand, 1u);
    sp = spans_of(s, ray({3.f, 0.3f, 0.6f}, {-1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 1.f, kTol);
    EXPECT_NEAR(sp[0].exit.t, 3.f, kTol);
    // Starting on the shared face, inside: the first boundary is the far face.
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({1.f, 0.5f, 0.5f}, {1, 0, 0}), 0.f, kInfinity, h));
    expect_hit(h, 1.f, {1, 0, 0});
    // An oblique ray crossing the shared face.
    const Vec3f d = glm::normalize(Vec3f(1.f, 0.2f, 0.1f));
    sp = spans_of(s, Ray{Vec3f(-1.f, 0.3f, 0.4f), d});
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 1.f / d.x, kTol);
    EXPECT_NEAR(sp[0].exit.t, 3.f / d.x, kTol);
}

TEST(CsgRobustness, IntersectionSharingAFaceIsEmptyOverlapIsExact) {
    const CsgSolid touching(
        node(CsgOp::intersection, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(box({1.f, 0.f, 0.f}, {2.f, 1.f, 1.f}))}));
    for (const Ray& r : {ray({-1.f, 0.5f, 0.5f}, {1, 0, 0}), ray({3.f, 0.5f, 0.5f}, {-1, 0, 0}),
                         ray({-1.f, 0.2f, 0.7f}, {1, 0.01f, 0})}) {
        SpanList sp = spans_of(touching, r);
        EXPECT_TRUE(sp.empty()) << dump(sp);
    }
    // Overlap [0.5, 1] in x, with a shared face at y = 1 (both boxes end there).
    const CsgSolid overlap(node(CsgOp::intersection,
                                {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(box({0.5f, 0.f, 0.f}, {1.5f, 1.f, 1.f}))}));
    SpanList sp = spans_of(overlap, ray({-1.f, 0.5f, 0.5f}, {1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    expect_hit(sp[0].enter, 1.5f, {-1, 0, 0});
    EXPECT_EQ(sp[0].enter.operand, 1u);
    EXPECT_NEAR(sp[0].exit.t, 2.f, kTol);
    EXPECT_EQ(sp[0].exit.operand, 0u);
    sp = spans_of(overlap, ray({0.75f, -1.f, 0.5f}, {0, 1, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 1.f, kTol);
    EXPECT_NEAR(sp[0].exit.t, 2.f, kTol);
}

TEST(CsgRobustness, TangentRaysAreNoHit) {
    BoundaryHit h;
    const CsgSolid sphere(leaf(CsgSphere{Vec3f(0.f), 1.f}));
    EXPECT_FALSE(sphere.first_boundary(ray({-5.f, 1.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, h));
    EXPECT_FALSE(sphere.first_boundary(ray({0.f, -5.f, 1.f}, {0, 1, 0}), 0.f, kInfinity, h));
    // Just inside the tangent: a hit, half-chord sqrt(1 - y^2).
    ASSERT_TRUE(sphere.first_boundary(ray({-5.f, 0.999f, 0.f}, {1, 0, 0}), 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, 5.f - std::sqrt(1.f - 0.999f * 0.999f), 1e-5f);
    EXPECT_GT(glm::dot(h.normal, Vec3f(-1, 0, 0)), 0.f);

    const CsgSolid cyl(leaf(CsgCylinder{{0.f, 0.f, -1.f}, {0.f, 0.f, 1.f}, 1.f}));
    EXPECT_FALSE(cyl.first_boundary(ray({-5.f, 1.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, h));
    EXPECT_FALSE(cyl.first_boundary(ray({1.f, -5.f, 0.3f}, {0, 1, 0}), 0.f, kInfinity, h));

    const CsgSolid torus(leaf(CsgTorus{Vec3f(0.f), {0.f, 0.f, 1.f}, 2.f, 0.5f}));
    // Over the top (touches the circle z = 0.5, rho = 2 at x = +-2), along the outer equator.
    EXPECT_FALSE(torus.first_boundary(ray({-5.f, 0.f, 0.5f}, {1, 0, 0}), -kInfinity, kInfinity, h));
    EXPECT_FALSE(torus.first_boundary(ray({-5.f, 2.5f, 0.f}, {1, 0, 0}), -kInfinity, kInfinity, h));
    // Along y = 1.5 the line is inside the tube from x = -2 to 2 and touches the inner equator
    // at x = 0 from inside: one span, the touch is no boundary.
    SpanList sp = spans_of(torus, ray({-5.f, 1.5f, 0.f}, {1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 3.f, 1e-5f);
    EXPECT_NEAR(sp[0].exit.t, 7.f, 1e-5f);
}

TEST(CsgRobustness, RaysThroughBoxEdgesAndVertices) {
    const CsgSolid s(leaf(box(Vec3f(0.f), Vec3f(1.f))));
    BoundaryHit h;
    // Through the edge x = y = 0 and out through x = y = 1.
    SpanList sp = spans_of(s, ray({-1.f, -1.f, 0.5f}, {1, 1, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, std::sqrt(2.f), kTol);
    EXPECT_NEAR(sp[0].exit.t, 2.f * std::sqrt(2.f), kTol);
    // At an edge the normal is one of the two faces' (unit, axis-aligned, facing the ray).
    for (const BoundaryHit& b : {sp[0].enter, sp[0].exit}) {
        EXPECT_NEAR(glm::length(b.normal), 1.f, 1e-6f);
        EXPECT_FLOAT_EQ(std::abs(b.normal.x) + std::abs(b.normal.y) + std::abs(b.normal.z), 1.f);
    }
    EXPECT_LT(glm::dot(sp[0].enter.normal, Vec3f(1, 1, 0)), 0.f);
    EXPECT_GT(glm::dot(sp[0].exit.normal, Vec3f(1, 1, 0)), 0.f);
    // Through the vertex 0 and out at the vertex 1.
    ASSERT_TRUE(s.first_boundary(ray({-1.f, -1.f, -1.f}, {1, 1, 1}), 0.f, kInfinity, h));
    EXPECT_NEAR(h.t, std::sqrt(3.f), kTol);
    EXPECT_LT(glm::dot(h.normal, Vec3f(1, 1, 1)), 0.f);
    // Across the edge x = y = 0 from outside, touching only the edge: a zero-length span, no
    // hit; a hair outside misses; a hair inside cuts the corner.
    EXPECT_FALSE(s.first_boundary(ray({-1.f, 1.f, 0.5f}, {1, -1, 0}), -kInfinity, kInfinity, h));
    EXPECT_FALSE(s.first_boundary(ray({-1.f, 0.9999f, 0.5f}, {1, -1, 0}), -kInfinity, kInfinity, h));
    sp = spans_of(s, ray({-1.f, 1.0001f, 0.5f}, {1, -1, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].exit.t - sp[0].enter.t, 1e-4f * std::sqrt(2.f), 1e-6f);
    // Along an edge, inside the faces' planes: the box is closed, so the edge is a hit.
    ASSERT_TRUE(s.first_boundary(ray({-1.f, 0.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, h));
    expect_hit(h, 1.f, {-1, 0, 0});
}

TEST(CsgRobustness, RayStartingInsideASolid) {
    const CsgSolid s(leaf(box(Vec3f(0.f), Vec3f(1.f))));
    const Ray r = ray({0.5f, 0.5f, 0.5f}, {1, 0, 0});
    SpanList sp = spans_of(s, r, 0.f, kInfinity);
    ASSERT_EQ(sp.size(), 1u);
    EXPECT_NEAR(sp[0].enter.t, -0.5f, kTol);  // behind the origin
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(r, 0.f, kInfinity, h));
    expect_hit(h, 0.5f, {1, 0, 0});
    EXPECT_TRUE(s.contains(Vec3f(0.5f)));
    EXPECT_FALSE(s.contains(Vec3f(1.5f, 0.5f, 0.5f)));
}

TEST(CsgRobustness, RayStartingInsideASubtractedRegion) {
    const CsgSolid s(node(CsgOp::difference, {leaf(box(Vec3f(-2.f), Vec3f(2.f))), leaf(CsgSphere{Vec3f(0.f), 1.f})}));
    EXPECT_FALSE(s.contains(Vec3f(0.f)));
    EXPECT_TRUE(s.contains(Vec3f(1.5f, 0.f, 0.f)));
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray(Vec3f(0.f), {1, 0, 0}), 0.f, kInfinity, h));
    expect_hit(h, 1.f, {-1, 0, 0});  // the sphere's normal, flipped: out of the material
    EXPECT_EQ(h.operand, 1u);
    SpanList sp = spans_of(s, ray(Vec3f(0.f), {0, 1, 0}), 0.f, kInfinity);
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 1.f, kTol);
    expect_hit(sp[0].exit, 2.f, {0, 1, 0});
}

TEST(CsgRobustness, ThinSphericalShellIsHitOnAllFourFaces) {
    const float w = 1e-4f;
    const CsgSolid s(node(CsgOp::difference, {leaf(CsgSphere{Vec3f(0.f), 1.f}), leaf(CsgSphere{Vec3f(0.f), 1.f - w})}));
    SpanList sp = spans_of(s, ray({0.f, 0.f, -5.f}, {0, 0, 1}));
    ASSERT_EQ(sp.size(), 2u) << dump(sp);
    expect_hit(sp[0].enter, 4.f, {0, 0, -1}, 1e-6f);
    expect_hit(sp[0].exit, 4.f + w, {0, 0, 1}, 1e-6f);
    expect_hit(sp[1].enter, 6.f - w, {0, 0, -1}, 1e-6f);
    expect_hit(sp[1].exit, 6.f, {0, 0, 1}, 1e-6f);
    // An oblique ray through the wall off-centre still sees both faces.
    const Ray r = ray({0.5f, 0.2f, -5.f}, {0, 0, 1});
    sp = spans_of(s, r);
    ASSERT_EQ(sp.size(), 2u) << dump(sp);
    const float rho2 = 0.29f;
    EXPECT_NEAR(sp[0].exit.t - sp[0].enter.t, std::sqrt(1.f - rho2) - std::sqrt((1.f - w) * (1.f - w) - rho2), 2e-6f);
}

TEST(CsgRobustness, ThinPlateFromBoxMinusBox) {
    // A 1e-4 wall left between a box and a box removed from it.
    const CsgSolid s(node(CsgOp::difference, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(box({-1.f, -1.f, 1e-4f}, Vec3f(2.f)))}));
    SpanList sp = spans_of(s, ray({0.5f, 0.5f, -1.f}, {0, 0, 1}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    EXPECT_NEAR(sp[0].enter.t, 1.f, 1e-6f);
    expect_hit(sp[0].exit, 1.f + 1e-4f, {0, 0, 1}, 1e-6f);
}

TEST(CsgRobustness, HalfSpaceCutThroughABoxFace) {
    // A half-space whose plane is a face of the box: the box is unchanged, no sliver.
    const CsgSolid s(node(CsgOp::intersection, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(CsgHalfSpace{Vec3f(1.f), {1, 0, 0}})}));
    SpanList sp = spans_of(s, ray({-1.f, 0.5f, 0.5f}, {1, 0, 0}));
    ASSERT_EQ(sp.size(), 1u) << dump(sp);
    expect_hit(sp[0].exit, 2.f, {1, 0, 0});
    const CsgSolid cut(node(CsgOp::difference, {leaf(box(Vec3f(0.f), Vec3f(1.f))), leaf(CsgHalfSpace{Vec3f(0.f), {-1, 0, 0}})}));
    sp = spans_of(cut, ray({-1.f, 0.5f, 0.5f}, {1, 0, 0}));
    EXPECT_TRUE(sp.empty()) << dump(sp);
}
