#include "voxray/volume/gradient_statistics.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "voxray/volume/sampler.h"

namespace voxray {

double max_gradient_magnitude(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data) {
    const Vec3i d = volume.dims();
    const glm::mat3 to_world = glm::mat3(glm::transpose(glm::inverse(volume.geometry().world_from_index_linear())));
    return visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const Sampler<T> s(volume, sampling, data);
        return tbb::parallel_reduce(
            tbb::blocked_range<int>(0, d.z), 0.0,
            [&](const tbb::blocked_range<int>& r, double best) {
                for (int k = r.begin(); k != r.end(); ++k)
                    for (int j = 0; j < d.y; ++j)
                        for (int i = 0; i < d.x; ++i) {
                            const double g = glm::length(to_world * s.voxel_gradient(i, j, k));
                            if (g > best) best = g;  // NaN never wins
                        }
                return best;
            },
            [](double a, double b) { return std::max(a, b); });
    });
}

}  // namespace voxray
