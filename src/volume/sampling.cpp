#include "voxray/volume/sampling.h"

#include <algorithm>

namespace voxray {

namespace {
template <class E>
bool parse_name(const std::vector<std::string>& names, const std::string& name, E& out) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return false;
    out = E(it - names.begin());
    return true;
}
}  // namespace

std::shared_ptr<const SamplingData> prepare_sampling(const Volume&, const SamplingDesc&) {
    return nullptr;  // trilinear + central differences on the fly need nothing precomputed
}

const std::vector<std::string>& reconstruction_names() {
    static const std::vector<std::string> names{"nearest", "trilinear", "tricubic-bspline", "catmull-rom"};
    return names;
}

const std::vector<std::string>& gradient_estimator_names() {
    static const std::vector<std::string> names{"central", "intermediate", "sobel", "filter"};
    return names;
}

const char* name_of(Reconstruction r) { return reconstruction_names()[size_t(r)].c_str(); }
const char* name_of(GradientEstimator g) { return gradient_estimator_names()[size_t(g)].c_str(); }

bool parse_reconstruction(const std::string& name, Reconstruction& out) {
    return parse_name(reconstruction_names(), name, out);
}
bool parse_gradient_estimator(const std::string& name, GradientEstimator& out) {
    return parse_name(gradient_estimator_names(), name, out);
}

}  // namespace voxray
