// Whole-volume gradient figures that classifiers and tools need.
#pragma once

#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

// The largest gradient magnitude over all voxels, by the scene's gradient estimator (central
// differences by default), in value per millimetre (world units); 0 for a constant volume. The
// seed (003 §4.1) normalises |grad f| by it.
double max_gradient_magnitude(const Volume& volume, const SamplingDesc& sampling = {},
                              const SamplingData* data = nullptr);

}  // namespace voxray
