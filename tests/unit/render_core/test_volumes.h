// Volumes built by the tests themselves from closed-form fields, so the truth they are
// checked against does not come from the code under test.
#pragma once

#include <cmath>
#include <functional>

#include "voxray/volume/volume.h"

namespace voxray::test_fields {

// Samples f(world) on an n^3 grid of the given spacing, centred on the origin.
inline Volume sample_field(int n, double spacing, VoxelType type, const std::function<double(const Vec3d&)>& f) {
    GridGeometry g;
    g.dims = Vec3i(n);
    g.spacing = Vec3d(spacing);
    g.origin = Vec3d(-0.5 * (n - 1) * spacing);
    Volume v(g, type);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) v.set_value(i, j, k, f(g.world_from_index(Vec3d(i, j, k))));
    v.update_range();
    return v;
}

// A solid sphere of radius r with a linear partial-volume edge of width w: 100 inside, 0
// outside, 50 exactly on the sphere.
inline Volume sphere_volume(int n, double spacing, double r, double w, VoxelType type = VoxelType::f32) {
    return sample_field(n, spacing, type, [=](const Vec3d& p) {
        const double d = glm::length(p) - r;
        return 100.0 * std::clamp(0.5 - d / w, 0.0, 1.0);
    });
}

}  // namespace voxray::test_fields
