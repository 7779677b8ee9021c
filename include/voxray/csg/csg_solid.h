// A CSG tree made ready for ray queries: transforms inverted, world bounds per node (so a ray
// skips every subtree whose box it misses), operands numbered. Queries allocate nothing for
// trees whose span lists fit SpanList's inline storage.
#pragma once

#include <string>
#include <vector>

#include "voxray/csg/csg_tree.h"
#include "voxray/csg/span.h"
#include "voxray/csg/span_list.h"

namespace voxray {

// Mesh operands are traced by the caller (through Embree, src/surface); CSG only needs their
// spans. `spans` appends, in t order, the spans of mesh `mesh` along the ray's line that overlap
// [tmin, tmax], pairing entering and leaving hits (BoundaryHit::operand is set by CsgSolid).
class MeshSpanTracer {
public:
    virtual ~MeshSpanTracer() = default;
    virtual void spans(uint32_t mesh, const Ray& ray, float tmin, float tmax, SpanList& out) const = 0;
    virtual Bounds3f bounds(uint32_t mesh) const = 0;  // world
};

// One operand as diagnostics name it: "cylinder at scene.toml:12:5".
struct CsgOperandInfo {
    std::string kind;
    SourceLoc loc;
};

class CsgSolid {
public:
    // `meshes` may be null when the tree has no mesh operands; it must outlive the solid.
    explicit CsgSolid(const CsgNode& root, const MeshSpanTracer* meshes = nullptr);

    // World bounds of the solid (finite: a half-space is bounded by the other operands it is
    // intersected with or subtracted from; a tree that is unbounded is an error at construction).
    Bounds3f bounds() const;

    // The solid's spans along the ray's line that overlap [tmin, tmax], sorted, disjoint;
    // enter.t < tmin when the ray starts inside.
    void spans(const Ray& ray, float tmin, float tmax, SpanList& out) const;

    // The first boundary with tmin < t <= tmax (entering or leaving); false when there is none.
    // hit.normal is the solid's outward normal there (flipped on subtracted surfaces).
    bool first_boundary(const Ray& ray, float tmin, float tmax, BoundaryHit& hit) const;

    bool contains(const Vec3f& p) const;

    size_t operand_count() const;
    const CsgOperandInfo& operand(uint32_t i) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> m_impl;
};

}  // namespace voxray
