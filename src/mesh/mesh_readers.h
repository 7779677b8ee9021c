// Internals shared by the mesh readers (read_mesh.cpp dispatches on content): where an error
// happened, the memory check every reader calls before it allocates, and the bit-identical
// vertex merge that turns triangle soups (STL, PLY, 3MF) into an indexed mesh.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>

#include "voxray/core/error.h"
#include "voxray/mesh/read_mesh.h"

namespace voxray::mesh_io {

inline SourceLoc at_byte(const std::string& name, uint64_t offset) {
    SourceLoc loc;
    loc.file = name;
    loc.byte_offset = (long long)offset;
    return loc;
}

inline SourceLoc at_line(const std::string& name, int line, int col = 0) {
    SourceLoc loc;
    loc.file = name;
    loc.line = line;
    loc.col = col;
    return loc;
}

// A decimal number as text ("+1.5e3", "nan" and "inf" too). Values beyond double's range come
// back as +-inf, those below it as 0 -- never left unset, as std::from_chars leaves them.
bool parse_number(std::string_view word, double& value);

// A coordinate as float; throws at `loc` when it is finite but beyond float's range.
float coordinate_as_float(double v, const SourceLoc& loc);

// Throws at `loc` when `bytes` (what the reader is about to allocate) exceeds the cap.
void check_memory(uint64_t bytes, const MeshReadOptions& options, const SourceLoc& loc, const std::string& what);

// Merges bit-identical positions (+0 and -0 count as one) so triangles share their corners.
class VertexMerger {
public:
    explicit VertexMerger(TriangleMesh& mesh) : m_mesh(mesh) {}
    uint32_t add(const Vec3f& p);
    void reserve(size_t n) { m_index.reserve(n); }

private:
    struct KeyHash {
        size_t operator()(const std::array<uint32_t, 3>& k) const {
            uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
            h ^= (k[1] + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
            h ^= (k[2] * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2));
            return size_t(h);
        }
    };
    TriangleMesh& m_mesh;
    std::unordered_map<std::array<uint32_t, 3>, uint32_t, KeyHash> m_index;
};

// Readers by format; `bytes` is already decompressed. Each fills file.mesh and file.warnings.
void read_stl_binary(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file);
void read_stl_ascii(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file);
void read_obj(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file);
void read_ply(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file);
void read_3mf(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file);

}  // namespace voxray::mesh_io
