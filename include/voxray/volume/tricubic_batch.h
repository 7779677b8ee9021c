// Cubic reconstruction of many points at once with SIMD: the tricubic B-spline (on raw voxels,
// approximating, or on the prefiltered coefficients of SamplingData, interpolating) and
// Catmull-Rom, the cubic siblings of TrilinearBatch for the ray caster's batch of samples along
// a ray. Google Highway picks the widest instruction set the CPU has at run time.
//
// Each value equals Sampler<T>::value() with that filter, operation for operation: the same
// weights (reconstruction_filters.h), the same mirrored 4x4x4 neighbourhood at the grid's faces
// (mirror_index: -1 reads voxel 1, n reads n-2), the same sums in the same order. On a build
// that contracts the Sampler's products and sums into fused multiply-adds (-march=native) the
// results are bit-identical; without it they differ by rounding, a few ulps of the data's
// largest |voxel| (tests/unit/volume/tricubic_batch_test.cpp: within 2^-18 of it, and it
// prints how many values are not bit-identical).
//
// A point reads 16 rows of four voxels along x. The kernel copies them lane by lane with
// scalar loads (one 4-, 8- or 16-byte copy per row inside the grid, the mirrored voxels one by
// one in a face cell) and reconstructs 16 points per instruction: on the Zen 5 it was measured
// on, faster than hardware gathers (src/volume/simd/tricubic_batch.cpp says by how much).
#pragma once

#include <cstddef>

#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

class TricubicBatch {
public:
    // The largest batch one call takes; point arrays must hold this many entries.
    static constexpr int kCapacity = 16;

    TricubicBatch() = default;
    // filter: Reconstruction::tricubic_bspline or catmull_rom. coefficients: the prefiltered
    // B-spline coefficients (SamplingData::coefficients, one float per voxel, x fastest), which
    // the B-spline then reads instead of the voxels; nullptr for the approximating B-spline and
    // for Catmull-Rom (which ignores them, as the Sampler does).
    // Supported: u8, u16, i16 and f32 voxels (any type with coefficients), at least two voxels
    // along every axis, fewer than 2^31 voxels (32-bit indices). Otherwise, or for another
    // filter, supported() is false and the caller samples point by point.
    TricubicBatch(const Volume& volume, Reconstruction filter, const float* coefficients);

    bool supported() const { return m_data != nullptr; }

    // values[i] = the filter's value at (x[i], y[i], z[i]) in index space, clamped to the grid,
    // for i < n <= kCapacity. Entries from n up to the vector width are read as points and
    // written (with meaningless values): the caller fills them with any in-grid point.
    void operator()(const float* x, const float* y, const float* z, int n, float* values) const;

    // The instruction set the dispatcher chose on this CPU ("AVX3", "AVX2", "SSE4", ...).
    static const char* target_name();

private:
    enum class Kernel { u8, u16, i16, f32 };
    const std::byte* m_data = nullptr;  // the voxels, or the coefficients (then kernel f32)
    Kernel m_kernel = Kernel::u8;
    bool m_catmull_rom = false;
    int m_nx = 0, m_ny = 0, m_nz = 0;
};

}  // namespace voxray
