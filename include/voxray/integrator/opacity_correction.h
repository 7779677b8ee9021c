// Opacity correction for the step size: a classifier's alpha is the opacity of a reference length
// l of material (the volume's opacity_unit_distance, one voxel by default), and a step of dt
// sees 1 - (1 - alpha)^(dt / l), so that the image does not brighten or darken when the step --
// or, with l given in mm, the scan's resolution -- changes (Engel et al., Real-Time Volume
// Graphics, §1.4.3). `ratio` is dt / l.
#pragma once

#include <cmath>

namespace voxray {

inline float correct_opacity(float alpha, float ratio) {
    if (alpha >= 1.f) return 1.f;
    if (ratio == 1.f) return alpha;
    if (ratio == 0.5f) return 1.f - std::sqrt(1.f - alpha);  // the default step, 3x cheaper
    return 1.f - std::exp2(std::log2(1.f - alpha) * ratio);
}

}  // namespace voxray
