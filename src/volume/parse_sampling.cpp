// reconstruction, prefilter, gradient, gradient_cache in a [[volume]] table -> SamplingDesc.
#include "voxray/volume/parse_sampling.h"

namespace voxray {

const std::vector<std::string>& sampling_keys() {
    static const std::vector<std::string> keys{"reconstruction", "prefilter", "gradient", "gradient_cache"};
    return keys;
}

SamplingDesc parse_sampling_desc(scene::TableReader& r) {
    SamplingDesc s;
    if (auto v = r.choice("reconstruction", reconstruction_names())) parse_reconstruction(*v, s.reconstruction);
    if (auto v = r.boolean("prefilter")) s.prefilter = *v;
    if (auto v = r.choice("gradient", gradient_estimator_names())) parse_gradient_estimator(*v, s.gradient);
    if (auto v = r.boolean("gradient_cache")) s.gradient_cache = *v;
    // Validate here, never in the hot loop (STYLE habit 6).
    if (s.gradient_cache && s.gradient == GradientEstimator::filter_derivative)
        r.fail("gradient_cache",
               "gradient_cache = true needs a voxel estimator (central, intermediate, sobel); "
               "gradient = \"filter\" is the reconstruction filter's own derivative at each point and has no voxel gradients to cache");
    if (s.prefilter && s.reconstruction != Reconstruction::tricubic_bspline)
        r.fail("prefilter", std::string("prefilter = true applies to reconstruction = \"tricubic-bspline\" only, got \"") +
                                name_of(s.reconstruction) + "\"");
    return s;
}

}  // namespace voxray
