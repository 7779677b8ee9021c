// Voxel storage: one zero-filled, 64-byte aligned block. Blocks of 2 MiB and more are aligned
// to 2 MiB and offered to the kernel as transparent huge pages: a ray marching along the slowest
// axis touches a new 4 KiB page every sample, and with huge pages those TLB misses go away
// (bench/dvr: rays along z ran at 0.6x the speed of rays along y before this).
#pragma once

#include <cstddef>
#include <span>

namespace voxray {

class VoxelBuffer {
public:
    // Zeroed bytes past the end that may be read (never written): SIMD code fetches a voxel and
    // its neighbour as one 32-bit word (volume/trilinear_batch.h), which reads up to 3 bytes
    // beyond the last voxel of a u8 volume.
    static constexpr size_t kReadPadding = 16;

    VoxelBuffer() = default;
    explicit VoxelBuffer(size_t bytes);  // throws std::bad_alloc
    VoxelBuffer(const VoxelBuffer& other);
    VoxelBuffer& operator=(const VoxelBuffer& other);
    VoxelBuffer(VoxelBuffer&& other) noexcept;
    VoxelBuffer& operator=(VoxelBuffer&& other) noexcept;
    ~VoxelBuffer();

    std::byte* data() { return m_data; }
    const std::byte* data() const { return m_data; }
    size_t size() const { return m_size; }
    operator std::span<std::byte>() { return {m_data, m_size}; }
    operator std::span<const std::byte>() const { return {m_data, m_size}; }

private:
    std::byte* m_data = nullptr;
    size_t m_size = 0;
};

}  // namespace voxray
