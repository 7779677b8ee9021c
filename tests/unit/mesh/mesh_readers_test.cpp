// Every mesh reader on small files written here: binary STL (also with a "solid" header), ASCII
// STL, OBJ with quads, PLY ASCII / binary LE / BE with extra properties and elements, 3MF written
// with lib3mf's own writer, and gzip around each.
#include <gtest/gtest.h>

#include <Model/COM/NMR_DLLInterfaces.h>

#include "mesh_test_util.h"
#include "voxray/mesh/mesh_diagnostics.h"

namespace voxray {
namespace {

using namespace test;

// The unit cube came back whole: 8 shared corners, 12 triangles, closed with volume 1.
void expect_unit_cube(const MeshFile& f, float scale = 1.0f, Vec3f offset = Vec3f(0)) {
    EXPECT_EQ(f.mesh.positions.size(), 8u);
    EXPECT_EQ(f.mesh.triangles.size(), 12u);
    MeshDiagnostics d = diagnose_mesh(f.mesh);
    EXPECT_TRUE(d.closed);
    EXPECT_EQ(d.misoriented_edges, 0u);
    EXPECT_NEAR(d.signed_volume_mm3, double(scale * scale * scale), 1e-4 * scale * scale * scale);
    EXPECT_NEAR(d.bounds.lo.x, offset.x, 1e-5);
    EXPECT_NEAR(d.bounds.hi.z, offset.z + scale, 1e-5);
}

TEST(MeshReaders, BinaryStl) {
    TempDir dir;
    write_file(dir.file("cube.stl"), binary_stl(unit_cube()));
    MeshFile f = read_mesh(dir.file("cube.stl"));
    EXPECT_EQ(f.format, MeshFormat::stl_binary);
    expect_unit_cube(f);
}

TEST(MeshReaders, BinaryStlWhoseHeaderSaysSolid) {
    // SolidWorks and others start binary headers with "solid": the exact size decides.
    MeshFile f = read_mesh_bytes(binary_stl(unit_cube(), "solid cube exported as binary"), "solid.stl");
    EXPECT_EQ(f.format, MeshFormat::stl_binary);
    expect_unit_cube(f);
}

TEST(MeshReaders, BinaryStlTrailingBytesWarn) {
    MeshFile f = read_mesh_bytes(binary_stl(unit_cube()) + "extra", "trail.stl");
    EXPECT_EQ(f.format, MeshFormat::stl_binary);
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_NE(f.warnings[0].find("5 bytes after"), std::string::npos);
}

TEST(MeshReaders, AsciiStlWithTwoSolids) {
    TriangleMesh a = unit_cube(), b = unit_cube();
    for (Vec3f& p : b.positions) p += Vec3f(5, 0, 0);
    std::string text = ascii_stl(a, "first") + ascii_stl(b, "second part");
    MeshFile f = read_mesh_bytes(text, "two.stl");
    EXPECT_EQ(f.format, MeshFormat::stl_ascii);
    EXPECT_EQ(f.mesh.positions.size(), 16u);
    EXPECT_EQ(f.mesh.triangles.size(), 24u);
    MeshDiagnostics d = diagnose_mesh(f.mesh);
    EXPECT_EQ(d.components, 2u);
    EXPECT_NEAR(d.signed_volume_mm3, 2.0, 1e-5);
}

TEST(MeshReaders, AsciiStlNumberForms) {
    const std::string text =
        "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex +1.0E+0 0 0\n  vertex 0 1e0 -0\n"
        " endloop\nendfacet\nendsolid\n";
    MeshFile f = read_mesh_bytes(text, "n.stl");
    ASSERT_EQ(f.mesh.triangles.size(), 1u);
    EXPECT_EQ(f.mesh.positions.size(), 3u);  // -0 and 0 are one point
    EXPECT_EQ(f.mesh.positions[1], Vec3f(1, 0, 0));
}

TEST(MeshReaders, ObjWithQuadsAndPolygon) {
    // The cube as 6 quads plus a comment, a group and negative (relative) indices on one face.
    std::string obj = "# cube\no cube\n";
    for (int i = 0; i < 8; ++i) obj += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
    obj += "g sides\nf 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf -7 -5 -1 -3\n";
    TempDir dir;
    write_file(dir.file("cube.obj"), obj);
    MeshFile f = read_mesh(dir.file("cube.obj"));
    EXPECT_EQ(f.format, MeshFormat::obj);
    expect_unit_cube(f);
}

TEST(MeshReaders, ObjHexagonIsFanned) {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 2 0\nv -1 1 0\nf 1 2 3 4 5 6\n";
    MeshFile f = read_mesh_bytes(obj, "hex.obj");
    EXPECT_EQ(f.mesh.triangles.size(), 4u);
    EXPECT_NEAR(diagnose_mesh(f.mesh).area_mm2, 4.0, 1e-5);
}

// PLY: the cube as quads, with extra vertex properties (normals, a colour), an extra element
// before the faces, and an extra face property.
std::string ply_header(const char* format) {
    return std::string("ply\nformat ") + format + " 1.0\ncomment made by voxray tests\n"
           "element vertex 8\nproperty float x\nproperty float nx\nproperty double y\nproperty float z\n"
           "property uchar red\n"
           "element material 2\nproperty list uchar float weights\nproperty int id\n"
           "element face 6\nproperty uchar flags\nproperty list uchar int vertex_indices\nproperty short tag\n"
           "end_header\n";
}
const int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

std::string ply_ascii_cube() {
    std::string s = ply_header("ascii");
    for (int i = 0; i < 8; ++i)
        s += std::to_string(i & 1) + " 0.5 " + std::to_string((i >> 1) & 1) + ".0 " + std::to_string((i >> 2) & 1) + " 200\n";
    s += "3 0.1 0.2 0.3 7\n0 8\n";
    for (const auto& q : kQuads)
        s += "1 4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
             std::to_string(q[3]) + " -3\n";
    return s;
}

template <class T> std::string be_or_le(T v, bool big) {
    std::string s = to_bytes(&v, sizeof v);
    if (big) std::reverse(s.begin(), s.end());
    return s;
}

std::string ply_binary_cube(bool big) {
    std::string s = ply_header(big ? "binary_big_endian" : "binary_little_endian");
    for (int i = 0; i < 8; ++i) {
        s += be_or_le(float(i & 1), big) + be_or_le(0.5f, big) + be_or_le(double((i >> 1) & 1), big) +
             be_or_le(float((i >> 2) & 1), big) + std::string(1, char(200));
    }
    s += std::string(1, char(3)) + be_or_le(0.1f, big) + be_or_le(0.2f, big) + be_or_le(0.3f, big) + be_or_le(int32_t(7), big);
    s += std::string(1, char(0)) + be_or_le(int32_t(8), big);
    for (const auto& q : kQuads) {
        s += std::string(1, char(1)) + std::string(1, char(4));
        for (int c = 0; c < 4; ++c) s += be_or_le(int32_t(q[c]), big);
        s += be_or_le(int16_t(-3), big);
    }
    return s;
}

TEST(MeshReaders, PlyAscii) {
    MeshFile f = read_mesh_bytes(ply_ascii_cube(), "cube.ply");
    EXPECT_EQ(f.format, MeshFormat::ply_ascii);
    expect_unit_cube(f);
}

TEST(MeshReaders, PlyBinaryLittleEndian) {
    MeshFile f = read_mesh_bytes(ply_binary_cube(false), "le.ply");
    EXPECT_EQ(f.format, MeshFormat::ply_binary);
    expect_unit_cube(f);
}

TEST(MeshReaders, PlyBinaryBigEndian) {
    MeshFile f = read_mesh_bytes(ply_binary_cube(true), "be.ply");
    EXPECT_EQ(f.format, MeshFormat::ply_binary);
    expect_unit_cube(f);
}

TEST(MeshReaders, PlyVertexIndexNameAndCrlf) {
    std::string s = "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                    "property float z\r\nelement face 1\r\nproperty list uint8 uint32 vertex_index\r\nend_header\r\n"
                    "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n";
    MeshFile f = read_mesh_bytes(s, "crlf.ply");
    EXPECT_EQ(f.mesh.triangles.size(), 1u);
}

TEST(MeshReaders, Gzip) {
    MeshFile a = read_mesh_bytes(gzip_bytes(binary_stl(unit_cube())), "cube.stl.gz");
    EXPECT_EQ(a.format, MeshFormat::stl_binary);
    expect_unit_cube(a);
    MeshFile b = read_mesh_bytes(gzip_bytes(ply_binary_cube(true)), "cube.ply.gz");
    EXPECT_EQ(b.format, MeshFormat::ply_binary);
    expect_unit_cube(b);
    TempDir dir;
    write_file(dir.file("cube.stl.gz"), gzip_bytes(ascii_stl(unit_cube())));
    MeshFile c = read_mesh(dir.file("cube.stl.gz"));
    EXPECT_EQ(c.format, MeshFormat::stl_ascii);
    expect_unit_cube(c);
}

// A 3MF package written with lib3mf: the unit cube in centimetres, placed by a build item that
// translates it by (2, 0, 0) cm -- so the reader must apply both the unit and the transform.
void write_3mf_cube(const std::string& path) {
    using namespace NMR;
    PLib3MFModel* model = nullptr;
    ASSERT_EQ(lib3mf_createmodel(&model), LIB3MF_OK);
    ASSERT_EQ(lib3mf_model_setunit(model, MODELUNIT_CENTIMETER), LIB3MF_OK);
    PLib3MFModelMeshObject* mesh = nullptr;
    ASSERT_EQ(lib3mf_model_addmeshobject(model, &mesh), LIB3MF_OK);
    TriangleMesh cube = unit_cube();
    std::vector<MODELMESHVERTEX> v;
    for (const Vec3f& p : cube.positions) v.push_back({{p.x, p.y, p.z}});
    std::vector<MODELMESHTRIANGLE> t;
    for (const Triangle& tri : cube.triangles) t.push_back({{tri[0], tri[1], tri[2]}});
    ASSERT_EQ(lib3mf_meshobject_setgeometry(mesh, v.data(), DWORD(v.size()), t.data(), DWORD(t.size())), LIB3MF_OK);
    MODELTRANSFORM m = {{{1, 0, 0, 2}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
    PLib3MFModelBuildItem* item = nullptr;
    ASSERT_EQ(lib3mf_model_addbuilditem(model, mesh, &m, &item), LIB3MF_OK);
    PLib3MFModelWriter* writer = nullptr;
    ASSERT_EQ(lib3mf_model_querywriter(model, "3mf", &writer), LIB3MF_OK);
    ASSERT_EQ(lib3mf_writer_writetofileutf8(writer, path.c_str()), LIB3MF_OK);
    lib3mf_release(writer);
    lib3mf_release(item);
    lib3mf_release(mesh);
    lib3mf_release(model);
}

TEST(MeshReaders, ThreeMfWrittenByLib3mf) {
    TempDir dir;
    write_3mf_cube(dir.file("cube.3mf"));
    MeshFile f = read_mesh(dir.file("cube.3mf"));
    EXPECT_EQ(f.format, MeshFormat::threemf);
    expect_unit_cube(f, 10.0f, Vec3f(20, 0, 0));
    // The same package gzipped, from memory.
    std::ifstream in(dir.file("cube.3mf"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expect_unit_cube(read_mesh_bytes(gzip_bytes(bytes), "cube.3mf.gz"), 10.0f, Vec3f(20, 0, 0));
}

TEST(MeshReaders, FormatNames) {
    EXPECT_STREQ(mesh_format_name(MeshFormat::stl_binary), "binary STL");
    EXPECT_STREQ(mesh_format_name(MeshFormat::threemf), "3MF");
}

}  // namespace
}  // namespace voxray
