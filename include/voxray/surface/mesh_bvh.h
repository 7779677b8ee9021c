// One triangle mesh in its own Embree scene: the unit that render scenes instance (never copy),
// that CSG uses for mesh operands, and that voxelization and compare query for ray parity and
// closest points. The vertex and index arrays are shared with Embree, not copied.
#pragma once

#include <memory>
#include <vector>

#include <embree3/rtcore.h>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct MeshHit {
    float t = kInfinity;
    Vec3f normal{0.f};   // geometric, unit; outward for a counter-clockwise-wound closed mesh
    uint32_t triangle = 0;
};

struct ClosestPoint {
    Vec3f point{0.f};
    float distance = kInfinity;
    uint32_t triangle = 0;
};

enum class BvhQuality { high, medium };

class MeshBvh {
public:
    // high: SAH with spatial splits, for meshes traced every frame; medium: builds several times
    // faster, for BVHs queried once (compare's point queries, voxelization).
    explicit MeshBvh(std::shared_ptr<const TriangleMesh> mesh, BvhQuality quality = BvhQuality::high);
    ~MeshBvh();
    MeshBvh(const MeshBvh&) = delete;
    MeshBvh& operator=(const MeshBvh&) = delete;

    RTCScene scene() const { return m_scene; }  // committed
    const TriangleMesh& mesh() const { return *m_mesh; }
    Bounds3f bounds() const { return m_bounds; }

    // The nearest hit with tmin <= t <= tmax.
    bool first_hit(const Ray& ray, float tmin, float tmax, MeshHit& hit) const;
    // Every hit with tmin <= t <= tmax, sorted by t, in one traversal.
    void all_hits(const Ray& ray, float tmin, float tmax, std::vector<MeshHit>& out) const;
    // The closest point of the mesh to p within max_distance (rtcPointQuery); false if none.
    bool closest_point(const Vec3f& p, float max_distance, ClosestPoint& out) const;

private:
    std::shared_ptr<const TriangleMesh> m_mesh;
    RTCScene m_scene = nullptr;
    Bounds3f m_bounds;
};

}  // namespace voxray
