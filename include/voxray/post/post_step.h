// One post-render enhancement step (seed 002 §3), or the path tracer's feature-guided denoiser
// (docs/denoising.md), as a scene's [[post]] table or `voxray post` describes it;
// post/apply_post.h runs a list of them on a film. Kept free of TOML and OIIO so
// that SceneDesc can hold steps without the filter code.
#pragma once

#include "voxray/core/error.h"
#include "voxray/post/denoise_params.h"

namespace voxray {

struct PostStep {
    enum class Kind { brightness_contrast, smooth, sharpen, edges, emboss, median, denoise };
    // display: the filter sees sRGB-encoded values (the seed filters the displayed picture, and
    // eq. (1)'s 0.5 pivot and [0,1] clamp are display code values); linear: the film's own
    // scene-linear values.
    enum class Space { display, linear };
    enum class SmoothKernel { box, binomial };  // "gaussian" in the scene file means binomial
    enum class EdgeMethod { sobel, laplacian };
    // Where the light comes from in the picture (x right, y down): "nw" is the top-left light
    // of the classic 3x3 emboss kernel.
    enum class Direction { n, ne, e, se, s, sw, w, nw };

    Kind kind = Kind::smooth;
    Space space = Space::display;
    int size = 3;  // 3, 5 or 7: the filter window is size x size (all but brightness_contrast)
    double brightness = 0.0, contrast = 1.0;            // brightness_contrast, eq. (1)
    SmoothKernel smooth = SmoothKernel::box;            // smooth
    double amount = 1.0;                                // sharpen: out = p + amount (p - blur(p))
    EdgeMethod edges = EdgeMethod::sobel;               // edges
    Direction direction = Direction::nw;                // emboss
    DenoiseParams denoise;                              // denoise (always in linear space)
    SourceLoc loc;  // the [[post]] table, for messages
};

const char* post_kind_name(PostStep::Kind kind);

}  // namespace voxray
