// The reconstruction and gradient stages (seed 003 §4.1, §4.10): which filter reconstructs a
// value between voxels and which estimator recovers the gradient. Closed sets, dispatched by tag
// per sample (STYLE habit 1); a scene that does not choose a costly one never runs its code.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace voxray {


enum class Reconstruction { nearest, trilinear, tricubic_bspline, catmull_rom };
enum class GradientEstimator { central, intermediate, sobel, filter_derivative };

struct SamplingDesc {
    Reconstruction reconstruction = Reconstruction::trilinear;
    bool prefilter = false;  // tricubic B-spline: interpolate (prefiltered coefficients) instead of approximate
    GradientEstimator gradient = GradientEstimator::central;
    bool gradient_cache = false;  // precompute a gradient volume instead of estimating on the fly
};

// What a sampling choice needs precomputed once per volume (prefiltered B-spline coefficients,
// a gradient volume); nothing for the on-the-fly choices. Defined with the sampler.
struct SamplingData;
class Volume;
std::shared_ptr<const SamplingData> prepare_sampling(const Volume& volume, const SamplingDesc& desc);

// Scene names ("nearest", "trilinear", "tricubic-bspline", "catmull-rom"; "central",
// "intermediate", "sobel", "filter") and back.
const std::vector<std::string>& reconstruction_names();
const std::vector<std::string>& gradient_estimator_names();
const char* name_of(Reconstruction r);
const char* name_of(GradientEstimator g);
bool parse_reconstruction(const std::string& name, Reconstruction& out);
bool parse_gradient_estimator(const std::string& name, GradientEstimator& out);

}  // namespace voxray
