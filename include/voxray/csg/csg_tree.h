// A CSG solid: analytic primitives and closed meshes combined by union, intersection and
// difference, as a tree (the scene's [csg.tree] table, docs/scene-format.md). Leaves are the
// operands; each node may carry an affine transform (object -> world).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray {

struct CsgSphere { Vec3f center{0.f}; float radius = 1.f; };
struct CsgBox { Vec3f lo{-1.f}, hi{1.f}; };
// Between the end caps' centres p0 and p1 (POV-Ray's cylinder), capped.
struct CsgCylinder { Vec3f p0{0.f}, p1{0.f, 0.f, 1.f}; float radius = 1.f; };
// Radius r0 at p0 to r1 at p1, capped; a cone when one radius is 0, truncated otherwise.
struct CsgCone { Vec3f p0{0.f}, p1{0.f, 0.f, 1.f}; float r0 = 1.f, r1 = 0.f; };
// Around `axis` (unit) through `center`: major radius R to the tube's centre, minor radius r.
struct CsgTorus { Vec3f center{0.f}; Vec3f axis{0.f, 0.f, 1.f}; float major = 1.f, minor = 0.25f; };
// The solid side is where dot(normal, x - point) <= 0 (normal points out of the material).
struct CsgHalfSpace { Vec3f point{0.f}; Vec3f normal{0.f, 0.f, 1.f}; };
// A closed triangle mesh operand: an index into the solid's mesh list (loaded by build_scene,
// traced through Embree). `file` is kept for messages; `mm_per_unit` is the file's `units`
// (scene::parse_units), for the loader to apply: CsgSolid works in the scaled mesh.
struct CsgMeshRef { uint32_t mesh = 0; std::string file; double mm_per_unit = 1.0; };

using CsgPrimitive = std::variant<CsgSphere, CsgBox, CsgCylinder, CsgCone, CsgTorus, CsgHalfSpace, CsgMeshRef>;

enum class CsgOp { union_, intersection, difference };

struct CsgNode {
    SourceLoc loc;                       // where the node is written, for messages
    bool is_leaf = true;
    CsgPrimitive primitive;              // leaves
    CsgOp op = CsgOp::union_;            // inner nodes: children[0] op children[1] op ...
    std::vector<CsgNode> children;       // difference: children[0] minus all the others
    bool has_transform = false;
    Mat4d world_from_object{1.0};
};

}  // namespace voxray
