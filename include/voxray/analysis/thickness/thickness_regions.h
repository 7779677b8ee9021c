// The thin regions of a thickness analysis: connected patches of the surface thinner than the
// minimum wall, with their area, their minimum thickness and where it is -- what a designer
// looks at first.
#pragma once

#include <cstddef>
#include <vector>

#include "voxray/analysis/thickness/thickness_points.h"
#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct ThinRegion {
    double area_mm2 = 0;      // the area of its thin face points (each stands for 1 / per_mm2)
    Vec3d centre{0.0};        // their area-weighted centroid (the minimum's place if none)
    double min_mm = 0;        // the smallest thickness among its points (face points and vertices)
    Vec3d min_at{0.0};
    size_t triangles = 0;     // thin triangles in it
    size_t points = 0;        // thin points in it
};

// A triangle is thin when any of its points (its face points, its corners) is thinner than
// min_wall_mm; thin triangles sharing a vertex form one region. Largest area first (then the
// smallest minimum), at most max_regions; *total (if given) receives the count before the cut.
// NaN values (no data) are never thin.
std::vector<ThinRegion> thin_regions(const TriangleMesh& mesh, const std::vector<ThicknessPoint>& points,
                                     const std::vector<double>& thickness, double min_wall_mm, size_t max_regions = 20,
                                     size_t* total = nullptr);

}  // namespace voxray
