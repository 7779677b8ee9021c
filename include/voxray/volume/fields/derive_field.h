// Derived fields (seed 004 §3.1.1, "operators"): new scalar volumes computed from a loaded or
// derived one, on the same grid, held as 32-bit float. A classifier names them in the scene
// ([[field]] with `derive = ...`); scene/build_fields.h computes them when a classifier first
// uses them and field_cache.h keeps them between builds of one process.
//
// gradient_magnitude  |grad f| in value per millimetre: central differences (f(i+1) - f(i-1))
//                     / 2h per axis, one-sided differences (f(i+1) - f(i)) / h on the grid's
//                     faces; exact for a linear f everywhere. The world gradient is A^-T of
//                     the index gradient (A = direction * diag(spacing)).
// laplacian           sum over axes of (f(i+1) - 2 f(i) + f(i-1)) / h^2 in value per mm^2, with
//                     the edge voxel replicated beyond the faces (so a face voxel sees a zero
//                     outward difference); exact for a quadratic f in the interior. Taken along
//                     the grid's axes (for a rotated direction matrix that is still the
//                     Laplacian: it is invariant under rotation).
// gaussian            the manipulation stage's Gaussian (volume_filters.h), sigma in voxels, on
//                     the float values (no rounding back to an integer type).
// median              the manipulation stage's median, radius 1 or 2.
// distance            millimetres from each voxel centre to the nearest voxel whose value lies in
//                     [lo, hi] (a label: lo = hi = its id), by the exact Euclidean distance
//                     transform (distance_transform.h); 0 on the feature, +inf without one.
#pragma once

#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

enum class DeriveOp { gradient_magnitude, laplacian, gaussian, median, distance };

const char* derive_op_name(DeriveOp op);  // the scene's spelling, e.g. "gradient_magnitude"
const std::vector<std::string>& derive_op_names();
bool parse_derive_op(const std::string& name, DeriveOp& out);

struct DeriveParams {
    double sigma = 1.0;             // gaussian, voxels
    int radius = 1;                 // median
    double lo = 0.0, hi = 0.0;      // distance: the feature's value range
};

// The derived field of `source` (any voxel type), f32 on the source's grid (geometry, space and
// name copied, range updated). Parallel over slices; the result does not depend on the thread
// count. Throws voxray::Error for parameters out of range (as the filters do).
Volume derive_field(const Volume& source, DeriveOp op, const DeriveParams& params);

// `source` as f32 on its own grid (values as stored, times nothing): how a [[field]] that is
// loaded from a file is held.
Volume to_float_volume(const Volume& source);

}  // namespace voxray
