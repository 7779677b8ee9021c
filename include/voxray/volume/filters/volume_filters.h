// The manipulation stage (seed 003 §3.2): 3-D filters applied to a volume once, after loading
// and before anything is derived from it (range, gradients, macrocells).
//
// median    radius 1 or 2: the median of the 3^3 or 5^3 neighbourhood. It removes speckle and
//           the staircase of thresholded data while keeping edges where they are. Output values
//           are input values, so the type needs no rounding. NaN voxels (f32) are left out of the
//           neighbourhood; a voxel whose whole neighbourhood is NaN stays NaN.
// gaussian  sigma in voxels (index units, not mm): separable, taps |k| <= 3 sigma, weights
//           normalised to sum 1. NaN spreads to every voxel whose kernel reaches it.
// Both replicate the edge voxels beyond the border (clamp-to-edge), so a constant volume is
// unchanged. The result keeps the native type: integer types are rounded to nearest and
// clamped to the type's range. Filters run TBB-parallel over slices; every output voxel is
// computed by one fixed sequence of operations, so the result does not depend on the thread
// count.
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/toml_reader.h"
#include "voxray/volume/filters/filter_desc.h"
#include "voxray/volume/volume.h"

namespace voxray {

// Applies the filters in order and returns the filtered volume (geometry, name and metadata
// copied; range updated). Throws voxray::Error for a radius other than 1 or 2 or a sigma out of
// range. No filters: a copy.
Volume apply_filters(const Volume& volume, const std::vector<FilterDesc>& filters);

// The single filters, for tests and tools.
Volume median_filter(const Volume& volume, int radius);
Volume gaussian_filter(const Volume& volume, double sigma);
// The 1-D Gaussian weights for taps -R..R, R = floor(3 sigma) (at least 1), summing to 1.
std::vector<double> gaussian_weights(double sigma);

// The [[volume]] keys parse_filters reads: {"filters"}.
const std::vector<std::string>& filter_keys();
// filters = [{type = "median", radius = 1}, {type = "gaussian", sigma = 1.5}]; absent: none.
std::vector<FilterDesc> parse_filters(scene::TableReader& volume_table);

}  // namespace voxray
