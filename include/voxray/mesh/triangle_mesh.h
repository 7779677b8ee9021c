// An indexed triangle mesh in millimetres, as every surface stage uses it: Embree geometry, CSG
// mesh operands, voxelization, compare. Readers (read_mesh.h) merge bit-identical vertices, so
// `positions` holds each distinct point once; welding with a tolerance is a diagnostic
// (mesh_diagnostics.h), never done silently.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

using Triangle = glm::u32vec3;  // vertex indices, counter-clockwise seen from outside

struct TriangleMesh {
    std::string name;                 // the file it came from, for messages
    std::vector<Vec3f> positions;     // millimetres, after the scene's units and transform
    std::vector<Triangle> triangles;  // every index < positions.size() (readers guarantee it)

    size_t size_bytes() const { return positions.size() * sizeof(Vec3f) + triangles.size() * sizeof(Triangle); }
    Bounds3f bounds() const {
        Bounds3f b;
        for (const Vec3f& p : positions) b.expand(p);
        return b;
    }
};

}  // namespace voxray
