// reconstruction = "...", gradient = "..." in a [[volume]] table -> SamplingDesc.
#include "voxray/volume/parse_sampling.h"

namespace voxray {

const std::vector<std::string>& sampling_keys() {
    static const std::vector<std::string> keys{"reconstruction", "gradient"};
    return keys;
}

SamplingDesc parse_sampling_desc(scene::TableReader& r) {
    SamplingDesc s;
    // Only what the ray caster implements so far; the catalogue's other choices follow.
    if (auto v = r.choice("reconstruction", {"trilinear"})) parse_reconstruction(*v, s.reconstruction);
    if (auto v = r.choice("gradient", {"central"})) parse_gradient_estimator(*v, s.gradient);
    return s;
}

}  // namespace voxray
