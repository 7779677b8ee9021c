// Progressive rendering for the path tracer: whole passes of a few samples per pixel until a
// budget is spent -- a sample count (film.spp), a time, or an estimated noise level -- with the
// image's error estimated from the image itself (docs/path-tracing.md, "Budgets").
//
// The estimate: the passes alternate between two half buffers A and B (even and odd passes).
// For a pixel channel whose halves hold nA and nB samples with means a and b, and samples of
// variance s^2, E[(a - b)^2] = s^2 (1/nA + 1/nB) while the full mean's variance is
// s^2 / (nA + nB); so (a - b)^2 nA nB / (nA + nB)^2 estimates the variance of the pixel's
// mean, unbiased. The image's relative error is the square root of that variance averaged
// over pixels and RGB channels, over the image's mean value: an estimate of the relative RMSE
// of the render against the converged image (tested against a converged reference,
// Progressive.ErrorEstimateMatchesTheTrueRmse).
#pragma once

#include <string>
#include <vector>

#include "voxray/integrator/render.h"

namespace voxray {

// The per-pixel sums behind the estimate: the two halves, their sample counts.
class HalfBuffers {
public:
    HalfBuffers(int width, int height);
    // Adds a pass's film (the mean of its `spp` samples per pixel) to half `half` (0 or 1).
    void add_pass(const Film& pass, int spp, int half);
    int spp() const { return m_n[0] + m_n[1]; }
    // The mean of every sample so far, into film.rgba (the film's AOVs are left alone).
    void resolve(Film& film) const;
    // sqrt(mean over pixels and RGB of the estimated variance of the mean) / mean value;
    // NaN until both halves hold samples, 0 for a black image with no variance.
    double relative_error() const;
    // The estimated variance of one pixel's mean (RGB averaged).
    double pixel_variance(size_t pixel) const;

private:
    std::vector<glm::dvec4> m_sum[2];  // per half: the sum of the samples
    int m_n[2] = {0, 0};
};

// The path tracer's frame loop (render() calls it for mode = "path"): options.budget, with
// max_spp = film.spp; stats.passes, error_estimate and stopped_by filled.
RenderStats render_progressive(const RenderScene& scene, Film& film, const RenderOptions& options);

}  // namespace voxray
