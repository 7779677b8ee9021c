// The real meshes in ../shared/data/meshes beside the checkout (their SOURCES.md lists the expected
// defects). Optional: skipped when that folder is absent -- the repository does not ship them
// (several are GPL).
#include <gtest/gtest.h>

#include <filesystem>

#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/read_mesh.h"

namespace voxray {
namespace {

const std::string kDir = VOXRAY_SOURCE_DIR "/../shared/data/meshes";

struct Expected {
    const char* file;
    MeshFormat format;
    size_t triangles, boundary_edges, non_manifold_edges, misoriented_edges, components;
    bool closed;
};

// The figures of SOURCES.md (after merging bit-identical vertices) and, where it gives none, ours.
TEST(MeshSharedData, MatchesSourcesMd) {
    if (!std::filesystem::exists(kDir)) GTEST_SKIP() << kDir << " not present";
    const Expected cases[] = {
        {"vtk_42400-IDGH.stl.gz", MeshFormat::stl_binary, 11036, 0, 0, 0, 1, true},
        {"openscad_example006.stl.gz", MeshFormat::stl_ascii, 11884, 0, 0, 0, 1, true},
        {"assimp_sphereWithHole.stl", MeshFormat::stl_ascii, 285, 9, 0, 0, 1, false},
        {"openscad_issue1580-back-to-back.stl", MeshFormat::stl_ascii, 10, 0, 2, 4, 1, false},
        {"openscad_issue1580-zero-area-triangle.stl", MeshFormat::stl_ascii, 14, 0, 0, 0, 1, true},
        {"invesalius_cranium_skin_hu-142.stl.gz", MeshFormat::stl_binary, 280251, 1075, 0, 0, 130, false},
        {"invesalius_cranium_bone_hu226.stl.gz", MeshFormat::stl_binary, 399757, 1414, 8, 78, 148, false},
    };
    for (const Expected& c : cases) {
        SCOPED_TRACE(c.file);
        const MeshFile f = read_mesh(kDir + "/" + c.file);
        const MeshDiagnostics d = diagnose_mesh(f.mesh);
        EXPECT_EQ(f.format, c.format);
        EXPECT_EQ(d.triangles, c.triangles);
        EXPECT_EQ(d.boundary_edges, c.boundary_edges);
        EXPECT_EQ(d.non_manifold_edges, c.non_manifold_edges);
        EXPECT_EQ(d.misoriented_edges, c.misoriented_edges);
        EXPECT_EQ(d.components, c.components);
        EXPECT_EQ(d.closed, c.closed);
    }
}

TEST(MeshSharedData, DefectDetails) {
    if (!std::filesystem::exists(kDir)) GTEST_SKIP() << kDir << " not present";
    {
        const MeshDiagnostics d = diagnose_mesh(read_mesh(kDir + "/openscad_issue1580-back-to-back.stl").mesh);
        EXPECT_EQ(d.duplicate_triangles, 1u);  // "1 duplicated face pair"
        EXPECT_EQ(d.zero_area_triangles, 2u);
    }
    {
        const MeshDiagnostics d = diagnose_mesh(read_mesh(kDir + "/openscad_issue1580-zero-area-triangle.stl").mesh);
        EXPECT_EQ(d.zero_area_triangles, 1u);  // a closed 10 mm cube plus one zero-area triangle
        EXPECT_NEAR(d.signed_volume_mm3, 1000.0, 1e-3);
        EXPECT_NEAR(d.area_mm2, 600.0, 1e-3);
    }
    {
        const MeshFile f = read_mesh(kDir + "/vtk_42400-IDGH.stl.gz");
        // Watertight with bit-identical merging only (tolerance far below float spacing here).
        const MeshDiagnostics exact = diagnose_mesh(f.mesh, 1e-9f);
        EXPECT_EQ(exact.index_degenerate_triangles, 0u);
        EXPECT_TRUE(exact.closed);
        EXPECT_EQ(exact.zero_area_triangles, 3u);  // "3 zero-area slivers"
        const MeshDiagnostics d = diagnose_mesh(f.mesh);
        EXPECT_NEAR(d.bounds.lo.x, 122.4, 0.05);
        EXPECT_NEAR(d.bounds.hi.z, 226.4, 0.05);
        EXPECT_GT(d.signed_volume_mm3, 0.0);
    }
    {
        const MeshDiagnostics d = diagnose_mesh(read_mesh(kDir + "/assimp_sphereWithHole.stl").mesh);
        EXPECT_EQ(d.holes, 1u);
    }
}

}  // namespace
}  // namespace voxray
