#include "voxray/volume/sampling.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "voxray/volume/bspline_prefilter.h"
#include "voxray/volume/sampler.h"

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

std::shared_ptr<const SamplingData> prepare_sampling(const Volume& volume, const SamplingDesc& desc) {
    const bool coefficients = desc.reconstruction == Reconstruction::tricubic_bspline && desc.prefilter;
    const bool gradients = desc.gradient_cache && desc.gradient != GradientEstimator::filter_derivative;
    if (!coefficients && !gradients) return nullptr;  // on-the-fly choices need nothing precomputed
    auto data = std::make_shared<SamplingData>();
    if (coefficients) data->coefficients = bspline_coefficients(volume);
    if (gradients) {
        // The voxel estimator itself, once per voxel; gradient(p) then only blends.
        const Vec3i d = volume.dims();
        data->gradients.resize(size_t(volume.voxel_count()));
        visit_voxel_type(volume.type(), [&](auto tag) {
            using T = decltype(tag);
            const Sampler<T> s(volume, desc);
            tbb::parallel_for(0, d.z, [&](int k) {
                for (int j = 0; j < d.y; ++j)
                    for (int i = 0; i < d.x; ++i) data->gradients[volume.index(i, j, k)] = s.voxel_gradient(i, j, k);
            });
        });
    }
    return data;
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
