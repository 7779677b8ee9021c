// ClosestPointIndex and its lane-wise triangle kernel against a reference that does not share
// their method: the distance to a triangle as the smaller of the distance to its plane (when the
// foot of the perpendicular lies inside, by edge-side tests) and the distances to its three
// edges as clamped segments, all in double; over a mesh, the minimum over every triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "../surface/test_meshes.h"
#include "voxray/analysis/compare/closest_points.h"
#include "voxray/core/rng.h"

namespace voxray {
namespace {

double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
    const Vec3d ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

double reference_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    double best = std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
    const Vec3d n = glm::cross(b - a, c - a);
    const double n2 = glm::dot(n, n);
    if (n2 > 0) {
        const Vec3d foot = p - glm::dot(p - a, n) / n2 * n;
        const bool inside = glm::dot(glm::cross(b - a, foot - a), n) >= 0 && glm::dot(glm::cross(c - b, foot - b), n) >= 0 &&
                            glm::dot(glm::cross(a - c, foot - c), n) >= 0;
        if (inside) best = std::min(best, glm::length(p - foot));
    }
    return best;
}

double reference_to_mesh(const TriangleMesh& m, const Vec3d& p) {
    double best = INFINITY;
    for (const Triangle& t : m.triangles)
        best = std::min(best, reference_distance(p, Vec3d(m.positions[t.x]), Vec3d(m.positions[t.y]), Vec3d(m.positions[t.z])));
    return best;
}

Vec3f random_point(Rng& rng, float lo, float hi) {
    return Vec3f(lo + (hi - lo) * rng.uniform(), lo + (hi - lo) * rng.uniform(), lo + (hi - lo) * rng.uniform());
}

// One triangle per cluster, every lane the same: the kernel alone.
ClusterClosest closest_on_one(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
    TriangleCluster cluster;
    for (int l = 0; l < kClusterLanes; ++l) set_cluster_lane(cluster, l, a, b, c, 7);
    return closest_in_cluster(cluster, p);
}

TEST(ClosestInCluster, MatchesPlaneAndEdgeDistancesOnRandomTriangles) {
    Rng rng(11, 0, 0);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3f a = random_point(rng, -1, 1), b = random_point(rng, -1, 1);
        // Every fourth triangle a sliver: c near the line ab.
        const Vec3f c = i % 4 ? random_point(rng, -1, 1) : a + (0.3f + rng.uniform()) * (b - a) + 1e-3f * random_point(rng, -1, 1);
        const Vec3f p = random_point(rng, -2, 2);
        const ClusterClosest k = closest_on_one(p, a, b, c);
        const double want = reference_distance(Vec3d(p), Vec3d(a), Vec3d(b), Vec3d(c));
        worst = std::max(worst, std::abs(std::sqrt(double(k.distance2)) - want));
        // The point it names lies on the triangle and is that far from p.
        ASSERT_NEAR(reference_distance(Vec3d(k.point), Vec3d(a), Vec3d(b), Vec3d(c)), 0.0, 2e-6) << "case " << i;
        ASSERT_NEAR(glm::length(Vec3d(p) - Vec3d(k.point)), std::sqrt(double(k.distance2)), 2e-6) << "case " << i;
    }
    EXPECT_LT(worst, 2e-6);  // float rounding on unit-sized triangles
}

TEST(ClosestInCluster, DegenerateTrianglesAreTheirSegmentOrPoint) {
    const Vec3f a(0, 0, 0), b(2, 0, 0), mid(1, 0, 0);
    for (const Vec3f& p : {Vec3f(1, 1, 0), Vec3f(-1, 0.5f, 0), Vec3f(3, 0, 2), Vec3f(0.5f, 0, 0)}) {
        const double to_segment = segment_distance(Vec3d(p), Vec3d(a), Vec3d(b));
        EXPECT_NEAR(std::sqrt(closest_on_one(p, a, b, mid).distance2), to_segment, 1e-6);  // collinear
        EXPECT_NEAR(std::sqrt(closest_on_one(p, a, b, b).distance2), to_segment, 1e-6);    // a repeated vertex
        EXPECT_NEAR(std::sqrt(closest_on_one(p, mid, mid, mid).distance2), glm::length(Vec3d(p - mid)), 1e-6);  // a point
    }
}

TEST(ClosestInCluster, NearestLaneWinsAndTheLowestOnATie) {
    TriangleCluster cluster;
    for (int l = 0; l < kClusterLanes; ++l)  // triangles in the planes z = l, l = 0..7
        set_cluster_lane(cluster, l, Vec3f(0, 0, float(l)), Vec3f(1, 0, float(l)), Vec3f(0, 1, float(l)), uint32_t(100 + l));
    const ClusterClosest near5 = closest_in_cluster(cluster, Vec3f(0.2f, 0.2f, 5.3f));
    EXPECT_EQ(cluster.triangle[near5.lane], 105u);
    EXPECT_NEAR(std::sqrt(near5.distance2), 0.3, 1e-6);
    const ClusterClosest tie = closest_in_cluster(cluster, Vec3f(0.2f, 0.2f, 2.5f));  // as far from z = 2 as from 3
    EXPECT_EQ(tie.lane, 2);
}

// An icosphere of radius 10 (about 1.3 mm edges at 4 subdivisions): queries on, near and far
// from it, against the reference over every triangle.
class ClosestPointIndexTest : public ::testing::Test {
protected:
    std::shared_ptr<TriangleMesh> mesh = test::icosphere_mesh(Vec3f(0.3f, -0.2f, 0.1f), 10.f, 4);
};

TEST_F(ClosestPointIndexTest, MatchesTheReferenceNearAndFarFromTheMesh) {
    const ClosestPointIndex index(mesh);
    Rng rng(12, 0, 0);
    double worst = 0;
    int queries = 0;
    // Offsets from the sphere from a hundredth of a cell (answered in the cell) to well beyond
    // the grid's margin (answered by the BVH).
    for (float offset : {0.f, 0.01f, 0.1f, 0.5f, 1.f, 2.f, 4.f, 9.f, 25.f}) {
        for (int i = 0; i < 300; ++i) {
            Vec3f dir = random_point(rng, -1, 1);
            if (glm::length(dir) < 1e-3f) continue;
            dir = glm::normalize(dir);
            const Vec3f p = Vec3f(0.3f, -0.2f, 0.1f) + (10.f + (i % 2 ? offset : -std::min(offset, 9.5f))) * dir;
            ClosestPoint c;
            ASSERT_TRUE(index.closest_point(p, kInfinity, c));
            const double want = reference_to_mesh(*mesh, Vec3d(p));
            worst = std::max(worst, std::abs(double(c.distance) - want));
            const Triangle& t = mesh->triangles[c.triangle];
            ASSERT_NEAR(reference_distance(Vec3d(c.point), Vec3d(mesh->positions[t.x]), Vec3d(mesh->positions[t.y]),
                                           Vec3d(mesh->positions[t.z])),
                        0.0, 1e-5)
                << "the point is not on the triangle it names";
            ++queries;
        }
    }
    EXPECT_LT(worst, 1e-5);
    EXPECT_GT(index.fallbacks(), 0u);                   // the far ones
    EXPECT_LT(index.fallbacks(), uint64_t(queries) / 3);  // the near ones never
}

TEST_F(ClosestPointIndexTest, NothingWithinMaxDistanceIsNone) {
    const ClosestPointIndex index(mesh);
    Rng rng(13, 0, 0);
    for (int i = 0; i < 500; ++i) {
        const Vec3f p = random_point(rng, -30, 30);
        const double want = reference_to_mesh(*mesh, Vec3d(p));
        for (float reach : {0.05f, 0.5f, 2.f, 8.f}) {
            ClosestPoint c;
            const bool found = index.closest_point(p, reach, c);
            if (want < reach - 1e-4) {
                ASSERT_TRUE(found) << "reach " << reach << ", distance " << want;
                EXPECT_NEAR(c.distance, want, 1e-5);
            } else if (want > reach + 1e-4) {
                ASSERT_FALSE(found) << "reach " << reach << ", distance " << want;
            }
        }
    }
}

TEST_F(ClosestPointIndexTest, AgreesWithMeshBvh) {
    const ClosestPointIndex index(mesh);
    const MeshBvh bvh(mesh, BvhQuality::medium);
    Rng rng(14, 0, 0);
    for (int i = 0; i < 3000; ++i) {
        const Vec3f p = random_point(rng, -12, 12);
        ClosestPoint a, b;
        ASSERT_TRUE(index.closest_point(p, 30.f, a));
        ASSERT_TRUE(bvh.closest_point(p, 30.f, b));
        EXPECT_NEAR(a.distance, b.distance, 1e-5);
        EXPECT_LT(glm::length(a.point - b.point), 1e-3f);  // one point (a tie may differ in triangle)
    }
}

// A CAD-like mesh: two triangles make a 100 mm square, 20 000 tiny ones (0.01 mm) a patch on a
// rod above it. Cells from the mean triangle size would list each big triangle in ~10^8 cells;
// the index grows its cells instead, and stays exact.
TEST(ClosestPointIndex, FewLargeTrianglesAmongManySmallStayBounded) {
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->positions = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}};
    mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
    Rng rng(15, 0, 0);
    for (int i = 0; i < 20000; ++i) {
        const Vec3f c(50.f + 5.f * rng.uniform(), 50.f + 5.f * rng.uniform(), 3.f + 5.f * rng.uniform());
        const uint32_t base = uint32_t(mesh->positions.size());
        mesh->positions.insert(mesh->positions.end(), {c, c + Vec3f(0.01f, 0, 0), c + Vec3f(0, 0.01f, 0.005f)});
        mesh->triangles.push_back(Triangle(base, base + 1, base + 2));
    }
    const ClosestPointIndex index(mesh);
    EXPECT_LT(index.memory_bytes(), size_t(64) * mesh->triangles.size() + (size_t(9) << 20)) << "cell " << index.cell_mm() << " mm";
    for (int i = 0; i < 300; ++i) {
        const Vec3f p = Vec3f(100.f * rng.uniform(), 100.f * rng.uniform(), -5.f + 15.f * rng.uniform());
        ClosestPoint c;
        ASSERT_TRUE(index.closest_point(p, kInfinity, c));
        EXPECT_NEAR(c.distance, reference_to_mesh(*mesh, Vec3d(p)), 1e-4) << "query " << i;
    }
}

// Queries far beyond the grid from many tasks at once: the first to need the BVH builds it while
// the others wait (the build runs isolated, so a waiting thread cannot steal a query that would
// wait on the same build).
TEST_F(ClosestPointIndexTest, TheFallbackIsBuiltOnceUnderParallelQueries) {
    const ClosestPointIndex index(mesh);
    const MeshBvh bvh(mesh, BvhQuality::medium);
    std::vector<Vec3f> far(2000);
    Rng rng(16, 0, 0);
    for (Vec3f& p : far) p = random_point(rng, -1, 1) * 200.f + Vec3f(300.f, 0.f, 0.f);
    std::vector<float> got(far.size()), want(far.size());
    tbb::parallel_for(size_t(0), far.size(), [&](size_t i) {
        ClosestPoint c;
        got[i] = index.closest_point(far[i], kInfinity, c) ? c.distance : -1.f;
    });
    for (size_t i = 0; i < far.size(); ++i) {
        ClosestPoint c;
        want[i] = bvh.closest_point(far[i], kInfinity, c) ? c.distance : -1.f;
        EXPECT_NEAR(got[i], want[i], 1e-4) << "query " << i;
    }
    EXPECT_EQ(index.fallbacks(), far.size());
}

TEST(ClosestPointIndex, AnEmptyMeshHasNoClosestPoint) {
    const ClosestPointIndex index(std::make_shared<TriangleMesh>());
    ClosestPoint c;
    EXPECT_FALSE(index.closest_point(Vec3f(0.f), kInfinity, c));
}

}  // namespace
}  // namespace voxray
