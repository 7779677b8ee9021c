// The native voxel types. Voxels stay in the type the file has (DESIGN: never silently
// widened); code that needs the type dispatches once per volume with visit_voxel_type.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace voxray {

enum class VoxelType { u8, i8, u16, i16, u32, i32, f32 };

size_t voxel_size(VoxelType t);
const char* voxel_type_name(VoxelType t);  // "u8", "i16", "f32", ...
// Accepts our names and the common spellings of NRRD/MetaImage/numpy ("uchar", "short",
// "MET_USHORT", "uint16", "float", ...).
std::optional<VoxelType> parse_voxel_type(std::string_view name);
// Every accepted spelling of our own names, for did-you-mean messages.
const char* const* voxel_type_names();

// Calls f(T{}) with T the C++ type of t.
template <class F>
decltype(auto) visit_voxel_type(VoxelType t, F&& f) {
    switch (t) {
        case VoxelType::u8: return f(uint8_t{});
        case VoxelType::i8: return f(int8_t{});
        case VoxelType::u16: return f(uint16_t{});
        case VoxelType::i16: return f(int16_t{});
        case VoxelType::u32: return f(uint32_t{});
        case VoxelType::i32: return f(int32_t{});
        case VoxelType::f32: break;
    }
    return f(float{});
}

template <class T> constexpr VoxelType voxel_type_of();
template <> constexpr VoxelType voxel_type_of<uint8_t>() { return VoxelType::u8; }
template <> constexpr VoxelType voxel_type_of<int8_t>() { return VoxelType::i8; }
template <> constexpr VoxelType voxel_type_of<uint16_t>() { return VoxelType::u16; }
template <> constexpr VoxelType voxel_type_of<int16_t>() { return VoxelType::i16; }
template <> constexpr VoxelType voxel_type_of<uint32_t>() { return VoxelType::u32; }
template <> constexpr VoxelType voxel_type_of<int32_t>() { return VoxelType::i32; }
template <> constexpr VoxelType voxel_type_of<float>() { return VoxelType::f32; }

}  // namespace voxray
