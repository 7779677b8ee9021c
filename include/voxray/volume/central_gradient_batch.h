// The blended central-difference gradient (Sampler<T>::gradient with the central estimator, no
// gradient cache) of many points at once with SIMD, for the visible samples of a ray caster's
// batch (integrator/dvr_marcher.h). Highway dispatches to the CPU's widest instruction set.
//
// A point's gradient reads the 4x4x4 neighbourhood of its cell less the corners: twelve rows of
// four voxels along x, each fetched as one 32-bit word (u8) or two (u16, i16). The arithmetic is
// the Sampler's (Sampler::axis_gradient), operation for operation, so with fused multiply-add
// contraction the result is bit-identical (tests/unit/volume/central_gradient_batch_test.cpp).
//
// Only cells away from the grid's faces take this path: there every central difference has both
// neighbours. For a point in a face cell the kernel reports `interior` = 0 and the caller asks
// the Sampler.
#pragma once

#include <cstdint>

#include "voxray/volume/volume.h"

namespace voxray {

class CentralGradientBatch {
public:
    static constexpr int kCapacity = 16;  // points per call; arrays hold this many

    CentralGradientBatch() = default;
    // Supported: u8, u16 and i16 voxels, at least 4 along every axis, fewer than 2^31 bytes
    // (32-bit gather offsets: a u16 volume of 2^30 voxels and more takes the scalar path).
    explicit CentralGradientBatch(const Volume& volume);

    bool supported() const { return m_data != nullptr; }
    // Whether a volume of these dims and type is supported (what the constructor checks).
    static bool takes(const Vec3i& dims, VoxelType type);

    // (gx, gy, gz)[i] = the gradient at (x[i], y[i], z[i]) in index space, value per voxel, for
    // i < n; interior[i] = 1 where that holds, 0 for a point in a face cell (its gradient
    // entries are then meaningless). Entries up to the vector width are read and written.
    void operator()(const float* x, const float* y, const float* z, int n, float* gx, float* gy, float* gz,
                    int32_t* interior) const;

private:
    const std::byte* m_data = nullptr;
    VoxelType m_type = VoxelType::u8;
    int m_nx = 0, m_ny = 0, m_nz = 0;
};

}  // namespace voxray
