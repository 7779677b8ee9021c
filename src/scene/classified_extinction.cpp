// The classified extinction of the drawn volume (scene/classified_extinction.h). The same
// MediumClassifier the path tracer uses turns a value into sigma_t, so the file holds what both
// integrators see.
#include "voxray/scene/classified_extinction.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "voxray/classify/medium_classifier.h"
#include "voxray/core/error.h"
#include "voxray/integrator/medium_grids.h"
#include "voxray/volume/io/write_vdb.h"

namespace voxray {
namespace {

// |grad f| in world units (central differences, clamped at the border), normalised as the
// classifiers see it (times the volume's 1 / largest gradient).
float normalised_gradient(const Volume& v, const Mat3d& inv_t, int i, int j, int k, float normalisation) {
    const Vec3i d = v.dims();
    auto at = [&](int x, int y, int z) {
        return v.value(std::clamp(x, 0, d.x - 1), std::clamp(y, 0, d.y - 1), std::clamp(z, 0, d.z - 1));
    };
    const Vec3d g_index(0.5 * (at(i + 1, j, k) - at(i - 1, j, k)), 0.5 * (at(i, j + 1, k) - at(i, j - 1, k)),
                        0.5 * (at(i, j, k + 1) - at(i, j, k - 1)));
    return float(glm::length(inv_t * g_index)) * normalisation;
}

}  // namespace

Volume classified_extinction(const VolumeObject& obj) {
    if (obj.opacity_field >= 0)
        throw Error("--save-volume: volume '" + obj.name + "' is classified from another field ([volume.opacity] field = ...); "
                    "only a volume classified from its own values can be saved");
    const MediumClassifier classifier =
        obj.medium ? obj.medium->classifier : MediumClassifier(MediumDesc{}, obj.opacity, obj.opacity_unit_mm);
    const Volume& in = obj.volume;
    Volume sigma(in.geometry(), VoxelType::f32);
    float* out = sigma.data<float>();
    const Vec3i d = in.dims();
    const bool gradient = classifier.needs_gradient();
    const Mat3d inv_t = glm::transpose(glm::inverse(in.geometry().world_from_index_linear()));
    tbb::parallel_for(0, d.z, [&](int k) {
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const float g = gradient ? normalised_gradient(in, inv_t, i, j, k, obj.gradient_normalisation) : 0.f;
                out[in.index(i, j, k)] = classifier.sigma_t(float(in.value(i, j, k)), g);
            }
    });
    sigma.update_range();
    sigma.value_unit = "1/mm";
    sigma.space = in.space;
    sigma.metadata["content"] = "extinction sigma_t per mm of " + obj.name + " as voxray classifies it";
    return sigma;
}

void save_classified_volume(const RenderScene& scene, const std::string& path) {
    if (scene.volumes.empty()) throw Error("--save-volume: the scene draws no volume");
    write_vdb(classified_extinction(scene.volumes.front()), path, VdbWriteOptions{});
}

}  // namespace voxray
