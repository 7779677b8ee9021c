// Mesh files -> TriangleMesh. The format is detected from the content, never the extension
// alone: binary STL (also when its 80-byte header starts with "solid"), ASCII STL, OBJ
// (tinyobjloader), PLY ASCII/binary, 3MF (lib3mf). gzip-compressed files are read transparently.
// Every size is checked against the file before anything is allocated; errors cite
// file:line:col (text) or file (byte N) (binary).
#pragma once

#include <string>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

enum class MeshFormat { stl_binary, stl_ascii, obj, ply_ascii, ply_binary, threemf };
const char* mesh_format_name(MeshFormat f);

struct MeshReadOptions {
    size_t max_memory_bytes = 0;  // 0: no limit beyond the file's own size checks
};

// A value per vertex carried beside the mesh, e.g. "deviation" (mm) from `voxray compare`;
// values[i] belongs to mesh.positions[i]. PLY carries them as vertex properties.
struct VertexScalar {
    std::string name;
    std::vector<float> values;
};

struct MeshFile {
    TriangleMesh mesh;
    MeshFormat format = MeshFormat::stl_binary;
    std::vector<std::string> warnings;  // e.g. "3 triangles have an index out of range: dropped"
    // PLY only: the scalar vertex properties other than x, y, z (int, float and double ones;
    // not normals nx/ny/nz, texture coordinates or 8-bit colours), in file order, through the
    // vertex merging. Where merged vertices disagree the first value is kept, with a warning.
    std::vector<VertexScalar> vertex_scalars;
};

MeshFile read_mesh(const std::string& path, const MeshReadOptions& options = {});
// The same from bytes in memory (fuzzing, tests); `name` is used in messages.
MeshFile read_mesh_bytes(const std::string& bytes, const std::string& name, const MeshReadOptions& options = {});

}  // namespace voxray
