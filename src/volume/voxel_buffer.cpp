#include "voxray/volume/voxel_buffer.h"

#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#include <sys/mman.h>

namespace voxray {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;

std::byte* allocate(size_t bytes) {
    if (bytes == 0) return nullptr;
    bytes += VoxelBuffer::kReadPadding;
    const size_t align = bytes >= kHugePage ? kHugePage : 64;
    const size_t rounded = (bytes + align - 1) / align * align;  // aligned_alloc wants a multiple
    void* p = std::aligned_alloc(align, rounded);
    if (!p) throw std::bad_alloc();
    if (align == kHugePage) madvise(p, rounded, MADV_HUGEPAGE);  // advisory; failure is harmless
    return static_cast<std::byte*>(p);
}
}  // namespace

VoxelBuffer::VoxelBuffer(size_t bytes) : m_data(allocate(bytes)), m_size(bytes) {
    if (m_data) std::memset(m_data, 0, bytes + kReadPadding);
}

VoxelBuffer::VoxelBuffer(const VoxelBuffer& other) : m_data(allocate(other.m_size)), m_size(other.m_size) {
    if (m_data) std::memcpy(m_data, other.m_data, m_size + kReadPadding);
}

VoxelBuffer& VoxelBuffer::operator=(const VoxelBuffer& other) {
    if (this != &other) *this = VoxelBuffer(other);
    return *this;
}

VoxelBuffer::VoxelBuffer(VoxelBuffer&& other) noexcept
    : m_data(std::exchange(other.m_data, nullptr)), m_size(std::exchange(other.m_size, 0)) {}

VoxelBuffer& VoxelBuffer::operator=(VoxelBuffer&& other) noexcept {
    if (this != &other) {
        std::free(m_data);
        m_data = std::exchange(other.m_data, nullptr);
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

VoxelBuffer::~VoxelBuffer() { std::free(m_data); }

}  // namespace voxray
