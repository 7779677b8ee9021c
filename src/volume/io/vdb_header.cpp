// Hand check of an OpenVDB file's layout (vdb_header.h), following io/Archive.cc and
// io/File.cc of OpenVDB 10: header, file MetaMap, grid count, then per grid a descriptor
// (name, type, instance parent, three int64 offsets) whose end offset is where the next
// descriptor starts, and at the grid's offset its compression flags, MetaMap and transform.
// A grid's tree is checked separately (vdb_tree_check.cpp), for the grid that is read.
#include "vdb_header.h"

#include <cstring>

#include "vdb_cursor.h"

namespace voxray::io {
namespace {

constexpr int64_t kVdbMagic = 0x56444220;         // " BDV" little-endian
// Per-grid compression flags and per-node compression metadata (OpenVDB 2.0, 2013): the layout
// the tree check knows. Older files are refused; a current OpenVDB re-saves them.
constexpr uint32_t kOldestVersion = 222;
constexpr uint32_t kNewestVersion = 224;  // OpenVDB 10's OPENVDB_FILE_VERSION

// The value sizes of the metadata types OpenVDB 10 registers (openvdb.cc, initialize()). Their
// readers read sizeof(T) bytes whatever size the file states, so a stated size that differs
// would leave OpenVDB reading the rest of the file out of step with this check: it must match.
// "string" reads the stated size. A type no one registered is read as that many raw bytes.
struct MetadataType {
    const char* name;
    uint32_t size;
};
constexpr MetadataType kFixedSizeMetadata[] = {
    {"bool", 1},   {"double", 8}, {"float", 4},  {"int32", 4},  {"int64", 8},  {"vec2i", 8},
    {"vec2s", 8},  {"vec2d", 16}, {"vec3i", 12}, {"vec3s", 12}, {"vec3d", 24}, {"vec4i", 16},
    {"vec4s", 16}, {"vec4d", 32}, {"mat4s", 64}, {"mat4d", 128}};

// A MetaMap: int32 count, then per entry its name, type name and a uint32-sized value.
void check_meta_map(VdbCursor& c, uint64_t limit, const char* what, const MetadataRegistered& registered) {
    const uint64_t at = c.pos();
    const int32_t count = c.value<int32_t>(what);
    // Each entry takes at least 12 bytes (three lengths).
    if (count < 0 || uint64_t(count) > (limit - std::min(limit, c.pos())) / 12)
        c.fail(std::string(what) + ": " + std::to_string(count) + " entries cannot fit", at);
    for (int32_t i = 0; i < count; ++i) {
        const std::string name = c.string("metadata name", 1u << 16);
        const std::string type = c.string("metadata type name", 256);
        const uint64_t size_at = c.pos();
        const uint32_t size = c.value<uint32_t>("metadata value size");
        if (c.pos() + size > limit)
            c.fail(std::string(what) + ": a value of " + std::to_string(size) + " bytes overruns it", c.pos());
        const MetadataType* fixed = nullptr;
        for (const MetadataType& t : kFixedSizeMetadata)
            if (type == t.name) fixed = &t;
        if (fixed && size != fixed->size)
            c.fail(std::string(what) + ": '" + name + "' is a " + type + " of " + std::to_string(size) +
                       " bytes; a " + type + " takes " + std::to_string(fixed->size),
                   size_at);
        if (!fixed && type != "string" && registered && registered(type))
            c.fail(std::string(what) + ": '" + name + "' has the type '" + type +
                       "', which OpenVDB reads but voxray cannot check",
                   size_at);
        if (fixed && type == "bool") {
            const uint8_t b = c.value<uint8_t>("bool metadata");
            if (b > 1) c.fail(std::string(what) + ": the bool '" + name + "' holds " + std::to_string(b), size_at + 4);
        } else {
            c.skip(size, "metadata value");
        }
    }
}

// The byte size of a map OpenVDB 10 reads (math/Maps.h, each map's read()); 0 if unknown.
uint64_t linear_map_bytes(const std::string& type) {
    if (type == "AffineMap" || type == "UnitaryMap") return 128;                   // a Mat4d
    if (type == "ScaleMap" || type == "UniformScaleMap") return 5 * 24;            // five Vec3d
    if (type == "ScaleTranslateMap" || type == "UniformScaleTranslateMap") return 6 * 24;
    if (type == "TranslationMap") return 24;
    return 0;
}

// A grid's transform (math/Transform.cc, read()): the map's type name, then the map. A frustum
// map holds a box, taper and depth and a second, linear map. OpenVDB reads every grid's
// transform when it lists the grids, so every one is checked; the reader refuses a frustum on
// the grid it reads.
std::string check_transform(VdbCursor& c, const std::string& grid) {
    const uint64_t at = c.pos();
    const std::string type = c.string("transform map type", 64);
    if (type == "NonlinearFrustumMap") {
        c.skip(48 + 8 + 8, "frustum box, taper and depth");
        const uint64_t inner_at = c.pos();
        const std::string inner = c.string("frustum's second map type", 64);
        const uint64_t n = linear_map_bytes(inner);
        if (!n) c.fail("grid '" + grid + "': the frustum's second map has the unknown type '" + inner + "'", inner_at);
        c.skip(n, "frustum's second map");
        return type;
    }
    const uint64_t n = linear_map_bytes(type);
    if (!n) c.fail("grid '" + grid + "': unknown transform map type '" + type + "'", at);
    c.skip(n, "transform map");
    return type;
}

}  // namespace

VdbHeader check_vdb_structure(const std::string& path, const MetadataRegistered& registered) {
    VdbCursor c(path);
    VdbHeader h;
    if (c.value<int64_t>("magic number") != kVdbMagic) c.fail("no OpenVDB magic number", 0);
    h.file_version = c.value<uint32_t>("file version");
    if (h.file_version < kOldestVersion || h.file_version > kNewestVersion)
        c.fail("file format version " + std::to_string(h.file_version) + " (voxray reads " +
                   std::to_string(kOldestVersion) + " to " + std::to_string(kNewestVersion) +
                   "; a current OpenVDB re-saves older files)", 8);
    h.library_major = c.value<uint32_t>("library major version");
    h.library_minor = c.value<uint32_t>("library minor version");
    if (c.value<char>("grid offsets flag") == 0)
        c.fail("the file has no grid offsets (written to a pipe); voxray reads seekable files only", c.pos() - 1);
    c.skip(36, "file UUID");
    check_meta_map(c, c.size(), "file metadata", registered);
    const uint64_t count_at = c.pos();
    const int32_t grids = c.value<int32_t>("grid count");
    // A descriptor takes at least 36 bytes (three lengths and three offsets).
    if (grids < 0 || uint64_t(grids) > (c.size() - c.pos()) / 36)
        c.fail("grid count " + std::to_string(grids) + " cannot fit in the file", count_at);
    for (int32_t g = 0; g < grids; ++g) {
        VdbGridEntry e;
        const uint64_t at = c.pos();
        e.name = c.string("grid name", 1u << 16);
        e.type = c.string("grid type", 256);
        e.instance_parent = c.string("instance parent name", 1u << 16);
        int64_t pos[3] = {c.value<int64_t>("grid offset"), c.value<int64_t>("block offset"),
                                c.value<int64_t>("end offset")};
        const uint64_t after = c.pos();
        // An instance stores no tree (it shares its parent's): OpenVDB writes block offset 0.
        if (!e.instance_parent.empty() && pos[1] == 0) pos[1] = pos[2];
        if (pos[0] < int64_t(after) || pos[1] < pos[0] || pos[2] < pos[1] || uint64_t(pos[2]) > c.size())
            c.fail("grid '" + e.name + "': offsets " + std::to_string(pos[0]) + ", " + std::to_string(pos[1]) + ", " +
                       std::to_string(pos[2]) + " are not ordered within the " + std::to_string(c.size()) + "-byte file",
                   at);
        e.grid_pos = uint64_t(pos[0]);
        e.block_pos = uint64_t(pos[1]);
        e.end_pos = uint64_t(pos[2]);
        // The grid's own data starts with its compression flags, then its MetaMap and its
        // transform (io/Archive.cc, readGrid); all lie before the tree's buffers.
        c.seek(e.grid_pos, "grid data");
        e.compression = c.value<uint32_t>("grid compression flags");
        check_meta_map(c, e.block_pos, ("metadata of grid '" + e.name + "'").c_str(), registered);
        e.map_type = check_transform(c, e.name);
        e.tree_pos = c.pos();
        if (e.tree_pos > e.block_pos)
            c.fail("grid '" + e.name + "': its metadata and transform end at byte " + std::to_string(e.tree_pos) +
                       ", past its buffers' offset " + std::to_string(e.block_pos),
                   e.grid_pos);
        h.grids.push_back(std::move(e));
        c.seek(h.grids.back().end_pos, "next grid descriptor");
    }
    return h;
}

}  // namespace voxray::io
