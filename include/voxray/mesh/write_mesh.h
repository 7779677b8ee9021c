// TriangleMesh -> file, the format chosen by the extension: .stl (binary, facet normals from
// the corners) or .ply (binary little-endian, each VertexScalar as a `property float NAME` of
// the vertex element, which MeshLab, CloudCompare and ParaView show as a scalar field).
// Written to a temporary beside the target, then renamed: a failed write throws voxray::Error
// and leaves an existing file as it was.
#pragma once

#include <string>
#include <vector>

#include "voxray/mesh/read_mesh.h"
#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

// Throws voxray::Error for an unknown extension, scalars with STL, a scalar whose size differs
// from the vertex count or whose name is not a PLY word (or repeats, or is x/y/z), and I/O errors.
void write_mesh(const TriangleMesh& mesh, const std::string& path, const std::vector<VertexScalar>& scalars = {});

}  // namespace voxray
