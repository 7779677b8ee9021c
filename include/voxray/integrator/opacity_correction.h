// Opacity correction for the step size: a classifier's alpha is the opacity of one voxel length
// of material (the reference step), and a step of s voxels sees 1 - (1 - alpha)^s, so that the
// image does not brighten or darken when the step changes (Engel et al., Real-Time Volume
// Graphics, §1.4.3).
#pragma once

#include <cmath>

namespace voxray {

inline float correct_opacity(float alpha, float step_voxels) {
    if (alpha >= 1.f) return 1.f;
    if (step_voxels == 1.f) return alpha;
    if (step_voxels == 0.5f) return 1.f - std::sqrt(1.f - alpha);  // the default step, 3x cheaper
    return 1.f - std::exp2(std::log2(1.f - alpha) * step_voxels);
}

}  // namespace voxray
