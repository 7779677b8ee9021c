// Post-render enhancement (seed 002 §3): brightness/contrast and 3x3/5x5/7x7 spatial filters run
// on the rendered film, in the order the scene lists them. docs/scene-format.md ([[post]]) gives
// every key; here is what each step does to the numbers.
//
//  * Colour only. Each step filters straight (un-premultiplied) RGB, c / alpha, and multiplies
//    the result by the unchanged alpha again; alpha is never filtered, so coverage and the
//    silhouette stay as rendered and a fully transparent pixel stays transparent black. On an
//    opaque film (the default) this is filtering the colour as it is.
//  * Space. "display" (the default) encodes with the sRGB transfer curve, filters, and decodes
//    back, so the film stays scene-linear; the curve is applied per channel to the film's
//    working-space values, extended past 1 and mirrored below 0 so it is exactly invertible (an
//    OCIO view is not: it may tone-map). "linear" filters the film's values as they are.
//  * Borders: clamp (the edge pixel repeats), ImageBufAlgo's WrapClamp, for every filter.
//  * Eq. (2) scale: smoothing kernels are divided by the sum of their weights (ImageBufAlgo
//    ::make_kernel normalises them so); zero-sum kernels by the sum of their positive weights
//    (post/post_kernels.h).
//
// The AOVs (depth, normals, object ids, the denoiser's features) are data and never filtered.
//
// The denoise step (post/denoise_atrous.h, docs/denoising.md) filters linear straight colour
// guided by the film's albedo, normal and variance AOVs; a film without the albedo and normal
// is an error naming where they come from.
#pragma once

#include <vector>

#include "voxray/film/film.h"
#include "voxray/post/post_step.h"

namespace voxray {

void apply_post(const std::vector<PostStep>& steps, Film& film);

// The first denoise step, or null: a render it runs on needs the path tracer's features.
const PostStep* find_denoise(const std::vector<PostStep>& steps);

// The sRGB transfer curve (IEC 61966-2-1) and its inverse, mirrored below 0.
float srgb_encode(float linear);
float srgb_decode(float encoded);

}  // namespace voxray
