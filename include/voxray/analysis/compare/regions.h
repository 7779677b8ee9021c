// The worst regions of a compare: connected patches of the mesh whose deviation lies beyond the
// tolerance on one side (excess or missing), with their area, centre and extreme deviation --
// what a reviewer looks at first.
#pragma once

#include <cstddef>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct DeviationRegion {
    bool excess = true;          // mesh outside the material (positive); else missing (negative)
    double area_mm2 = 0;
    Vec3d centre{0.0};           // area-weighted centroid of its triangles
    double extreme_mm = 0;       // the signed deviation of largest magnitude at its vertices
    Vec3d extreme_at{0.0};
    size_t triangles = 0;
};

// A triangle is out of tolerance when the mean of its three vertex deviations is beyond
// +-tolerance (triangles with a no-data corner are left out); out-of-tolerance triangles of the
// same side sharing a vertex form one region. Largest area first, at most `max_regions`.
std::vector<DeviationRegion> deviation_regions(const TriangleMesh& mesh, const std::vector<float>& vertex_deviation,
                                               double tolerance_mm, size_t max_regions = 10);

}  // namespace voxray
