// write_mesh: STL and PLY round trips through read_mesh, vertex scalars in the PLY header and
// back through the reader, and failed writes that leave nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "voxray/core/error.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/mesh/write_mesh.h"

namespace voxray {
namespace {

namespace fs = std::filesystem;

// A closed, outward-oriented tetrahedron.
TriangleMesh tetrahedron() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.5f}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    return m;
}

class MeshWrite : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("voxray_mesh_write_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                           "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    size_t files_in_dir() const { return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }
    fs::path dir;
};

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]);
    for (size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]);
}

TEST_F(MeshWrite, StlRoundTrip) {
    const TriangleMesh m = tetrahedron();
    write_mesh(m, path("t.stl"));
    const MeshFile f = read_mesh(path("t.stl"));
    EXPECT_EQ(f.format, MeshFormat::stl_binary);
    // The STL soup is merged back in first-appearance order: compare the triangles' corners.
    ASSERT_EQ(f.mesh.positions.size(), m.positions.size());
    ASSERT_EQ(f.mesh.triangles.size(), m.triangles.size());
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(f.mesh.positions[f.mesh.triangles[t][k]], m.positions[m.triangles[t][k]]);
    EXPECT_TRUE(diagnose_mesh(f.mesh).closed);
    EXPECT_NEAR(diagnose_mesh(f.mesh).signed_volume_mm3, 1.5 / 6.0, 1e-6);
    EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(MeshWrite, PlyRoundTripWithScalars) {
    const TriangleMesh m = tetrahedron();
    const std::vector<VertexScalar> scalars = {{"deviation", {0.1f, -0.2f, 0.3f, -0.4f}}, {"quality", {1, 2, 3, 4}}};
    write_mesh(m, path("t.PLY"), scalars);
    std::ifstream in(path("t.PLY"), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string header = text.str().substr(0, text.str().find("end_header"));
    EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
    EXPECT_NE(header.find("property float deviation\n"), std::string::npos);
    EXPECT_NE(header.find("property float quality\n"), std::string::npos);

    const MeshFile f = read_mesh(path("t.PLY"));
    EXPECT_EQ(f.format, MeshFormat::ply_binary);
    expect_same_mesh(m, f.mesh);
    ASSERT_EQ(f.vertex_scalars.size(), 2u);
    EXPECT_EQ(f.vertex_scalars[0].name, "deviation");
    EXPECT_EQ(f.vertex_scalars[0].values, scalars[0].values);
    EXPECT_EQ(f.vertex_scalars[1].values, scalars[1].values);
}

TEST_F(MeshWrite, ReaderKeepsTheFirstScalarOfMergedVertices) {
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty double quality\nproperty uchar red\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 1 5 9\n1 0 0 1 6 9\n0 0 0 1 7 9\n0 1 0 1 8 9\n3 0 1 3\n";
    const MeshFile f = read_mesh_bytes(ply, "merged.ply");
    ASSERT_EQ(f.mesh.positions.size(), 3u);
    ASSERT_EQ(f.vertex_scalars.size(), 1u);  // nx is a normal, red a colour
    EXPECT_EQ(f.vertex_scalars[0].name, "quality");
    EXPECT_EQ(f.vertex_scalars[0].values, (std::vector<float>{5, 6, 8}));
    bool warned = false;
    for (const std::string& w : f.warnings) warned = warned || w.find("disagree on 'quality'") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST_F(MeshWrite, UnwritablePathErrorsWithoutTemporary) {
    const TriangleMesh m = tetrahedron();
    EXPECT_THROW(write_mesh(m, path("missing-folder/t.stl")), Error);
    // A directory where the file should be: the rename fails, the temporary is removed.
    fs::create_directories(dir / "taken.ply" / "inside");
    EXPECT_THROW(write_mesh(m, path("taken.ply")), Error);
    EXPECT_EQ(files_in_dir(), 1u);  // only taken.ply/
}

TEST_F(MeshWrite, FailedWriteLeavesExistingFile) {
    const TriangleMesh m = tetrahedron();
    write_mesh(m, path("keep.ply"));
    const auto size = fs::file_size(path("keep.ply"));
    EXPECT_THROW(write_mesh(m, path("keep.ply"), {{"bad name", {0, 0, 0, 0}}}), Error);
    EXPECT_THROW(write_mesh(m, path("keep.ply"), {{"short", {0, 0}}}), Error);
    EXPECT_THROW(write_mesh(m, path("keep.ply"), {{"x", {0, 0, 0, 0}}}), Error);
    EXPECT_EQ(fs::file_size(path("keep.ply")), size);
    EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(MeshWrite, RefusesUnknownExtensionAndStlScalars) {
    const TriangleMesh m = tetrahedron();
    EXPECT_THROW(write_mesh(m, path("t.obj")), Error);
    EXPECT_THROW(write_mesh(m, path("t.stl"), {{"deviation", {0, 0, 0, 0}}}), Error);
    EXPECT_EQ(files_in_dir(), 0u);
}

}  // namespace
}  // namespace voxray
