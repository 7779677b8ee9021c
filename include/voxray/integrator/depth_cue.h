// Depth cueing (seed 003 §4.6): a uniform fog between the eye and the scene. A sample at
// distance t (world mm along the ray from the camera) keeps the fraction w(t) of its colour and
// takes 1 - w(t) of the background, so far structures fade into the background:
//   exponential: w = exp(-density * max(0, t - start))
//   linear:      w = clamp((end - t) / (end - start), 0, 1)
// Applied per sample, before compositing (DVR) or at the hit (isosurface); the sample's opacity
// is unchanged.
#pragma once

#include <algorithm>
#include <cmath>

#include "voxray/core/math.h"
#include "voxray/integrator/render_desc.h"

namespace voxray {

inline float depth_cue_weight(const DepthCueDesc& cue, float t) {
    switch (cue.mode) {
        case DepthCueMode::none: return 1.f;
        case DepthCueMode::exponential: return std::exp(-cue.density * std::max(0.f, t - cue.start));
        case DepthCueMode::linear: return std::clamp((cue.end - t) / (cue.end - cue.start), 0.f, 1.f);
    }
    return 1.f;
}

inline Vec3f apply_depth_cue(const DepthCueDesc& cue, const Vec3f& background, const Vec3f& c, float t) {
    const float w = depth_cue_weight(cue, t);
    return w * c + (1.f - w) * background;
}

}  // namespace voxray
