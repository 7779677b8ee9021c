// Where a volume's samples lie in the world. This is the one place that maps index <-> world;
// every reader fills it in and every sampler uses it (DESIGN "Coordinates and units").
//
// Sample (i,j,k) lies at  world = origin + direction * diag(spacing) * (i,j,k)
// -- the convention of NRRD "space origin", MetaImage "Offset", NIfTI sform/qform and ITK: the
// origin is the centre of the first voxel, not its corner. Units are millimetres.
#pragma once

#include <cstdint>

#include "voxray/core/math.h"

namespace voxray {

struct GridGeometry {
    Vec3i dims{0};           // samples along i, j, k (x fastest in memory)
    Vec3d spacing{1.0};      // mm between sample centres along each index axis (> 0)
    Vec3d origin{0.0};       // world position of sample (0,0,0), mm
    Mat3d direction{1.0};    // columns: unit world directions of the i, j, k axes

    uint64_t voxel_count() const { return uint64_t(dims.x) * uint64_t(dims.y) * uint64_t(dims.z); }

    // world = origin + direction * (spacing * ijk)
    Vec3d world_from_index(const Vec3d& ijk) const { return origin + direction * (spacing * ijk); }
    // Inverse of world_from_index (the direction matrix need not be orthonormal).
    Vec3d index_from_world(const Vec3d& world) const {
        return (glm::inverse(direction) * (world - origin)) / spacing;
    }
    // Linear part of world_from_index, for directions and gradients.
    Mat3d world_from_index_linear() const {
        return direction * Mat3d(Vec3d(spacing.x, 0, 0), Vec3d(0, spacing.y, 0), Vec3d(0, 0, spacing.z));
    }

    // World-space box around the sample centres, i.e. the region where reconstruction is
    // defined (index range [0, dims-1] on every axis).
    Bounds3f world_bounds() const;
    // The smallest spacing: the natural unit for a step size given "in voxels".
    double min_spacing() const { return std::min({spacing.x, spacing.y, spacing.z}); }
};

}  // namespace voxray
