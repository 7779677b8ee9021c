// The OpenVDB file's outer structure, checked by hand before libopenvdb sees the file: OpenVDB
// trusts its sizes (a string length or a grid offset read from the file is allocated or
// seeked to as is), so a hostile header could make it allocate gigabytes or read past the
// end. No OpenVDB headers here (they are heavy; vdb_reader.cpp and vdb_writer.cpp hold them).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace voxray::io {

struct VdbGridEntry {
    std::string name;       // the unique name (OpenVDB may append "[n]" to duplicates)
    std::string type;       // "Tree_float_5_4_3", "Tree_float_5_4_3_HalfFloat", ...
    std::string instance_parent;  // non-empty: the grid shares that grid's tree
    uint64_t grid_pos = 0, block_pos = 0, end_pos = 0;
    uint32_t compression = 0;     // the grid's flags: zip 1, active values only 2, blosc 4
    std::string map_type;         // "AffineMap", "UniformScaleMap", ..., "NonlinearFrustumMap"
    uint64_t tree_pos = 0;        // where the tree's topology starts (after the transform)
};

struct VdbHeader {
    uint32_t file_version = 0;
    uint32_t library_major = 0, library_minor = 0;
    std::vector<VdbGridEntry> grids;
};

// Whether OpenVDB has a reader for a metadata type name (openvdb::Metadata::isRegisteredType):
// a registered type voxray does not know the size of is refused, since OpenVDB would read it
// with sizes of its own.
using MetadataRegistered = std::function<bool(const std::string& type)>;

// Reads the header, the file metadata and every grid descriptor (and each grid's own metadata
// block and transform), checking every length and offset against the file size and every
// metadata value's size against its type. Throws voxray::Error "path (byte N): what" on the
// first inconsistency.
VdbHeader check_vdb_structure(const std::string& path, const MetadataRegistered& registered = {});

// Walks the tree of every grid named `name` (an instance's parent's tree for an instance) the
// way OpenVDB 10 reads it -- root tiles and children, node masks, per-node compression
// metadata, every value chunk's stated sizes, zip and blosc chunk headers -- and the memory its
// nodes take, so that OpenVDB's tree reader, which trusts those sizes, only ever sees a tree
// whose sizes agree. Throws voxray::Error "path (byte N): what" (vdb_tree_check.cpp).
void check_vdb_tree(const std::string& path, const VdbHeader& header, const std::string& name,
                    uint64_t memory_cap_bytes);

// OpenVDB's registries (grid, metadata and map types) are filled once per process.
void ensure_openvdb_initialized();

}  // namespace voxray::io
