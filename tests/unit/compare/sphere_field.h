// The closed-form volume the compare tests measure against: a sphere's signed distance sampled on
// a 56^3 grid of 0.5 mm voxels (f32), off the lattice so no vertex lands on a sample.
#pragma once

#include "voxray/volume/volume.h"

namespace voxray::test {

// sign x (|x - centre| - radius): sign -1 is positive inside (a CT-like density, material above
// the iso value 0), +1 negative inside (a signed distance, material below).
inline Volume sphere_signed_distance(const Vec3d& centre, double radius, float sign) {
    GridGeometry g;
    g.dims = Vec3i(56);
    g.spacing = Vec3d(0.5);
    g.origin = Vec3d(-13.75);
    Volume v(g, VoxelType::f32);
    float* d = v.data<float>();
    for (int k = 0; k < 56; ++k)
        for (int j = 0; j < 56; ++j)
            for (int i = 0; i < 56; ++i)
                d[v.index(i, j, k)] = sign * float(glm::length(g.world_from_index(Vec3d(i, j, k)) - centre) - radius);
    v.update_range();
    return v;
}

}  // namespace voxray::test
