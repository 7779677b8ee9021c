// Mesh operands of CSG solids, traced through Embree: each mesh's spans (inside intervals) along a
// ray's line, from all of its hits in one traversal. Also what voxelization uses for exact inside
// intervals along voxel rows.
#pragma once

#include <memory>
#include <vector>

#include "voxray/csg/csg_solid.h"
#include "voxray/surface/mesh_bvh.h"

namespace voxray {

// How pair_hits decided the spans of one ray.
enum class SpanPairing {
    winding,  // every hit faced a definite way and the crossings nested: inside where winding > 0
    parity,   // inconsistent facing (flipped, missing or grazed triangles): alternate by parity
};

// Pairs the sorted hits of a ray's whole line through a mesh (as MeshBvh::all_hits returns them)
// into sorted, disjoint spans. A closed, consistently oriented mesh pairs by the sign of
// dot(dir, normal) (entering where it is < 0) with a winding count, so nested or overlapping
// shells come out right; anything else falls back to parity (hits 0-1, 2-3, ...; an odd last
// hit is dropped). Span normals are outward relative to the span, unit length: the triangle's
// normal flipped where the triangle faces the wrong way. BoundaryHit::operand is left 0.
SpanPairing pair_hits(const std::vector<MeshHit>& hits, const Vec3f& dir, std::vector<Span>& out);

// The spans of `bvh` along the ray's line that overlap [tmin, tmax]. The line is traced from where
// it enters the mesh's bounds (possibly t < tmin: spans start before tmin when the ray starts
// inside) to where it leaves them.
void mesh_spans(const MeshBvh& bvh, const Ray& ray, float tmin, float tmax, std::vector<Span>& out);

class MeshOperandTracer : public MeshSpanTracer {
public:
    MeshOperandTracer() = default;
    explicit MeshOperandTracer(std::vector<std::shared_ptr<const MeshBvh>> meshes);

    // Appends a mesh and returns its index (the CsgNode's mesh operand index).
    uint32_t add(std::shared_ptr<const MeshBvh> mesh);
    size_t size() const { return m_meshes.size(); }
    const MeshBvh& mesh(uint32_t i) const { return *m_meshes.at(i); }

    void spans(uint32_t mesh, const Ray& ray, float tmin, float tmax, SpanList& out) const override;
    Bounds3f bounds(uint32_t mesh) const override;

private:
    std::vector<std::shared_ptr<const MeshBvh>> m_meshes;
};

}  // namespace voxray
