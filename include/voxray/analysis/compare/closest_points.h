// Closest points on a triangle mesh for compare's two directions: a million queries each, from
// points that lie on or near the mesh (the other surface is a fraction of a voxel away).
// MeshBvh answers the same question with an Embree point query that calls back once per
// triangle (~8 per query, each reading an index triple and three scattered vertices); with the
// two BVH builds that was most of compare's time. Here a uniform grid lists the triangles whose
// bounding box meets each cell (cells in blocks, stored only where the mesh is). A query tests
// the triangles of its own cell; when the distance found is less than the distance to the
// cell's walls, nothing outside the cell can be closer and the answer is exact. Otherwise rings
// of neighbours follow (exact once the ball stays inside the block searched, or the block covers
// the search range); only a query beyond the grid or the rings falls back to MeshBvh, which is
// built on the first such query.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"
#include "voxray/surface/mesh_bvh.h"  // ClosestPoint, and the fallback

namespace voxray {

inline constexpr int kClusterLanes = 8;

// Up to kClusterLanes triangles as arrays (a lane per triangle): vertex a, the edges b - a and
// c - a and their dot products. Unused lanes repeat a used one.
struct alignas(64) TriangleCluster {
    float ax[kClusterLanes], ay[kClusterLanes], az[kClusterLanes];
    float abx[kClusterLanes], aby[kClusterLanes], abz[kClusterLanes];
    float acx[kClusterLanes], acy[kClusterLanes], acz[kClusterLanes];
    float ab_ab[kClusterLanes], ab_ac[kClusterLanes], ac_ac[kClusterLanes];
    uint32_t triangle[kClusterLanes];  // index in the mesh
};

// Triangle `lane` of `cluster` becomes triangle abc.
void set_cluster_lane(TriangleCluster& cluster, int lane, const Vec3f& a, const Vec3f& b, const Vec3f& c, uint32_t triangle);

struct ClusterClosest {
    int lane = 0;
    float distance2 = 0;  // squared distance from the query point to `point`
    Vec3f point{0.f};
};

// The closest point to p over the cluster's triangles (Ericson's Voronoi-region test, evaluated
// for every lane with selects instead of branches, so it vectorises); the lowest lane wins a tie.
ClusterClosest closest_in_cluster(const TriangleCluster& cluster, const Vec3f& p);

class ClosestPointIndex {
public:
    // Borrows the mesh (as MeshBvh does): it must not change while the index lives.
    explicit ClosestPointIndex(std::shared_ptr<const TriangleMesh> mesh);
    ~ClosestPointIndex();
    ClosestPointIndex(const ClosestPointIndex&) = delete;
    ClosestPointIndex& operator=(const ClosestPointIndex&) = delete;

    // The closest point of the mesh to p within max_distance; false if none. Thread-safe. The
    // same as MeshBvh::closest_point to float rounding (a tie may name another triangle).
    bool closest_point(const Vec3f& p, float max_distance, ClosestPoint& out) const;

    float cell_mm() const { return m_cell; }
    size_t memory_bytes() const { return (m_block.size() + m_first.size() + m_listed.size()) * sizeof(uint32_t); }
    uint64_t fallbacks() const { return m_fallbacks.load(); }  // queries MeshBvh answered

private:
    // Cells come in blocks of kBlock^3; only blocks that some triangle meets have cells stored,
    // so the cells can be small (a triangle or so) without a table for all of the bounding box.
    static constexpr int kBlock = 4, kBlockCells = kBlock * kBlock * kBlock;
    static constexpr uint32_t kNoBlock = ~0u;
    static constexpr size_t kNoSlot = ~size_t(0);
    size_t slot(const glm::ivec3& cell) const;  // where the cell is in m_first, or kNoSlot

    const MeshBvh& bvh() const;

    std::shared_ptr<const TriangleMesh> m_mesh;
    Vec3f m_origin{0.f};
    float m_cell = 1.f;
    glm::ivec3 m_dims{0}, m_block_dims{0};
    std::vector<uint32_t> m_block;   // per block (x fastest): its number among used blocks, or kNoBlock
    std::vector<uint32_t> m_first;   // per cell of the used blocks: where its triangles start in m_listed
    std::vector<uint32_t> m_listed;  // triangle indices, cell after cell, each cell in mesh order
    mutable std::once_flag m_bvh_built;
    mutable std::unique_ptr<MeshBvh> m_bvh;
    mutable std::atomic<uint64_t> m_fallbacks{0};
    mutable std::atomic<uint64_t> m_long_searches{0};
};

}  // namespace voxray
