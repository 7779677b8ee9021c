// Trilinear reconstruction of many points at once with SIMD: the ray caster's first stage for
// a batch of samples along a ray (integrator/dvr_marcher.h). Google Highway picks the widest
// instruction set the CPU has at run time (AVX-512, AVX2, SSE4, or portable scalar code), so one
// binary runs everywhere and uses what it finds.
//
// Each value equals Sampler<T>::value() with trilinear reconstruction, lerp for lerp (the same
// operations in the same order; on a build that contracts a + t (b - a) to a fused multiply-add
// the results are bit-identical, tests/unit/volume/trilinear_batch_test.cpp). The two voxels of
// a cell's x edge are fetched with one gather of a 32-bit word (u8, u16, i16), so a point costs
// four gathers instead of eight loads.
#pragma once

#include <cstddef>

#include "voxray/volume/volume.h"

namespace voxray {

class TrilinearBatch {
public:
    // The largest batch one call takes; point arrays must hold this many entries.
    static constexpr int kCapacity = 16;

    TrilinearBatch() = default;
    // Supported: u8, u16, i16 and f32 voxels, at least two voxels along every axis, and 32-bit
    // gather offsets: fewer than 2^31 voxels for f32, 2^31 bytes for the others (a u16 volume
    // of 2^30 voxels and more would overflow them). Otherwise supported() is false and the caller
    // samples point by point.
    explicit TrilinearBatch(const Volume& volume);

    bool supported() const { return m_data != nullptr; }
    // Whether a volume of these dims and type is supported (what the constructor checks).
    static bool takes(const Vec3i& dims, VoxelType type);

    // values[i] = trilinear value at (x[i], y[i], z[i]) in index space, clamped to the grid, for
    // i < n <= kCapacity. Entries from n up to the vector width are read as points and written:
    // the caller fills them with any in-grid point (the batch of the ray caster repeats its last).
    void operator()(const float* x, const float* y, const float* z, int n, float* values) const;

    // The instruction set the dispatcher chose on this CPU ("AVX3", "AVX2", "SSE4", ...).
    static const char* target_name();

    // What the kernel reads, for kernels that reconstruct on the way to more (the ray caster's
    // fused sample kernel, integrator/visible_samples.h). Only when supported().
    struct Grid {
        const std::byte* data;
        VoxelType type;
        int nx, ny, nz;
    };
    Grid grid() const { return Grid{m_data, m_type, m_nx, m_ny, m_nz}; }

private:
    const std::byte* m_data = nullptr;
    VoxelType m_type = VoxelType::u8;
    int m_nx = 0, m_ny = 0, m_nz = 0;
};

}  // namespace voxray
