// Cubic B-spline interpolation coefficients (M. Unser, "Splines: a perfect fit for signal and
// image processing", IEEE SPM 1999; P. Thevenaz et al., "Interpolation revisited", IEEE TMI
// 2000): the recursive causal/anticausal filter with pole sqrt(3) - 2, run along each axis,
// with mirror (whole-sample symmetric) boundaries. Reconstructing the coefficients with the
// cubic B-spline kernel interpolates the voxels.
#pragma once

#include <vector>

#include "voxray/volume/volume.h"

namespace voxray {

// In place on one line of n samples spaced `stride` apart.
void bspline_prefilter_line(float* line, int n, ptrdiff_t stride);
// The coefficients of the whole volume, as f32 in voxel order.
std::vector<float> bspline_coefficients(const Volume& volume);

}  // namespace voxray
