// The reconstruction stage over a batch of points: the SIMD kernel for the sampling's filter,
// chosen once per volume (trilinear: TrilinearBatch; tricubic B-spline, on raw voxels or on the
// prefiltered coefficients, and Catmull-Rom: TricubicBatch). The ray caster's value batches
// (integrator/dvr_marcher.h) ask this, not a kernel by name, so a new filter's kernel is added
// here and nowhere else. Each kernel gives Sampler<T>::value's result (see their headers).
//
// Nearest neighbour has no SIMD kernel (a rounding and one load per point): its batch is the
// Sampler's own value lane by lane, which still lets it take the ray caster's batched path
// (SIMD gradients, materials, shading). Not supported (supported() false, the caller
// reconstructs point by point): voxel types and sizes the kernels refuse (nearest: the same
// four types as the others, so a u32 volume still exercises the point-by-point path in tests).
#pragma once

#include <functional>
#include <memory>

#include "voxray/volume/sampler.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/tricubic_batch.h"
#include "voxray/volume/trilinear_batch.h"

namespace voxray {

class ValueBatch {
public:
    static constexpr int kCapacity = TrilinearBatch::kCapacity;  // points per call
    static_assert(TricubicBatch::kCapacity == kCapacity);

    ValueBatch() = default;
    // `data`: what prepare_sampling made for this sampling (the prefiltered coefficients), or null.
    ValueBatch(const Volume& volume, const SamplingDesc& sampling, const SamplingData* data) {
        switch (sampling.reconstruction) {
        case Reconstruction::trilinear: m_trilinear = TrilinearBatch(volume); break;
        case Reconstruction::tricubic_bspline: {
            // The Sampler's rule: coefficients when prefiltered and prepared, raw voxels otherwise.
            const bool prefiltered = sampling.prefilter && data && !data->coefficients.empty();
            m_cubic = TricubicBatch(volume, sampling.reconstruction, prefiltered ? data->coefficients.data() : nullptr);
            break;
        }
        case Reconstruction::catmull_rom: m_cubic = TricubicBatch(volume, sampling.reconstruction, nullptr); break;
        case Reconstruction::nearest: {
            const VoxelType t = volume.type();
            if (t != VoxelType::u8 && t != VoxelType::u16 && t != VoxelType::i16 && t != VoxelType::f32) break;
            visit_voxel_type(t, [&](auto tag) {
                auto sampler = std::make_shared<const Sampler<decltype(tag)>>(volume, sampling, data);
                m_lane_by_lane = [sampler](const float* x, const float* y, const float* z, int n, float* values) {
                    for (int i = 0; i < n; ++i) values[i] = sampler->value(Vec3f(x[i], y[i], z[i]));
                };
            });
            break;
        }
        }
    }

    bool supported() const { return m_trilinear.supported() || m_cubic.supported() || bool(m_lane_by_lane); }
    // The trilinear kernel when that is the reconstruction, else null.
    const TrilinearBatch* trilinear() const { return m_trilinear.supported() ? &m_trilinear : nullptr; }

    // values[i]: the reconstructed value at (x[i], y[i], z[i]) in index space, for i < n.
    // Entries up to kCapacity are read as points (the caller pads them with an in-grid point).
    void operator()(const float* x, const float* y, const float* z, int n, float* values) const {
        if (m_trilinear.supported()) m_trilinear(x, y, z, n, values);
        else if (m_cubic.supported()) m_cubic(x, y, z, n, values);
        else m_lane_by_lane(x, y, z, n, values);
    }

private:
    TrilinearBatch m_trilinear;
    TricubicBatch m_cubic;
    std::function<void(const float*, const float*, const float*, int, float*)> m_lane_by_lane;  // nearest
};

}  // namespace voxray
