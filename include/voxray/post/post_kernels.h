// The zero-sum kernels of the post filters, built by hand because ImageBufAlgo::make_kernel has
// them only at 3x3 (its "laplacian") or not at all (Sobel, emboss). Smoothing uses make_kernel's
// "box" and "binomial" directly (src/post/apply_post.cpp).
//
// Layout: weight(i, j) = w[(j + r) * size + (i + r)], r = size / 2, multiplies p(x + i, y + j)
// with y down the picture; this is eq. (2) of seed 002 as written (a correlation; ImageBufAlgo
// ::convolve also applies the kernel unflipped).
//
// Scale. Eq. (2) divides by the sum of the weights; these kernels sum to 0, where it is
// undefined. They are divided instead by the sum of their positive weights, so that on an image
// in [0,1] each response lies in [-1,1] at every size (a unit step across a Sobel window gives
// exactly 1), and 3x3, 5x5 and 7x7 results are comparable.
#pragma once

#include <vector>

#include "voxray/post/post_step.h"

namespace voxray::post {

struct Kernel {
    int size = 3;
    std::vector<float> w;  // size * size, scaled as above
    float at(int i, int j) const { return w[size_t((j + size / 2) * size + (i + size / 2))]; }
};

// Row n-1 of Pascal's triangle: 3 -> 1 2 1, 5 -> 1 4 6 4 1, 7 -> 1 6 15 20 15 6 1.
std::vector<float> binomial_row(int n);

// Sobel's derivative in x (positive to the right), extended to 5x5 and 7x7 as OpenCV's
// getDerivKernels does: smoothing by binomial_row(n) across, derivative binomial_row(n-2)
// convolved with (-1, 0, 1) along. 3x3: [-1 0 1; -2 0 2; -1 0 1] / 4. The y kernel is its
// transpose (positive downwards).
Kernel sobel_x(int size);
Kernel sobel_y(int size);

// The 4-neighbour Laplacian [0 1 0; 1 -4 1; 0 1 0] (ImageBufAlgo's) convolved with the binomial
// smoothing of size-2, i.e. the Laplacian of a binomially smoothed image (a discrete LoG);
// at 3x3 it is the plain 4-neighbour kernel.
Kernel laplacian(int size);

// Emboss with the light from `from`: weight sign(-(i lx + j ly)) for the direction (lx, ly)
// towards the light, so surfaces facing it come out bright. 3x3 "nw" is the classic
// [-1 -1 0; -1 0 1; 0 1 1].
Kernel emboss(int size, PostStep::Direction from);

}  // namespace voxray::post
