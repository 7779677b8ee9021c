// The OpenVDB file's outer structure, checked by hand before libopenvdb sees the file: OpenVDB
// trusts its sizes (a string length or a grid offset read from the file is allocated or
// seeked to as is), so a hostile header could make it allocate gigabytes or read past the
// end. No OpenVDB headers here (they are heavy; vdb_reader.cpp and vdb_writer.cpp hold them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace voxray::io {

struct VdbGridEntry {
    std::string name;       // the unique name (OpenVDB may append "[n]" to duplicates)
    std::string type;       // "Tree_float_5_4_3", "Tree_float_5_4_3_HalfFloat", ...
    uint64_t grid_pos = 0, block_pos = 0, end_pos = 0;
};

struct VdbHeader {
    uint32_t file_version = 0;
    uint32_t library_major = 0, library_minor = 0;
    std::vector<VdbGridEntry> grids;
};

// Reads the header, the file metadata and every grid descriptor (and each grid's own metadata
// block), checking every length and offset against the file size. Throws voxray::Error
// "path (byte N): what" on the first inconsistency.
VdbHeader check_vdb_structure(const std::string& path);

// OpenVDB's registries (grid, metadata and map types) are filled once per process.
void ensure_openvdb_initialized();

}  // namespace voxray::io
