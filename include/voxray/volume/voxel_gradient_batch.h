// The blended Sobel and intermediate-difference gradients (Sampler<T>::gradient with those
// estimators, no gradient cache) of many points at once with SIMD, for the visible samples of a
// ray caster's batch, as CentralGradientBatch is for central differences. Highway dispatches to
// the CPU's widest instruction set.
//
// Both estimate a voxel gradient at the 8 corners of the point's cell and blend them trilinearly
// (Sampler::blend). Sobel reads the whole 4x4x4 neighbourhood of the cell once for all 8
// corners: sixteen rows of four voxels along x, each one gathered 32-bit word (u8), one 64-bit
// word (u16, i16) or two (f32). Intermediate differences read eight rows of the cell's 3x3x3
// neighbourhood. The voxel gradients are the Sampler's bit for bit: each Sobel sum takes its
// nine weighted differences in the Sampler's order (on integer voxels exact in any order), and
// the division by 26 * 2 is correctly rounded (a two-term reciprocal with fused multiply-add, a
// division without). The blend is glm::mix's formula with one product fused; the Sampler's
// blend fuses one or the other as inlining has it, so results agree to an ulp of the gradient,
// and exactly at voxels (tests/unit/volume/voxel_gradient_batch_test.cpp).
//
// Only cells whose stencil stays off the grid's faces take this path: for Sobel, cells 1 .. n-3
// along every axis (the corners' neighbours need no clamping and their differences no one-sided
// fallback), for intermediate differences cells 0 .. n-3 (the forward difference of the cell's
// far corner has its neighbour). For a point in any other cell the kernel reports `interior` = 0
// and the caller asks the Sampler.
//
// One class for both estimators: they share the interface, the point placement, the row
// fetches and the blend, and a caller holds one for whichever estimator its scene chose.
#pragma once

#include <cstdint>

#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

class VoxelGradientBatch {
public:
    static constexpr int kCapacity = 16;  // points per call; arrays hold this many

    VoxelGradientBatch() = default;
    // Supported: the sobel and intermediate estimators; u8, u16, i16 and f32 voxels; fewer than
    // 2^31 voxels (32-bit indices; the wider voxels gather at 64-bit byte offsets); at least 4
    // voxels along every axis for Sobel, 3 for intermediate differences (fewer leave no interior
    // cell). Otherwise supported() is false and the caller samples point by point.
    VoxelGradientBatch(const Volume& volume, GradientEstimator estimator);

    bool supported() const { return m_data != nullptr; }
    GradientEstimator estimator() const { return m_estimator; }

    // (gx, gy, gz)[i] = the gradient at (x[i], y[i], z[i]) in index space, value per voxel, for
    // i < n; interior[i] = 1 where that holds, 0 for a point in a face cell (its gradient
    // entries are then meaningless). Entries up to the vector width are read and written.
    void operator()(const float* x, const float* y, const float* z, int n, float* gx, float* gy, float* gz,
                    int32_t* interior) const;

    static const char* target_name();  // the instruction set dispatch chose, e.g. "AVX3"

private:
    const std::byte* m_data = nullptr;
    VoxelType m_type = VoxelType::u8;
    GradientEstimator m_estimator = GradientEstimator::sobel;
    int m_nx = 0, m_ny = 0, m_nz = 0;
};

}  // namespace voxray
