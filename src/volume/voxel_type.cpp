#include "voxray/volume/voxel_type.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace voxray {

size_t voxel_size(VoxelType t) {
    return visit_voxel_type(t, [](auto v) { return sizeof(v); });
}

const char* voxel_type_name(VoxelType t) {
    switch (t) {
        case VoxelType::u8: return "u8";
        case VoxelType::i8: return "i8";
        case VoxelType::u16: return "u16";
        case VoxelType::i16: return "i16";
        case VoxelType::u32: return "u32";
        case VoxelType::i32: return "i32";
        case VoxelType::f32: return "f32";
    }
    return "?";
}

const char* const* voxel_type_names() {
    static const char* const names[] = {"u8", "i8", "u16", "i16", "u32", "i32", "f32", nullptr};
    return names;
}

std::optional<VoxelType> parse_voxel_type(std::string_view name) {
    std::string s(name);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (s.rfind("met_", 0) == 0) s = s.substr(4);
    struct Alias { const char* name; VoxelType type; };
    static const Alias aliases[] = {
        {"u8", VoxelType::u8}, {"uint8", VoxelType::u8}, {"uchar", VoxelType::u8},
        {"unsigned char", VoxelType::u8}, {"uint8_t", VoxelType::u8},
        {"i8", VoxelType::i8}, {"int8", VoxelType::i8}, {"char", VoxelType::i8},
        {"signed char", VoxelType::i8}, {"int8_t", VoxelType::i8},
        {"u16", VoxelType::u16}, {"uint16", VoxelType::u16}, {"ushort", VoxelType::u16},
        {"unsigned short", VoxelType::u16}, {"unsigned short int", VoxelType::u16},
        {"uint16_t", VoxelType::u16},
        {"i16", VoxelType::i16}, {"int16", VoxelType::i16}, {"short", VoxelType::i16},
        {"short int", VoxelType::i16}, {"signed short", VoxelType::i16},
        {"signed short int", VoxelType::i16}, {"int16_t", VoxelType::i16},
        {"u32", VoxelType::u32}, {"uint32", VoxelType::u32}, {"uint", VoxelType::u32},
        {"unsigned int", VoxelType::u32}, {"uint32_t", VoxelType::u32},
        {"i32", VoxelType::i32}, {"int32", VoxelType::i32}, {"int", VoxelType::i32},
        {"signed int", VoxelType::i32}, {"int32_t", VoxelType::i32},
        {"f32", VoxelType::f32}, {"float", VoxelType::f32}, {"float32", VoxelType::f32},
    };
    for (const auto& a : aliases)
        if (s == a.name) return a.type;
    return std::nullopt;
}

}  // namespace voxray
