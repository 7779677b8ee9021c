// The feature-guided denoiser of [[post]] filter = "denoise" (docs/denoising.md): the
// edge-avoiding a-trous wavelet filter of Dammertz et al. 2010 ("Edge-avoiding a-trous wavelet
// transform for fast global illumination filtering"), with the variance-guided luminance
// weight of SVGF (Schied et al. 2017, §4.3-4.4) in place of Dammertz's fixed colour sigma.
//
// Each of `iterations` passes convolves with the 5x5 B3-spline kernel h = (1, 4, 6, 4, 1) / 16
// (outer product) dilated by 2^i, each tap weighted by
//   w(p, q) = h(q) exp(-|l_p - l_q| / (sigma_l sqrt(G(Var l)_p) + eps)
//                     - |n_p - n_q|^2 / sigma_n^2 - |a_p - a_q|^2 / sigma_a^2)
// with l the Rec. 709 luminance of the (demodulated) colour, G a 3x3 Gaussian of its variance,
// n and a the normal and albedo features; weights are normalised, and the variance is carried
// through each pass as Var_out = sum w^2 Var / (sum w)^2 (SVGF eq. 3). Taps outside the image
// are left out. With `demodulate`, the filter runs on colour / albedo (the lighting, smoother
// than the picture) and multiplies the albedo back, per channel, where the albedo is above 0.01.
//
// The variance: per channel, of each pixel's mean (the path tracer's variance AOV); the
// luminance's is taken as (sum_c w_c sigma_c)^2, exact for fully correlated channels (one path
// gives all three) and otherwise an upper bound. Where it is NaN (a render of one pass has no
// estimate) or absent, it is estimated from the pixel's 5x5 neighbourhood: the luminance's
// variance over the neighbours of like normal and albedo (SVGF §4.2 does this for short
// histories).
#pragma once

#include <vector>

#include "voxray/core/math.h"
#include "voxray/post/denoise_params.h"

namespace voxray {

struct DenoiseInput {
    int width = 0, height = 0;
    std::vector<Vec3f> colour;    // scene-linear RGB, straight (not premultiplied)
    std::vector<Vec3f> albedo;    // the features, one per pixel
    std::vector<Vec3f> normal;
    std::vector<Vec3f> variance;  // per channel, of the pixel's mean; empty or NaN: estimated
};

// The denoised colour, one per pixel; runs on TBB's threads over rows.
std::vector<Vec3f> denoise_atrous(const DenoiseInput& in, const DenoiseParams& params);

}  // namespace voxray
