// Points on a triangle mesh (Metro-style): face points spread uniformly over the area at a chosen
// density, which carry all of it, plus every vertex with weight zero. Distribution statistics
// (mean, RMS, percentiles, within-tolerance fraction, histograms) weigh the face points only:
// vertices are no uniform sample of a surface -- on a tessellation of a smooth one they are the
// very points that lie on it (a chord's ends), and giving them area pulls every statistic
// towards zero (issue 15: half the weight at one face point per triangle). The vertices serve
// the extremes (min, max, Hausdorff) and the per-vertex deviation map. Each triangle gets at
// least one face point and its area is shared equally between them, so the weights sum to the
// mesh's area and are an unbiased (stratified) estimate of any area integral at any density.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct SurfaceSample {
    Vec3d point{0.0};
    double weight_mm2 = 0;     // the area this point stands for (0 for a vertex)
    uint32_t triangle = 0;     // a face point's triangle; for a vertex, one of its triangles
    int64_t vertex = -1;       // the vertex index, or -1 for a face point
};

// `per_mm2`: face points per mm^2; a triangle gets max(1, round(area * per_mm2)) points at
// uniformly random positions (deterministic in `seed`). Degenerate (zero-area) triangles add
// nothing; vertices used only by them are left out, as are unused vertices.
std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, double per_mm2, uint64_t seed = 1);

}  // namespace voxray
