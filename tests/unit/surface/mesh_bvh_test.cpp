// MeshBvh and MeshOperandTracer against closed form: a box and an icosphere built here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "test_meshes.h"
#include "voxray/core/rng.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/surface/mesh_span_tracer.h"

namespace voxray {
namespace {

using test::box_mesh;
using test::icosphere_mesh;

Ray make_ray(Vec3f o, Vec3f d) { return Ray{o, glm::normalize(d)}; }

TEST(MeshBvh, FirstHitBox) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    MeshHit hit;
    ASSERT_TRUE(bvh.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, kInfinity, hit));
    EXPECT_FLOAT_EQ(hit.t, 4.f);
    EXPECT_NEAR(hit.normal.x, -1.f, 1e-6f);
    EXPECT_NEAR(glm::length(hit.normal), 1.f, 1e-6f);
    // tmax before the box: no hit; tmin past the entry: the exit.
    EXPECT_FALSE(bvh.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, 3.9f, hit));
    ASSERT_TRUE(bvh.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 4.5f, kInfinity, hit));
    EXPECT_FLOAT_EQ(hit.t, 6.f);
    EXPECT_NEAR(hit.normal.x, 1.f, 1e-6f);
    // A negative tmin (Embree needs tnear >= 0: the origin moves back).
    ASSERT_TRUE(bvh.first_hit(make_ray({0.f, 0.3f, 0.2f}, {0, 0, 1}), -10.f, kInfinity, hit));
    EXPECT_NEAR(hit.t, -1.2f, 1e-6f);
    EXPECT_NEAR(hit.normal.z, -1.f, 1e-6f);
    EXPECT_FALSE(bvh.first_hit(make_ray({-5.f, 3.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, hit));
}

TEST(MeshBvh, FirstHitIcosphereMatchesSphere) {
    const float r = 2.f;
    auto mesh = icosphere_mesh(Vec3f(1.f, 2.f, 3.f), r, 4);
    const float chord = test::chord_error(*mesh, Vec3f(1.f, 2.f, 3.f), r);
    MeshBvh bvh(mesh);
    Rng rng(7, 0, 0);
    for (int i = 0; i < 200; ++i) {
        const Vec3f d = glm::normalize(Vec3f(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
        const Ray ray{Vec3f(1.f, 2.f, 3.f) - 10.f * d, d};
        MeshHit hit;
        ASSERT_TRUE(bvh.first_hit(ray, 0.f, kInfinity, hit));
        EXPECT_NEAR(hit.t, 10.f - r, chord + 1e-4f);
        EXPECT_LT(glm::dot(hit.normal, d), -0.99f);  // outward, against the ray
    }
}

// Embree's documentation words Ng's orientation differently across versions; measured with 3.13.5,
// its unnormalized Ng points the same way as voxray's MeshHit::normal = normalize(cross(v1 - v0,
// v2 - v0)). MeshBvh computes its own normal anyway; this pins the relation for code that reads
// Ng from bvh.scene() directly (render instancing).
TEST(MeshBvh, EmbreeNgAgreesWithOurNormal) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    RTCRayHit rh;
    std::memset(&rh, 0, sizeof(rh));
    rh.ray.org_x = -5.f; rh.ray.org_y = 0.3f; rh.ray.org_z = 0.2f;
    rh.ray.dir_x = 1.f;
    rh.ray.tfar = kInfinity;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(bvh.scene(), &ctx, &rh);
    ASSERT_NE(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
    MeshHit hit;
    ASSERT_TRUE(bvh.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, kInfinity, hit));
    const Vec3f ng = glm::normalize(Vec3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    EXPECT_NEAR(glm::dot(ng, hit.normal), 1.f, 1e-6f);
}

// Both buffer paths: capacity == size (Embree-owned padded copy) and capacity > size (shared).
TEST(MeshBvh, SharedAndCopiedBuffersAgree) {
    auto copied = box_mesh(Vec3f(-1.f), Vec3f(1.f));
    copied->positions.shrink_to_fit();
    copied->triangles.shrink_to_fit();
    auto shared = std::make_shared<TriangleMesh>(*copied);
    shared->positions.reserve(shared->positions.size() + 1);
    shared->triangles.reserve(shared->triangles.size() + 1);
    MeshBvh a(copied), b(shared);
    MeshHit ha, hb;
    ASSERT_TRUE(a.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0.1f, 0}), 0.f, kInfinity, ha));
    ASSERT_TRUE(b.first_hit(make_ray({-5.f, 0.3f, 0.2f}, {1, 0.1f, 0}), 0.f, kInfinity, hb));
    EXPECT_EQ(ha.t, hb.t);
    EXPECT_EQ(ha.triangle, hb.triangle);
}

TEST(MeshBvh, AllHitsThroughBoxIsTwo) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    std::vector<MeshHit> hits;
    bvh.all_hits(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, kInfinity, hits);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_FLOAT_EQ(hits[0].t, 4.f);
    EXPECT_FLOAT_EQ(hits[1].t, 6.f);
    // Limited range: only the exit.
    bvh.all_hits(make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 5.f, 100.f, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_FLOAT_EQ(hits[0].t, 6.f);
}

// The rule: hits at the same t (within 1e-6 x scale) facing the same way along the ray are one
// crossing. Through a face's triangulation diagonal, an edge (two faces) or a corner (three faces,
// up to six triangles) the ray still crosses the box twice.
TEST(MeshBvh, AllHitsThroughSharedEdgesAndVerticesCountOnce) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    std::vector<MeshHit> hits;
    // Through the face centres, which lie on each face's diagonal.
    bvh.all_hits(make_ray({-5.f, 0.f, 0.f}, {1, 0, 0}), 0.f, kInfinity, hits);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_FLOAT_EQ(hits[0].t, 4.f);
    // Through the edge x = y = 1 and out through x = y = -1.
    bvh.all_hits(make_ray({3.f, 3.f, 0.3f}, {-1, -1, 0}), 0.f, kInfinity, hits);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].t, 2.f * std::sqrt(2.f), 1e-5f);
    EXPECT_NEAR(hits[1].t, 4.f * std::sqrt(2.f), 1e-5f);
    // Through the corner (1,1,1) and out through (-1,-1,-1).
    bvh.all_hits(make_ray({5.f, 5.f, 5.f}, {-1, -1, -1}), 0.f, kInfinity, hits);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].t, 4.f * std::sqrt(3.f), 1e-5f);
    EXPECT_NEAR(hits[1].t, 6.f * std::sqrt(3.f), 1e-5f);
    EXPECT_LT(glm::dot(hits[0].normal, glm::normalize(Vec3f(-1.f))), 0.f);
    EXPECT_GT(glm::dot(hits[1].normal, glm::normalize(Vec3f(-1.f))), 0.f);
}

// Touching an edge from outside: the two faces there face opposite ways, so both stay (or the
// watertight test reports neither); either way an even count and at most an empty span.
TEST(MeshBvh, AllHitsGrazingAnEdgeStaysEven) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    std::vector<MeshHit> hits;
    const Ray ray = make_ray({0.f, 0.3f, 2.f}, {1, 0, -1});  // touches the edge x = z = 1 at y = 0.3
    bvh.all_hits(ray, 0.f, kInfinity, hits);
    EXPECT_EQ(hits.size() % 2, 0u) << hits.size();
    std::vector<Span> spans;
    pair_hits(hits, ray.dir, spans);
    for (const Span& s : spans) EXPECT_NEAR(s.exit.t - s.enter.t, 0.f, 1e-5f);
}

TEST(MeshBvh, ClosestPointBox) {
    MeshBvh bvh(box_mesh(Vec3f(-1.f), Vec3f(1.f)));
    ClosestPoint cp;
    // Inside: the nearest face.
    ASSERT_TRUE(bvh.closest_point({0.5f, 0.2f, 0.1f}, kInfinity, cp));
    EXPECT_NEAR(cp.distance, 0.5f, 1e-6f);
    EXPECT_NEAR(cp.point.x, 1.f, 1e-6f);
    EXPECT_NEAR(cp.point.y, 0.2f, 1e-6f);
    // Outside, nearest to an edge and to a corner.
    ASSERT_TRUE(bvh.closest_point({3.f, 3.f, 0.f}, kInfinity, cp));
    EXPECT_NEAR(cp.distance, std::sqrt(8.f), 1e-5f);
    EXPECT_NEAR(cp.point.x, 1.f, 1e-6f);
    EXPECT_NEAR(cp.point.y, 1.f, 1e-6f);
    EXPECT_NEAR(cp.point.z, 0.f, 1e-6f);
    ASSERT_TRUE(bvh.closest_point({2.f, -3.f, 4.f}, kInfinity, cp));
    EXPECT_NEAR(cp.distance, std::sqrt(1.f + 4.f + 9.f), 1e-5f);
    // On the surface.
    ASSERT_TRUE(bvh.closest_point({1.f, 0.2f, -0.3f}, kInfinity, cp));
    EXPECT_NEAR(cp.distance, 0.f, 1e-6f);
    // Limited radius.
    EXPECT_FALSE(bvh.closest_point({3.f, 0.f, 0.f}, 1.5f, cp));
    EXPECT_TRUE(bvh.closest_point({3.f, 0.f, 0.f}, 2.5f, cp));
    EXPECT_NEAR(cp.distance, 2.f, 1e-6f);
}

TEST(MeshBvh, ClosestPointIcosphere) {
    const float r = 3.f;
    const Vec3f c(0.5f, -1.f, 2.f);
    auto mesh = icosphere_mesh(c, r, 4);
    const float chord = test::chord_error(*mesh, c, r);
    MeshBvh bvh(mesh);
    Rng rng(11, 0, 0);
    for (int i = 0; i < 300; ++i) {
        const Vec3f d = glm::normalize(Vec3f(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
        const float dist = 0.2f + 5.f * rng.uniform();  // from the centre
        ClosestPoint cp;
        ASSERT_TRUE(bvh.closest_point(c + dist * d, kInfinity, cp));
        EXPECT_NEAR(cp.distance, std::abs(dist - r), chord + 1e-4f);
        EXPECT_NEAR(glm::length(cp.point - c), r, chord + 1e-4f);
    }
}

TEST(MeshOperandTracer, BoxSpansFromOutside) {
    MeshOperandTracer tracer;
    const uint32_t id = tracer.add(std::make_shared<MeshBvh>(box_mesh(Vec3f(-1.f), Vec3f(1.f))));
    SpanList spans;
    tracer.spans(id, make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, kInfinity, spans);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_FLOAT_EQ(spans[0].enter.t, 4.f);
    EXPECT_FLOAT_EQ(spans[0].exit.t, 6.f);
    EXPECT_NEAR(spans[0].enter.normal.x, -1.f, 1e-6f);
    EXPECT_NEAR(spans[0].exit.normal.x, 1.f, 1e-6f);
    // [tmin, tmax] before or after the box: nothing; overlapping its end: the whole span.
    spans.clear();
    tracer.spans(id, make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, 3.f, spans);
    EXPECT_EQ(spans.size(), 0u);
    tracer.spans(id, make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 5.5f, 7.f, spans);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_FLOAT_EQ(spans[0].enter.t, 4.f);
    EXPECT_EQ(tracer.bounds(id).hi, Vec3f(1.f));
}

TEST(MeshOperandTracer, BoxSpansFromInsideStartBeforeTmin) {
    MeshOperandTracer tracer;
    tracer.add(std::make_shared<MeshBvh>(box_mesh(Vec3f(-1.f), Vec3f(1.f))));
    SpanList spans;
    tracer.spans(0, make_ray({0.2f, 0.1f, 0.f}, {0, 0, 1}), 0.f, kInfinity, spans);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_NEAR(spans[0].enter.t, -1.f, 1e-6f);
    EXPECT_NEAR(spans[0].exit.t, 1.f, 1e-6f);
    EXPECT_NEAR(spans[0].enter.normal.z, -1.f, 1e-6f);
    EXPECT_NEAR(spans[0].exit.normal.z, 1.f, 1e-6f);
}

TEST(MeshOperandTracer, IcosphereNormalsOutwardAndUnit) {
    const Vec3f c(1.f, 1.f, 1.f);
    MeshOperandTracer tracer;
    tracer.add(std::make_shared<MeshBvh>(icosphere_mesh(c, 2.f, 3)));
    Rng rng(3, 0, 0);
    for (int i = 0; i < 200; ++i) {
        const Vec3f d = glm::normalize(Vec3f(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
        const Vec3f o = c + 1.5f * (Vec3f(rng.uniform(), rng.uniform(), rng.uniform()) - 0.5f);  // inside
        const Ray ray{o, d};
        SpanList spans;
        tracer.spans(0, ray, 0.f, kInfinity, spans);
        ASSERT_EQ(spans.size(), 1u);
        EXPECT_LT(spans[0].enter.t, 0.f);
        EXPECT_GT(spans[0].exit.t, 0.f);
        for (const BoundaryHit& b : {spans[0].enter, spans[0].exit}) {
            EXPECT_NEAR(glm::length(b.normal), 1.f, 1e-5f);
            EXPECT_GT(glm::dot(b.normal, ray.at(b.t) - c), 0.f);
        }
    }
}

TEST(MeshOperandTracer, FlippedTriangleFallsBackToParityWithOutwardNormals) {
    auto mesh = box_mesh(Vec3f(-1.f), Vec3f(1.f));
    // Flip both triangles of the +x face (indices 2 and 3 in box_mesh's face order).
    std::swap(mesh->triangles[2].y, mesh->triangles[2].z);
    std::swap(mesh->triangles[3].y, mesh->triangles[3].z);
    MeshBvh bvh(mesh);
    const Ray ray = make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0});
    std::vector<MeshHit> hits;
    bvh.all_hits(ray, 0.f, kInfinity, hits);
    ASSERT_EQ(hits.size(), 2u);
    std::vector<Span> spans;
    EXPECT_EQ(pair_hits(hits, ray.dir, spans), SpanPairing::parity);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_FLOAT_EQ(spans[0].enter.t, 4.f);
    EXPECT_FLOAT_EQ(spans[0].exit.t, 6.f);
    EXPECT_NEAR(spans[0].exit.normal.x, 1.f, 1e-6f);
}

TEST(MeshOperandTracer, OverlappingShellsMergeByWinding) {
    // Two overlapping boxes in one mesh: parity would see a hole in the overlap, winding does not.
    auto a = box_mesh(Vec3f(-1.f), Vec3f(1.f));
    auto b = box_mesh(Vec3f(0.f, -1.f, -1.f), Vec3f(2.f, 1.f, 1.f));
    const uint32_t base = static_cast<uint32_t>(a->positions.size());
    for (const Vec3f& p : b->positions) a->positions.push_back(p);
    for (const Triangle& t : b->triangles) a->triangles.push_back(t + Triangle(base));
    MeshBvh bvh(a);
    std::vector<Span> spans;
    mesh_spans(bvh, make_ray({-5.f, 0.3f, 0.2f}, {1, 0, 0}), 0.f, kInfinity, spans);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_FLOAT_EQ(spans[0].enter.t, 4.f);
    EXPECT_FLOAT_EQ(spans[0].exit.t, 7.f);
}

TEST(MeshOperandTracer, NonOverlappingSortedSpansFromBrokenMesh) {
    // A box missing one triangle: odd hit counts along some rays. Spans stay sorted and disjoint.
    auto mesh = box_mesh(Vec3f(-1.f), Vec3f(1.f));
    mesh->triangles.erase(mesh->triangles.begin() + 2);
    MeshBvh bvh(mesh);
    Rng rng(5, 0, 0);
    for (int i = 0; i < 500; ++i) {
        const Vec3f d = glm::normalize(Vec3f(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
        const Vec3f o = 0.9f * (Vec3f(rng.uniform(), rng.uniform(), rng.uniform()) * 2.f - 1.f);
        std::vector<Span> spans;
        mesh_spans(bvh, Ray{o, d}, -100.f, 100.f, spans);
        for (size_t k = 0; k < spans.size(); ++k) {
            EXPECT_LE(spans[k].enter.t, spans[k].exit.t);
            if (k > 0) EXPECT_LE(spans[k - 1].exit.t, spans[k].enter.t);
        }
    }
}

}  // namespace
}  // namespace voxray
