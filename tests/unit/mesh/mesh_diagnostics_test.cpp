// Diagnostics against meshes built by hand with known answers.
#include <gtest/gtest.h>

#include <numbers>

#include "mesh_test_util.h"
#include "voxray/mesh/mesh_diagnostics.h"

namespace voxray {
namespace {

using namespace test;

TEST(MeshDiagnostics, ClosedUnitCube) {
    MeshDiagnostics d = diagnose_mesh(unit_cube());
    EXPECT_EQ(d.triangles, 12u);
    EXPECT_EQ(d.input_vertices, 8u);
    EXPECT_EQ(d.welded_vertices, 8u);
    EXPECT_EQ(d.edges, 18u);
    EXPECT_EQ(d.boundary_edges, 0u);
    EXPECT_EQ(d.non_manifold_edges, 0u);
    EXPECT_EQ(d.misoriented_edges, 0u);
    EXPECT_EQ(d.index_degenerate_triangles + d.zero_area_triangles + d.duplicate_triangles, 0u);
    EXPECT_EQ(d.components, 1u);
    EXPECT_TRUE(d.closed);
    EXPECT_NEAR(d.signed_volume_mm3, 1.0, 1e-12);
    EXPECT_NEAR(d.area_mm2, 6.0, 1e-12);
    EXPECT_TRUE(d.weld_tolerance_default);
    EXPECT_NEAR(d.weld_tolerance_mm, 1e-5 * std::sqrt(3.0), 1e-9);
    EXPECT_TRUE(d.problems.empty()) << d.problems.front();
}

TEST(MeshDiagnostics, InsideOutCubeHasNegativeVolume) {
    TriangleMesh m = unit_cube();
    for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_TRUE(d.closed);
    EXPECT_NEAR(d.signed_volume_mm3, -1.0, 1e-12);
    ASSERT_FALSE(d.problems.empty());
    EXPECT_NE(d.problems[0].find("inside out"), std::string::npos);
}

TEST(MeshDiagnostics, CubeWithOneTriangleRemoved) {
    TriangleMesh m = unit_cube();
    m.triangles.pop_back();
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(d.boundary_edges, 3u);
    EXPECT_EQ(d.holes, 1u);
    EXPECT_FALSE(d.closed);
    EXPECT_NEAR(d.area_mm2, 5.5, 1e-12);
    ASSERT_FALSE(d.problems.empty());
    EXPECT_EQ(d.problems[0], "3 boundary edges in 1 hole: the mesh is open");
}

TEST(MeshDiagnostics, DuplicatedFace) {
    TriangleMesh m = unit_cube();
    m.triangles.push_back(m.triangles[3]);
    Triangle flipped = m.triangles[5];
    std::swap(flipped[0], flipped[1]);
    m.triangles.push_back(flipped);
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(d.duplicate_triangles, 2u);  // either orientation
    EXPECT_EQ(d.non_manifold_edges, 6u);   // each copy's 3 edges now have 3 faces
    EXPECT_FALSE(d.closed);
}

TEST(MeshDiagnostics, FlippedFace) {
    TriangleMesh m = unit_cube();
    std::swap(m.triangles[4][1], m.triangles[4][2]);
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(d.misoriented_edges, 3u);
    EXPECT_EQ(d.boundary_edges, 0u);
    EXPECT_TRUE(d.closed);  // closed, but its volume is wrong: the problems say so
    EXPECT_NE(d.problems[0].find("3 misoriented edges"), std::string::npos);
}

TEST(MeshDiagnostics, TwoCubesSharingAnEdge) {
    TriangleMesh m = unit_cube();
    TriangleMesh b = unit_cube();
    // The second cube at (1, 1, 0): its edge x = y = 1 lies on the first one's.
    const uint32_t base = uint32_t(m.positions.size());
    for (Vec3f p : b.positions) m.positions.push_back(p + Vec3f(1, 1, 0));
    for (Triangle t : b.triangles) m.triangles.push_back(t + Triangle(base));
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(m.positions.size(), 16u);
    EXPECT_EQ(d.welded_vertices, 14u);  // the shared edge's two corners weld
    EXPECT_EQ(d.non_manifold_edges, 1u);
    EXPECT_EQ(d.components, 1u);
    EXPECT_FALSE(d.closed);
    EXPECT_NEAR(d.signed_volume_mm3, 2.0, 1e-12);
}

TEST(MeshDiagnostics, ZeroAreaAndIndexDegenerateTriangles) {
    TriangleMesh m = unit_cube();
    m.positions.push_back({0.5f, 0.0f, 0.0f});  // on the edge 0-1: a collinear triangle
    m.triangles.push_back({0, 1, 8});
    m.triangles.push_back({2, 2, 3});  // two equal indices
    m.positions.push_back({1.0f, 1.0f, 1.0f + 1e-7f});  // welds into corner 7
    m.triangles.push_back({7, 9, 6});
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(d.index_degenerate_triangles, 2u);
    EXPECT_EQ(d.zero_area_triangles, 1u);
    EXPECT_EQ(d.welded_vertices, 9u);
    EXPECT_NEAR(d.area_mm2, 6.0, 1e-6);
    // A tolerance below the 1e-7 gap keeps the corners apart.
    MeshDiagnostics fine = diagnose_mesh(m, 1e-9f);
    EXPECT_FALSE(fine.weld_tolerance_default);
    EXPECT_EQ(fine.index_degenerate_triangles, 1u);
    EXPECT_EQ(fine.welded_vertices, 10u);
}

TEST(MeshDiagnostics, WeldingJoinsCracks) {
    // Each triangle of the cube with its own corners, each moved by a different few 1e-6 mm: closed
    // only after welding.
    TriangleMesh cube = unit_cube(), soup;
    for (const Triangle& t : cube.triangles) {
        Triangle s;
        for (int c = 0; c < 3; ++c) {
            soup.positions.push_back(cube.positions[t[c]] + Vec3f(float(soup.positions.size() + 1) * 5e-7f));
            s[c] = uint32_t(soup.positions.size() - 1);
        }
        soup.triangles.push_back(s);
    }
    MeshDiagnostics welded = diagnose_mesh(soup, 1e-4f);
    EXPECT_EQ(welded.welded_vertices, 8u);
    EXPECT_TRUE(welded.closed);
    MeshDiagnostics exact = diagnose_mesh(soup, 1e-9f);
    EXPECT_EQ(exact.boundary_edges, 36u);
    EXPECT_EQ(exact.components, 12u);
}

TEST(MeshDiagnostics, IcosphereVolumeAndArea) {
    const float r = 10.0f;
    TriangleMesh m = icosphere(4, r);
    MeshDiagnostics d = diagnose_mesh(m);
    EXPECT_EQ(d.triangles, 20u * 256u);
    EXPECT_TRUE(d.closed);
    EXPECT_EQ(d.misoriented_edges, 0u);
    EXPECT_EQ(d.edges, d.triangles * 3 / 2);
    EXPECT_EQ(d.welded_vertices + d.triangles - d.edges, 2u);  // Euler characteristic of a sphere
    const double pi = std::numbers::pi;
    // An inscribed polyhedron is a little smaller than the sphere: within 0.5% at level 4.
    EXPECT_NEAR(d.signed_volume_mm3, 4.0 / 3.0 * pi * r * r * r, 0.005 * 4.0 / 3.0 * pi * r * r * r);
    EXPECT_LT(d.signed_volume_mm3, 4.0 / 3.0 * pi * r * r * r);
    EXPECT_NEAR(d.area_mm2, 4.0 * pi * r * r, 0.005 * 4.0 * pi * r * r);
    EXPECT_TRUE(d.problems.empty());
}

TEST(MeshDiagnostics, EmptyAndNonFinite) {
    TriangleMesh empty;
    MeshDiagnostics d = diagnose_mesh(empty);
    EXPECT_FALSE(d.closed);
    EXPECT_EQ(d.weld_tolerance_mm, 0.0f);
    ASSERT_FALSE(d.problems.empty());
    EXPECT_EQ(d.problems[0], "the mesh has no triangles");
    TriangleMesh nan = unit_cube();
    nan.positions[0].x = std::nanf("");
    MeshDiagnostics n = diagnose_mesh(nan);
    EXPECT_EQ(n.non_finite_vertices, 1u);
    EXPECT_TRUE(std::isfinite(n.area_mm2));
}

}  // namespace
}  // namespace voxray
