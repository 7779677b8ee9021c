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

// The per-pixel sums behind the estimate: the two halves and each pixel's sample counts in
// them (adaptive passes give pixels different counts); beside them, when the passes carry the
// denoiser's albedo and normal features (film.h AovSet), their sums over all passes.
class HalfBuffers {
public:
    HalfBuffers(int width, int height);
    // Adds a pass's film (the mean of `spp` samples in each pixel) to half `half` (0 or 1);
    // with `active`, only the pixels it marks took the pass. Returns image_mean() and
    // relative_error() after it, from the same sweep.
    struct Estimate {
        double image_mean = 0.0, relative_error = 0.0;
    };
    Estimate add_pass(const Film& pass, int spp, int half, const std::vector<uint8_t>* active = nullptr);
    // Per pixel, as of the last add_pass: its mean (RGB averaged) and pixel_variance.
    const std::vector<glm::dvec2>& last_pixel_stats() const { return m_stats; }
    int samples(size_t pixel) const { return m_n[0][pixel] + m_n[1][pixel]; }
    size_t pixels() const { return m_n[0].size(); }
    // The mean of every sample so far, into film.rgba, and where the film has them the mean
    // albedo and normal features over all passes and the variance AOV (pixel_variance_rgb);
    // the other AOVs are left alone.
    void resolve(Film& film) const;
    // sqrt(mean over pixels and RGB of the estimated variance of the mean) / mean value;
    // NaN until every pixel has samples in both halves, 0 for a black image with no variance.
    double relative_error() const { return relative_error(image_mean()); }
    double relative_error(double image_mean) const;  // with the image mean already at hand
    // The estimated variance of one pixel's mean per RGB channel; NaN with a half empty.
    glm::dvec3 pixel_variance_rgb(size_t pixel) const;
    // The same, RGB averaged.
    double pixel_variance(size_t pixel) const;
    glm::dvec3 pixel_mean(size_t pixel) const;
    double image_mean() const;  // of the pixel means, RGB averaged
    // The sums and counts themselves, for saving and restoring a render (resume_file.h).
    std::vector<glm::dvec4>& sums(int half) { return m_sum[half & 1]; }
    std::vector<int>& counts(int half) { return m_n[half & 1]; }
    const std::vector<glm::dvec4>& sums(int half) const { return m_sum[half & 1]; }
    const std::vector<int>& counts(int half) const { return m_n[half & 1]; }
    // The denoiser features' sums (0: albedo, 1: normal); empty unless the passes had them.
    std::vector<glm::dvec3>& feature_sums(int which) { return which ? m_normal : m_albedo; }
    const std::vector<glm::dvec3>& feature_sums(int which) const { return which ? m_normal : m_albedo; }

private:
    double relative_error_of(double variance_sum, double image_mean) const;

    std::vector<glm::dvec4> m_sum[2];  // per half: the sum of the samples
    std::vector<int> m_n[2];           // per half: each pixel's sample count
    std::vector<glm::dvec3> m_albedo, m_normal;  // sums of the features (empty unless passes have them)
    std::vector<glm::dvec2> m_stats;             // add_pass's per-pixel mean and variance
};

// Everything a progressive render is after its last whole pass: enough to continue it so that
// the result equals, bit for bit, one run to the same samples (the random numbers are keyed by
// pixel and sample index, and the sums are kept in double). integrator/progressive/
// resume_file.h writes it into the render's EXR and reads it back.
// Spectral paths: entry n corrects a pixel of n samples at resolve (progressive/
// spectral_passes.h); white_sum, the white of the samples it covers, lets the table grow by
// one entry per sample (summing again from sample 0 would be quadratic in a long render).
struct WhiteBalanceTable {
    std::vector<glm::dmat3> per_count;  // [0] the identity once built
    glm::dvec3 white_sum{0.0};          // XYZ white summed over samples [0, size() - 1)

    bool empty() const { return per_count.empty(); }
    size_t size() const { return per_count.size(); }
    const glm::dmat3& operator[](size_t n) const { return per_count[n]; }
    void clear() { *this = WhiteBalanceTable{}; }
};

struct ProgressiveState {
    int width = 0, height = 0;
    int pass_spp = 0;            // samples per pass, fixed for the render's life
    int passes = 0;              // whole passes done (0: a fresh render)
    double seconds = 0.0;        // the time they took, summed over runs (a --time budget counts it)
    bool adaptive = false;
    double noise_target = 0.0;   // adaptive: the target the active pixels were decided with
    HalfBuffers halves{0, 0};
    std::vector<uint8_t> active;  // adaptive: the pixels still taking samples
    std::vector<int> next_sample; // adaptive: each pixel's next sample index
    std::vector<uint32_t> aovs;   // the first pass's AOVs (Film::pack_aovs)
    int spp = 0;                 // samples so far of every pixel never stopped (a last pass can be short)
    // Spectral paths: the per-sample-count white balance; empty for RGB. Rebuilt from the
    // scene, not saved.
    WhiteBalanceTable white_balance;
};

// The film of a state: the mean of its samples and the first pass's AOVs.
void resolve_state(const ProgressiveState& state, Film& film);

// The path tracer's frame loop (render() calls it for mode = "path"): options.budget, with
// max_spp = film.spp; stats.passes, error_estimate and stopped_by filled. With
// options.progressive_state, it continues from that state (if it has passes) and leaves the
// state of its last whole pass there; options.checkpoint is called with it after a whole pass
// once options.checkpoint_seconds have passed since the last call.
RenderStats render_progressive(const RenderScene& scene, Film& film, const RenderOptions& options);

}  // namespace voxray
