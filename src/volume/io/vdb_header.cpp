// Hand check of an OpenVDB file's layout (vdb_header.h), following io/Archive.cc and
// io/File.cc of OpenVDB 10: header, file MetaMap, grid count, then per grid a descriptor
// (name, type, instance parent, three int64 offsets) whose end offset is where the next
// descriptor starts.
#include "vdb_header.h"

#include <cstring>
#include <fstream>

#include "voxray/core/error.h"

namespace voxray::io {
namespace {

constexpr int64_t kVdbMagic = 0x56444220;         // " BDV" little-endian
constexpr uint32_t kOldestVersion = 216;          // grid instancing: the descriptor layout we know
constexpr uint32_t kNewestVersion = 224;          // OpenVDB 10's OPENVDB_FILE_VERSION
constexpr uint32_t kSelectiveCompression = 220;   // a file-wide compression flag, until 222
constexpr uint32_t kNodeMaskCompression = 222;

// A bounded reader over the file: every read checks the remaining bytes first.
class Cursor {
public:
    Cursor(const std::string& path) : m_path(path), m_in(path, std::ios::binary) {
        if (!m_in) throw Error(path + ": cannot open");
        m_in.seekg(0, std::ios::end);
        m_size = uint64_t(m_in.tellg());
        m_in.seekg(0);
    }
    uint64_t size() const { return m_size; }
    uint64_t pos() const { return m_pos; }
    [[noreturn]] void fail(const std::string& what, uint64_t at) const {
        throw Error(SourceLoc{m_path, 0, 0, (long long)at}, what + " (not a valid OpenVDB file)");
    }
    void seek(uint64_t p, const char* what) {
        if (p > m_size) fail(std::string(what) + " offset " + std::to_string(p) + " is past the end of the " +
                                 std::to_string(m_size) + "-byte file", m_pos);
        m_pos = p;
        m_in.clear();
        m_in.seekg(std::streamoff(p));
    }
    void bytes(void* out, uint64_t n, const char* what) {
        if (n > m_size - m_pos)
            fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
                     std::to_string(m_size - m_pos) + " left", m_pos);
        if (n && !m_in.read(static_cast<char*>(out), std::streamsize(n))) fail(std::string("cannot read ") + what, m_pos);
        m_pos += n;
    }
    void skip(uint64_t n, const char* what) {
        if (n > m_size - m_pos)
            fail(std::string("truncated: ") + what + " of " + std::to_string(n) + " bytes, " +
                     std::to_string(m_size - m_pos) + " left", m_pos);
        seek(m_pos + n, what);
    }
    template <class T> T value(const char* what) {
        T v;
        bytes(&v, sizeof v, what);
        return v;
    }
    // OpenVDB strings: a uint32 length, then the characters.
    std::string string(const char* what, uint64_t max_len = 1u << 20) {
        const uint64_t at = m_pos;
        const uint32_t n = value<uint32_t>(what);
        if (n > max_len) fail(std::string(what) + " claims " + std::to_string(n) + " characters", at);
        std::string s(std::min<uint64_t>(n, m_size - m_pos), '\0');
        bytes(s.data(), n, what);
        return s;
    }

private:
    std::string m_path;
    std::ifstream m_in;
    uint64_t m_size = 0, m_pos = 0;
};

// A MetaMap: int32 count, then per entry its name, type name and a uint32-sized value.
void check_meta_map(Cursor& c, uint64_t limit, const char* what) {
    const uint64_t at = c.pos();
    const int32_t count = c.value<int32_t>(what);
    // Each entry takes at least 12 bytes (three lengths).
    if (count < 0 || uint64_t(count) > (limit - std::min(limit, c.pos())) / 12)
        c.fail(std::string(what) + ": " + std::to_string(count) + " entries cannot fit", at);
    for (int32_t i = 0; i < count; ++i) {
        c.string("metadata name", 1u << 16);
        c.string("metadata type name", 256);
        const uint32_t size = c.value<uint32_t>("metadata value size");
        if (c.pos() + size > limit) c.fail(std::string(what) + ": a value of " + std::to_string(size) + " bytes overruns it", c.pos());
        c.skip(size, "metadata value");
    }
}

}  // namespace

VdbHeader check_vdb_structure(const std::string& path) {
    Cursor c(path);
    VdbHeader h;
    if (c.value<int64_t>("magic number") != kVdbMagic) c.fail("no OpenVDB magic number", 0);
    h.file_version = c.value<uint32_t>("file version");
    if (h.file_version < kOldestVersion || h.file_version > kNewestVersion)
        c.fail("file format version " + std::to_string(h.file_version) + " (this OpenVDB reads " +
                   std::to_string(kOldestVersion) + " to " + std::to_string(kNewestVersion) + ")", 8);
    h.library_major = c.value<uint32_t>("library major version");
    h.library_minor = c.value<uint32_t>("library minor version");
    if (c.value<char>("grid offsets flag") == 0)
        c.fail("the file has no grid offsets (written to a pipe); voxray reads seekable files only", c.pos() - 1);
    if (h.file_version >= kSelectiveCompression && h.file_version < kNodeMaskCompression)
        c.skip(1, "compression flag");
    c.skip(36, "file UUID");
    check_meta_map(c, c.size(), "file metadata");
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
        c.string("instance parent name", 1u << 16);
        const int64_t pos[3] = {c.value<int64_t>("grid offset"), c.value<int64_t>("block offset"),
                                c.value<int64_t>("end offset")};
        const uint64_t after = c.pos();
        if (pos[0] < int64_t(after) || pos[1] < pos[0] || pos[2] < pos[1] || uint64_t(pos[2]) > c.size())
            c.fail("grid '" + e.name + "': offsets " + std::to_string(pos[0]) + ", " + std::to_string(pos[1]) + ", " +
                       std::to_string(pos[2]) + " are not ordered within the " + std::to_string(c.size()) + "-byte file",
                   at);
        e.grid_pos = uint64_t(pos[0]);
        e.block_pos = uint64_t(pos[1]);
        e.end_pos = uint64_t(pos[2]);
        // The grid's own data starts with its compression flags (file version >= 222), then its
        // MetaMap; both must lie before the tree's buffers.
        c.seek(e.grid_pos, "grid data");
        if (h.file_version >= kNodeMaskCompression) c.skip(4, "grid compression flags");
        check_meta_map(c, e.block_pos, ("metadata of grid '" + e.name + "'").c_str());
        h.grids.push_back(std::move(e));
        c.seek(h.grids.back().end_pos, "next grid descriptor");
    }
    return h;
}

}  // namespace voxray::io
