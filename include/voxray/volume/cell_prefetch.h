// A cache hint for the cells a ray will sample next. A ray along the slowest axis of a large
// volume reads new cache lines at every slice, from memory or L3: the SIMD kernels' gathers then
// wait on them (bench/dvr --layout, 512^3 u16: rays along z at 0.80 of the rate along x). The
// ray caster asks for the next batch's cells while it classifies and shades the current one.
// Volumes that fit the caches get no hints: there they only cost instructions.
#pragma once

#include <cstddef>

#include "voxray/core/math.h"
#include "voxray/volume/volume.h"

namespace voxray {

class CellPrefetch {
public:
    // Volumes at least this large are hinted (well above this machine's L2 + L3 share per core).
    static constexpr size_t kMinBytes = size_t(64) << 20;

    CellPrefetch() = default;
    explicit CellPrefetch(const Volume& volume)
        : m_data(volume.size_bytes() >= kMinBytes ? reinterpret_cast<const char*>(volume.bytes().data()) : nullptr),
          m_voxel(voxel_size(volume.type())),
          m_dims(volume.dims()),
          m_row(size_t(m_dims.x) * m_voxel),
          m_slice(m_row * size_t(m_dims.y)) {}

    bool enabled() const { return m_data != nullptr; }

    // The four x-edges of the cell holding index-space point p (clamped to the grid): the lines
    // a trilinear sample, and most of a gradient's, read.
    void operator()(const Vec3f& p) const {
        const char* at = cell(p);
        __builtin_prefetch(at);
        __builtin_prefetch(at + m_row);
        __builtin_prefetch(at + m_slice);
        __builtin_prefetch(at + m_slice + m_row);
    }

    // The cell's first voxel: p clamped to the grid, truncated to voxel indices.
    const char* cell(const Vec3f& p) const {
        const Vec3f c = glm::clamp(p, Vec3f(0.f), Vec3f(m_dims - 1));
        return m_data + ((size_t(c.z) * size_t(m_dims.y) + size_t(c.y)) * size_t(m_dims.x) + size_t(c.x)) * m_voxel;
    }

private:
    const char* m_data = nullptr;
    size_t m_voxel = 1;
    Vec3i m_dims{0};
    size_t m_row = 0, m_slice = 0;
};

}  // namespace voxray
