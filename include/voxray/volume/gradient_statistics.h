// Whole-volume gradient figures that classifiers and tools need.
#pragma once

#include "voxray/volume/volume.h"

namespace voxray {

// The largest central-difference gradient magnitude over all voxels, in value per millimetre
// (world units); 0 for a constant volume. The seed (003 §4.1) normalises |grad f| by it.
double max_gradient_magnitude(const Volume& volume);

}  // namespace voxray
