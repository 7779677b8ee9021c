// Where `voxray thickness` measures: points on a closed surface with their outward normals.
//   face points   area-uniform over the surface: a triangle gets floor(area * per_mm2 + u) points
//                 (u uniform in [0, 1) per triangle), so the expected count is exactly
//                 area * per_mm2 for every triangle however small, and each point stands for the
//                 same area, 1 / per_mm2. (compare's sample_surface rounds the count, which leaves
//                 triangles under half a point's area unsampled: fine for distances, biased for a
//                 distribution over an iso-surface of small and large triangles.) The statistics
//                 (histogram, mean, percentiles, thin fraction) are over these points only;
//   vertices      every used vertex, with the angle-weighted pseudo-normal of its triangles: for
//                 the per-vertex PLY and the renders, and with the face points for the minimum.
//                 A mesh's sharp vertex (triangles more than 30 degrees apart) is measured once per
//                 group of its triangles instead, along that group's normal just inside it; its
//                 value is the smallest of them (the apex of a wedge is thin, a box's corner is
//                 as thick as its walls).
// On a CT's iso-surface every point is first moved onto the reconstructed field (Newton steps,
// IsoField::project) and takes the field's normal (-gradient), so both methods start on the
// sub-voxel surface; points outside the grid (the caps that close the surface at the grid's
// boundary) are left out.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

class IsoField;

struct ThicknessPoint {
    Vec3d point{0.0};
    Vec3d normal{0.0, 0.0, 1.0};  // outward, unit
    double weight_mm2 = 0;        // face points: 1 / per_mm2; vertices: 0 (not in the statistics)
    uint32_t triangle = 0;        // a face point's triangle; for a vertex, one of its triangles
    int64_t vertex = -1;          // the vertex index, or -1 for a face point
};

// Vertex points first (in index order, one or more per vertex; unused vertices and, with a
// field, those outside the grid left out), then the face points. Deterministic in `seed` whatever the thread count.
std::vector<ThicknessPoint> thickness_points(const TriangleMesh& mesh, double per_mm2, uint64_t seed,
                                             const IsoField* field = nullptr);

// The angle-weighted pseudo-normal of every vertex (Baerentzen & Aanaes 2005), unit; zero for
// unused vertices.
std::vector<Vec3d> vertex_normals(const TriangleMesh& mesh);

double surface_area(const TriangleMesh& mesh);

}  // namespace voxray
