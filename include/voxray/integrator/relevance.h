// Relevance-driven adaptive opacity (seed 000 §III-V): a relevance function δ says how much a
// sample matters; a first pass sums δ along each pixel's ray (the relevance map, optionally
// blurred with a Gaussian or computed at a lower resolution and upsampled bilinearly); the
// second pass gives every sample of that pixel the opacity T₀·δ(i) with T₀ = min(1/n, T_max)
// (adaptive DVR) or averages the relevant colours, C = Σ c δ / n (adaptive additive).
// docs/seed-readings.md (## Relevance-adaptive opacity) gives the reading of the garbled
// derivation; docs/scene-format.md (### adaptive modes) the keys.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

// The seed's relevance functions (§IV), a closed set dispatched by tag (relevance_tag below).
enum class RelevanceFunction {
    binary,              // 1 where the volume's opacity classification gives alpha > 0 (§VIII)
    gradient,            // ||grad s||, normalised by the largest voxel gradient to [0, 1]
    gradient_threshold,  // 1 if ||grad s|| > t (normalised), else 0
    laplacian,           // |Laplacian s|, normalised by the largest voxel |Laplacian| to [0, 1]
    boundary,            // 1 if ||grad s|| > t1 and |Laplacian s| < t2 (both normalised), else 0
};

enum class RelevanceFilter { none, gaussian };

struct RelevanceDesc {
    RelevanceFunction function = RelevanceFunction::binary;
    float t_max = 0.12f;                 // upper bound of T₀ (the seed finds 0.1-0.2 works)
    float gradient_threshold = 0.1f;     // t (gradient_threshold) and t1 (boundary), normalised
    float laplacian_threshold = 0.05f;   // t2 (boundary), normalised
    RelevanceFilter filter = RelevanceFilter::none;
    float sigma = 1.f;                   // Gaussian standard deviation in full-resolution pixels
    int downsample = 1;                  // the map at 1/downsample of the film, upsampled bilinearly
    float depth_colouring = 0.f;         // colour scaled by 1 - depth_colouring * (normalised depth)
};

// T₀ for a pixel whose relevance sum is n: 1/n maximises the visible opacity T₀(1-T₀)^(n-1) of
// the furthest contribution (seed eq. 4-7), bounded by T_max (§V). n <= 0 (no relevance on the
// map): the bound alone.
inline float adaptive_t0(double n, float t_max) {
    if (!(n > 0.0)) return t_max;
    return float(std::min(1.0 / n, double(t_max)));
}

// What a relevance function reads at a sample, already normalised to [0, 1] where it applies.
struct RelevanceInputs {
    float opacity = 0.f;    // the volume classification's alpha (binary)
    float gradient = 0.f;   // ||grad s|| * gradient normalisation
    float laplacian = 0.f;  // |Laplacian s| * Laplacian normalisation
};

template <RelevanceFunction F>
using RelevanceTag = std::integral_constant<RelevanceFunction, F>;

// Which inputs a function needs, so the marcher computes no more than that.
constexpr bool relevance_needs_gradient(RelevanceFunction f) {
    return f == RelevanceFunction::gradient || f == RelevanceFunction::gradient_threshold || f == RelevanceFunction::boundary;
}
constexpr bool relevance_needs_laplacian(RelevanceFunction f) {
    return f == RelevanceFunction::laplacian || f == RelevanceFunction::boundary;
}

template <RelevanceFunction F>
inline float relevance(RelevanceTag<F>, const RelevanceDesc& d, const RelevanceInputs& in) {
    if constexpr (F == RelevanceFunction::binary) return in.opacity > 0.f ? 1.f : 0.f;
    else if constexpr (F == RelevanceFunction::gradient) return in.gradient;
    else if constexpr (F == RelevanceFunction::gradient_threshold) return in.gradient > d.gradient_threshold ? 1.f : 0.f;
    else if constexpr (F == RelevanceFunction::laplacian) return in.laplacian;
    else return in.gradient > d.gradient_threshold && in.laplacian < d.laplacian_threshold ? 1.f : 0.f;
}

// Calls fn(RelevanceTag<F>{}) for the runtime choice: the one switch, paid per integrator.
template <class Fn>
decltype(auto) visit_relevance(RelevanceFunction f, Fn&& fn) {
    switch (f) {
    case RelevanceFunction::gradient: return fn(RelevanceTag<RelevanceFunction::gradient>{});
    case RelevanceFunction::gradient_threshold: return fn(RelevanceTag<RelevanceFunction::gradient_threshold>{});
    case RelevanceFunction::laplacian: return fn(RelevanceTag<RelevanceFunction::laplacian>{});
    case RelevanceFunction::boundary: return fn(RelevanceTag<RelevanceFunction::boundary>{});
    default: return fn(RelevanceTag<RelevanceFunction::binary>{});
    }
}

const char* name_of(RelevanceFunction f);

// The Laplacian of the reconstruction at index point p: the sum over the axes of the central
// second difference with a one-voxel step, divided by spacing² (world units: value per mm²).
// Exact for a quadratic field under trilinear reconstruction away from the faces (p ± 1 voxel
// clamps to the grid there).
template <class S>
inline float laplacian_at(const S& sampler, const Vec3f& p, const Vec3f& inv_spacing2) {
    // This was once spelled out per axis after a loop over the axes "gave 6 instead of 4.5 at
    // -O3 -march=native". Re-examined (stop 26): the loop gives 4.5 under GCC 12.2 at -O0 to
    // -Ofast, -march=native (znver3, AVX-512), haswell, skylake-avx512 and x86-64-v4, and clean
    // under ASan + UBSan at -O3 -march=native; the uncommitted loop is gone, and 6 is exactly
    // the x term weighted 1 instead of 1/4 -- a slip in that source, not the compiler.
    // RelevanceFunctions.LaplacianWeighsEachAxisByItsOwnSpacing tells every axis and weight apart.
    const float c = 2.f * sampler.value(p);
    float sum = 0.f;
    for (int a = 0; a < 3; ++a) {
        Vec3f e(0.f);
        e[a] = 1.f;
        sum += (sampler.value(p + e) - c + sampler.value(p - e)) * inv_spacing2[a];
    }
    return sum;
}

// A per-pixel map of relevance sums (row-major, y down like the film).
struct RelevanceMap {
    int width = 0, height = 0;
    std::vector<float> sums;

    float at(int x, int y) const {
        return sums[size_t(std::clamp(y, 0, height - 1)) * size_t(width) + size_t(std::clamp(x, 0, width - 1))];
    }
    // Bilinear at continuous map raster (x, y) (pixel centres at i + 0.5), clamped at the edges:
    // the "stretch" of a lower-resolution map (seed §V).
    float bilinear(float x, float y) const;
};

// The normalised 1-D Gaussian taps for sigma (radius ceil(3 sigma), at least 1).
std::vector<float> gaussian_taps(float sigma);

// The separable Gaussian blur of a map with clamp-to-edge borders (seed §V: filtering the map
// removes the edge-like discontinuities where few samples are relevant).
RelevanceMap gaussian_blur(const RelevanceMap& map, float sigma);

struct RenderScene;
class Camera;
// Pass 1 exactly as the adaptive integrator runs it for this scene (render.relevance) and camera
// (built for the scene's film size): for tests and for looking at the map.
RelevanceMap relevance_map(const RenderScene& scene, const Camera& camera);

// The map size for a film of width x height at a downsampling factor (ceil division).
inline int relevance_map_size(int film_size, int downsample) { return (film_size + downsample - 1) / downsample; }

}  // namespace voxray
