// The gradient stage over a batch of points: the SIMD kernel that computes the sampling's
// voxel gradient estimator on the fly, chosen once per volume (central differences:
// CentralGradientBatch; Sobel and intermediate differences: VoxelGradientBatch). The ray
// caster's visible queue (integrator/dvr_marcher.h) asks this, not a kernel by name, so a new
// estimator's kernel is added here and nowhere else.
//
// Not supported (supported() false, the caller takes the Sampler point by point): the filter's
// analytic derivative, a precomputed gradient cache, and whatever the kernels refuse (voxel
// types, sizes; see their headers).
#pragma once

#include <cstdint>

#include "voxray/volume/central_gradient_batch.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/voxel_gradient_batch.h"

namespace voxray {

class GradientBatch {
public:
    static constexpr int kCapacity = CentralGradientBatch::kCapacity;  // points per call
    static_assert(VoxelGradientBatch::kCapacity == kCapacity);

    GradientBatch() = default;
    GradientBatch(const Volume& volume, const SamplingDesc& sampling) {
        if (sampling.gradient_cache) return;
        if (sampling.gradient == GradientEstimator::central) m_central = CentralGradientBatch(volume);
        else if (sampling.gradient == GradientEstimator::sobel || sampling.gradient == GradientEstimator::intermediate)
            m_voxel = VoxelGradientBatch(volume, sampling.gradient);
    }

    bool supported() const { return m_central.supported() || m_voxel.supported(); }

    // (gx, gy, gz)[i]: the gradient at point i in index space, value per voxel, for i < n;
    // interior[i] = 0 where the point's cell is left to the Sampler (a face cell). Entries up
    // to kCapacity are read and written.
    void operator()(const float* x, const float* y, const float* z, int n, float* gx, float* gy, float* gz,
                    int32_t* interior) const {
        if (m_central.supported()) m_central(x, y, z, n, gx, gy, gz, interior);
        else m_voxel(x, y, z, n, gx, gy, gz, interior);
    }

private:
    CentralGradientBatch m_central;
    VoxelGradientBatch m_voxel;
};

}  // namespace voxray
