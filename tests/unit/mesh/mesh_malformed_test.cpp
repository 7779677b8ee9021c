// Broken mesh files, each generated here: every one must throw voxray::Error citing where it
// broke (byte offset for binary, line:col for text) -- never crash, never allocate from a count.
#include <gtest/gtest.h>

#include "mesh_test_util.h"

namespace voxray {
namespace {

using namespace test;

std::string error_reading(const std::string& bytes, const std::string& name, const MeshReadOptions& o = {}) {
    return mesh_error_of([&] { read_mesh_bytes(bytes, name, o); });
}

#define EXPECT_CONTAINS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(MeshMalformed, TruncatedBinaryStl) {
    std::string stl = binary_stl(unit_cube());
    stl.resize(84 + 50 * 5 + 17);
    std::string e = error_reading(stl, "cut.stl");
    EXPECT_CONTAINS(e, "cut.stl (byte 80): binary STL says 12 triangles but the file holds 5");
}

TEST(MeshMalformed, HugeBinaryStlCount) {
    std::string stl = binary_stl(unit_cube());
    const uint32_t huge = 1000000;
    std::memcpy(stl.data() + 80, &huge, 4);
    EXPECT_CONTAINS(error_reading(stl, "huge.stl"), "binary STL says 1000000 triangles but the file holds 12");
    const uint32_t max = 0xFFFFFFFFu;
    std::memcpy(stl.data() + 80, &max, 4);
    EXPECT_CONTAINS(error_reading(stl, "max.stl"), "says 4294967295 triangles");
}

TEST(MeshMalformed, MemoryLimit) {
    MeshReadOptions o;
    o.max_memory_bytes = 200;
    EXPECT_CONTAINS(error_reading(binary_stl(unit_cube()), "cap.stl", o), "more than the memory limit of 200 bytes");
    EXPECT_CONTAINS(error_reading(gzip_bytes(std::string(100000, ' ')), "bomb.stl.gz", o), "gzip data expands to more than");
}

TEST(MeshMalformed, AsciiStlBadTokenHasLineAndColumn) {
    std::string text = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertx 1 0 0\n";
    EXPECT_CONTAINS(error_reading(text, "typo.stl"), "typo.stl:5:4: expected 'vertex' or 'endloop', got 'vertx'");
    EXPECT_CONTAINS(error_reading(text, "typo.stl"), "did you mean 'vertex'?");
    std::string number = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n";
    EXPECT_CONTAINS(error_reading(number, "num.stl"), "num.stl:5:10: expected a number (vertex y), got 'zero'");
    std::string early = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n";
    EXPECT_CONTAINS(error_reading(early, "early.stl"), "got the end of the file");
    std::string two = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n";
    EXPECT_CONTAINS(error_reading(two, "two.stl"), "two.stl:2:1: facet has 2 vertices");
}

TEST(MeshMalformed, PlyFaceIndexOutOfRange) {
    std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    EXPECT_CONTAINS(error_reading(ply, "idx.ply"), "idx.ply:13:7: face 0 refers to vertex 7, but there are only 3 vertices");
    std::string neg = ply;
    neg.replace(neg.size() - 2, 1, "-1");
    EXPECT_CONTAINS(error_reading(neg, "neg.ply"), "refers to vertex -1");
}

TEST(MeshMalformed, PlyBinaryIndexOutOfRangeCitesByte) {
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const size_t body = ply.size();
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    ply += to_bytes(v, sizeof v);
    const int32_t f[3] = {0, 1, 99};
    ply += std::string(1, char(3)) + to_bytes(f, sizeof f);
    EXPECT_CONTAINS(error_reading(ply, "b.ply"), "b.ply (byte " + std::to_string(body + 36 + 1 + 8) + "): face 0 refers to vertex 99");
}

TEST(MeshMalformed, PlyCountLargerThanFile) {
    std::string ply = "ply\nformat binary_big_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n" + std::string(24, '\0');
    EXPECT_CONTAINS(error_reading(ply, "count.ply"),
                    "count.ply:3: PLY says 4000000000 vertex elements (at least 12 bytes each) but only 24 bytes follow the header");
    std::string faces = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 99999999999\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
    EXPECT_CONTAINS(error_reading(faces, "faces.ply"), "faces.ply:7: PLY says 99999999999 face elements");
    std::string list = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n" +
                       std::string(36, '\0') + "\xff\xff\xff\x7f";
    EXPECT_CONTAINS(error_reading(list, "list.ply"), "face 0 has 2147483647 corners, more than the file can hold");
    // Found by fuzz_mesh: an ASCII count far beyond long long once reached a cast for the message.
    std::string huge = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n4.9e98 0 1 2\n";
    EXPECT_CONTAINS(error_reading(huge, "huge.ply"), "huge.ply:13:1: face 0 has 4.9e+98 corners");
}

TEST(MeshMalformed, CoordinatesBeyondFloat) {
    std::string stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 1e39\n";
    EXPECT_CONTAINS(error_reading(stl, "big.stl"), "big.stl:5:12: coordinate 1e+39 is beyond the range of a 32-bit float");
    std::string ply = "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double z\n"
                      "end_header\n0 -1e400 0\n";
    // Beyond double too: read as -inf, which a float holds (the diagnostics count it as non-finite).
    EXPECT_EQ(error_reading(ply, "inf.ply"), "");
    ply.replace(ply.find("-1e400"), 6, "-1e300");
    EXPECT_CONTAINS(error_reading(ply, "big.ply"), "big.ply:8:3: coordinate -1e+300 is beyond");
}

TEST(MeshMalformed, PlyHeaderErrors) {
    EXPECT_CONTAINS(error_reading("ply\nformat binary_middle_endian 1.0\nend_header\n", "f.ply"),
                    "f.ply:2:8: unknown PLY format 'binary_middle_endian'");
    EXPECT_CONTAINS(error_reading("ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n", "t.ply"),
                    "t.ply:4:10: unknown PLY type 'flaot' did you mean 'float'?");
    EXPECT_CONTAINS(error_reading("ply\nformat ascii 1.0\nelement vertex 1\n", "h.ply"), "no 'end_header'");
    // Issue 15: a version other than 1.0 was read as if it were 1.0 (an empty mesh, exit 0).
    EXPECT_CONTAINS(error_reading("ply\nformat ascii 9.9\nelement vertex 0\nend_header\n", "v.ply"),
                    "v.ply:2:14: PLY version '9.9' is not read: 1.0 is the only PLY version");
    EXPECT_CONTAINS(error_reading("ply\nformat ascii\nend_header\n", "nv.ply"), "nv.ply:2:1: 'format ascii' needs the version, 1.0");
    EXPECT_CONTAINS(error_reading("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "xyz.ply"),
                    "needs properties x, y and z");
}

TEST(MeshMalformed, EmptyAndNonMeshFiles) {
    EXPECT_CONTAINS(error_reading("", "empty.stl"), "empty.stl: the file is empty (0 bytes)");
    TempDir dir;
    write_file(dir.file("empty.stl"), "");
    EXPECT_CONTAINS(mesh_error_of([&] { read_mesh(dir.file("empty.stl")); }), "the file is empty");
    EXPECT_CONTAINS(mesh_error_of([&] { read_mesh(dir.file("missing.stl")); }), "missing.stl: no such file");
    EXPECT_CONTAINS(error_reading("\x89PNG\r\n\x1a\n", "png.stl"), "png.stl: not a mesh file (8 bytes)");
    EXPECT_CONTAINS(error_reading("hello world, this is just some text that is no mesh at all, but long enough to be 84 bytes.", "t.obj"),
                    "not a mesh file: a text file");
    // Binary junk of a plausible size is read as binary STL and refused by its count.
    std::string junk(300, '\x7f');
    EXPECT_CONTAINS(error_reading(junk, "junk.stl"), "junk.stl (byte 80): binary STL says 2139062143 triangles but the file holds 4");
}

TEST(MeshMalformed, ObjErrors) {
    EXPECT_CONTAINS(error_reading("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "range.obj"),
                    "range.obj: OBJ: 1 face(s) refer to a vertex that does not exist (3 vertices)");
    EXPECT_CONTAINS(error_reading("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 0\n", "zero.obj"), "zero.obj:5: OBJ: Failed parse `f' line");
}

TEST(MeshMalformed, CorruptGzipAnd3mf) {
    std::string gz = gzip_bytes(binary_stl(unit_cube()));
    EXPECT_CONTAINS(error_reading(gz.substr(0, gz.size() / 2), "half.stl.gz"), "gzip data ends early");
    std::string bad = gz;
    bad[12] = char(bad[12] ^ 0x55);
    bad[13] = char(bad[13] ^ 0x55);
    std::string e = error_reading(bad, "bad.stl.gz");
    EXPECT_FALSE(e.empty());
    EXPECT_CONTAINS(error_reading(std::string("PK\x03\x04", 4) + std::string(60, 'z'), "x.3mf"), "x.3mf: 3MF: cannot read the package");
}

}  // namespace
}  // namespace voxray
