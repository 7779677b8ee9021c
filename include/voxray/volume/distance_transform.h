// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance transforms of
// sampled functions", 2012): the squared distance to the nearest feature voxel by the lower
// envelope of parabolas, one separable 1-D pass per axis, in world millimetres (per-axis
// spacing; the grid's direction matrix is taken as orthonormal). O(n) per line, exact.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

// Distance (mm) from each voxel centre to the nearest voxel with feature[v] != 0 (0 on the
// feature); +infinity everywhere when there is no feature voxel. x fastest.
std::vector<float> euclidean_distance_transform(const std::vector<uint8_t>& feature, const Vec3i& dims, const Vec3d& spacing);

// The feature transform: for each voxel, the payload of the nearest voxel (Euclidean, in mm)
// whose payload is not kNoFeature -- the same lower envelopes, each 1-D pass carrying the
// winning parabola's payload along (Maurer et al. 2003 by FH's envelope). kNoFeature
// everywhere when there is none. Lines run in parallel. Ties go to either.
constexpr uint32_t kNoFeature = 0xffffffffu;
std::vector<uint32_t> euclidean_feature_transform(std::vector<uint32_t> payload, const Vec3i& dims, const Vec3d& spacing);

// The 1-D pass: d[q] = min_p (f[p] + (w (q - p))^2) over p in [0, n), f = +inf for non-features;
// with `arg`, arg[q] = the minimising p (-1 where every f is +inf).
void distance_transform_1d(const double* f, int n, double w, double* d, int* v, double* z, int* arg = nullptr);

}  // namespace voxray
