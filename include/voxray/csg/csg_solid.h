// A CSG tree made ready for ray queries: transforms inverted, world bounds per node (so a ray
// skips every subtree whose box it misses), operands numbered. Queries allocate nothing for
// trees whose span lists fit SpanList's inline storage.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "voxray/csg/csg_tree.h"
#include "voxray/csg/span.h"
#include "voxray/csg/span_list.h"

namespace voxray {

// Mesh operands are traced by the caller (through Embree, src/surface); CSG only needs their
// spans. `spans` appends, in t order, the spans of mesh `mesh` along the ray's line that overlap
// [tmin, tmax], pairing entering and leaving hits (BoundaryHit::operand is set by CsgSolid).
//
// Spaces: the tracer works in the mesh's own space (the file's coordinates scaled by
// CsgMeshRef::mm_per_unit), and `bounds` is in that space. When the mesh leaf or any node above
// it has a transform, CsgSolid hands the tracer the ray transformed into the mesh's space with
// its direction NOT normalised, so t is the world t, and transforms the returned normals to
// world (inverse transpose, normalised); the tracer must not apply the CSG nodes' transforms
// itself. Without transforms that space is the world and the ray is the caller's.
class MeshSpanTracer {
public:
    virtual ~MeshSpanTracer() = default;
    virtual void spans(uint32_t mesh, const Ray& ray, float tmin, float tmax, SpanList& out) const = 0;
    virtual Bounds3f bounds(uint32_t mesh) const = 0;  // the mesh's space (see above)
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
    // enter.t < tmin when the ray starts inside. Replaces out's contents. Exact within
    // [tmin, tmax]; ends outside it may be cut short by operands culled there. Gaps and spans
    // no longer than epsilon(ray) do not appear (docs/csg.md).
    void spans(const Ray& ray, float tmin, float tmax, SpanList& out) const;

    // The first boundary with tmin < t <= tmax (entering or leaving); false when there is none.
    // hit.normal is the solid's outward normal there (flipped on subtracted surfaces).
    bool first_boundary(const Ray& ray, float tmin, float tmax, BoundaryHit& hit) const;
    // first_boundary's answer without the hit: the same spans, their normals not computed (for
    // shadow rays).
    bool any_boundary(const Ray& ray, float tmin, float tmax) const;

    // Whether p is in the (closed) solid, by the spans of a line through p: consistent with
    // spans(), mesh operands included.
    bool contains(const Vec3f& p) const;

    // The length below which spans and the gaps between them are dropped: kRelEpsilon times the
    // ray's coordinate scale, max|origin| + max|coordinate of bounds()| (docs/csg.md).
    static constexpr float kRelEpsilon = 1e-6f;
    float epsilon(const Ray& ray) const;

    size_t operand_count() const;
    const CsgOperandInfo& operand(uint32_t i) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> m_impl;
};

}  // namespace voxray
