// Points on a triangle mesh that stand for its area (Metro-style): every vertex, plus points
// spread uniformly over the faces at a chosen density. Each point carries the area it stands for,
// so statistics over the points are area-weighted: a triangle's area is shared equally between
// its face points and its three corners (a third of one share each), so the weights sum to the
// mesh's area whatever the density.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct SurfaceSample {
    Vec3d point{0.0};
    double weight_mm2 = 0;     // the area this point stands for
    uint32_t triangle = 0;     // a face point's triangle; for a vertex, one of its triangles
    int64_t vertex = -1;       // the vertex index, or -1 for a face point
};

// `per_mm2`: face points per mm^2 (0: vertices only); a triangle gets round(area * per_mm2)
// points at uniformly random positions (deterministic in `seed`). Degenerate (zero-area)
// triangles add nothing; their corners still appear as vertices with the weight of their other
// triangles (unused vertices are left out).
std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double per_mm2, uint64_t seed = 1);

}  // namespace voxray
