#include "voxray/analysis/compare/overlap.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "voxray/voxelize/voxelize.h"

namespace voxray {

namespace {

// The index box of the grid that covers `b` (world) plus a margin, clamped to the grid.
void index_box(const GridGeometry& g, const Bounds3f& b, int margin, Vec3i& lo, Vec3i& hi) {
    lo = g.dims, hi = Vec3i(-1);
    for (int c = 0; c < 8; ++c) {
        const Vec3d corner(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
        const Vec3d x = g.index_from_world(corner);
        lo = glm::min(lo, Vec3i(glm::floor(x)) - margin);
        hi = glm::max(hi, Vec3i(glm::ceil(x)) + margin);
    }
    lo = glm::clamp(lo, Vec3i(0), g.dims - 1);
    hi = glm::clamp(hi, Vec3i(0), g.dims - 1);
}

}  // namespace

VolumeOverlap volume_overlap(const Volume& volume, double iso, const MeshBvh& mesh, bool material_below) {
    const GridGeometry& g = volume.geometry();
    VolumeOverlap o;
    o.voxel_mm3 = std::abs(glm::determinant(g.world_from_index_linear()));
    Vec3i lo, hi;
    index_box(g, mesh.bounds(), 2, lo, hi);
    const bool any = hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z;
    Volume inside;
    if (any) {
        GridGeometry sub = g;
        sub.dims = hi - lo + 1;
        sub.origin = g.world_from_index(Vec3d(lo));
        VoxelizeOptions vo;
        vo.grid = sub;
        inside = voxelize_mesh(mesh, vo);
    }
    // Counted slab by slab in parallel (a 512^3 scan is 134 M voxels); within a row the mesh's
    // voxels are one contiguous run of the sub-grid, outside the box there are none.
    struct Counts {
        uint64_t both = 0, mesh_only = 0, volume_only = 0;
    };
    const Counts c = visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* d = volume.data<T>();
        return tbb::parallel_reduce(
            tbb::blocked_range<int>(0, g.dims.z), Counts{},
            [&](const tbb::blocked_range<int>& r, Counts n) {
                for (int k = r.begin(); k != r.end(); ++k)
                    for (int j = 0; j < g.dims.y; ++j) {
                        const T* row = d + volume.index(0, j, k);
                        const bool row_in_box = any && j >= lo.y && j <= hi.y && k >= lo.z && k <= hi.z;
                        const uint8_t* in_row = row_in_box ? inside.data<uint8_t>() + inside.index(0, j - lo.y, k - lo.z) : nullptr;
                        for (int i = 0; i < g.dims.x; ++i) {
                            const bool material = material_below ? double(row[i]) < iso : double(row[i]) > iso;
                            const bool in_mesh = in_row && i >= lo.x && i <= hi.x && in_row[i - lo.x] != 0;
                            n.both += material && in_mesh;
                            n.mesh_only += !material && in_mesh;
                            n.volume_only += material && !in_mesh;
                        }
                    }
                return n;
            },
            [](Counts a, const Counts& b) {
                a.both += b.both, a.mesh_only += b.mesh_only, a.volume_only += b.volume_only;
                return a;
            });
    });
    const uint64_t both = c.both, mesh_only = c.mesh_only, volume_only = c.volume_only;
    o.mesh_mm3 = double(both + mesh_only) * o.voxel_mm3;
    o.volume_mm3 = double(both + volume_only) * o.voxel_mm3;
    o.excess_mm3 = double(mesh_only) * o.voxel_mm3;
    o.missing_mm3 = double(volume_only) * o.voxel_mm3;
    const double sum = double(2 * both + mesh_only + volume_only);
    o.dice = sum > 0 ? 2.0 * double(both) / sum : 1.0;
    o.jaccard = (both + mesh_only + volume_only) > 0 ? double(both) / double(both + mesh_only + volume_only) : 1.0;
    return o;
}

}  // namespace voxray
