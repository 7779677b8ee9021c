// Walks a float or double grid's tree the way OpenVDB 10 reads it, before OpenVDB does
// (vdb_header.h, check_vdb_tree). OpenVDB's tree reader trusts the file: a leaf chunk's stated
// byte count is copied into a fixed 2 KiB buffer (io/Compression.cc, bloscFromStream: the heap
// overflow tests/data/malformed-vdb/fuzz-blosc-from-stream-overflow.vdb reproduced), compressed
// sizes are allocated as read,
// and a mask that disagrees with its node's stated value count puts the reader out of step
// with the file. So every size OpenVDB will use is computed here from the masks and compared
// with what the file states; where OpenVDB would tolerate an inconsistency (a root entry out
// of order, a duplicate coordinate, a leaf mask in the buffers section that disagrees with the
// topology's on the count of active values) this check refuses it, so that what OpenVDB reads
// is exactly what was checked.
//
// Layout, file version >= 222 (tree/RootNode.h, InternalNode.h, LeafNode.h; io/Compression.h):
//   topology: int32 buffer count; root background; uint32 tile count, child count; tiles
//             (coord, value, active byte); children (coord, then the node). A 5-level node:
//             child mask, value mask, its 32^3 values compressed, then each child (4-level
//             node, likewise with 16^3 values); a leaf: its value mask.
//   buffers:  per leaf, in the same order: its value mask again, its 8^3 values compressed.
//   compressed values of N: a metadata byte 0..6; 0, 1 or 2 inactive values; a selection mask
//             (N bits) for 3..5; then the active values only (grid flag "active mask" and
//             metadata != 6) or all N, as half floats for a _HalfFloat grid, each chunk raw or
//             as int64 size + zip or blosc data.
#include <bit>
#include <cstring>
#include <vector>

#include "vdb_cursor.h"
#include "vdb_header.h"

namespace voxray::io {
namespace {

constexpr uint32_t kZip = 0x1, kActiveMask = 0x2, kBlosc = 0x4;
constexpr int kLeafLog2 = 3, kLowerLog2 = 4, kUpperLog2 = 5;
constexpr int64_t kRootChildSpan = int64_t(1) << (kLeafLog2 + kLowerLog2 + kUpperLog2);  // 4096 voxels
constexpr int64_t kCoordLimit = int64_t(1) << 30;  // far beyond any real grid; keeps node bounds in int32

// OpenVDB's node masks: 2^(3*log2dim) bits in uint64 words.
struct Mask {
    std::vector<uint64_t> words;
    explicit Mask(int log2dim = 0) : words(std::max<size_t>(1, (size_t(1) << (3 * log2dim)) / 64)) {}
    size_t bits() const { return words.size() * 64; }
    bool on(size_t i) const { return (words[i / 64] >> (i % 64)) & 1; }
    uint64_t count_on() const {
        uint64_t n = 0;
        for (uint64_t w : words) n += uint64_t(std::popcount(w));
        return n;
    }
};

struct Coord3 {
    int32_t v[3];
    bool operator<(const Coord3& o) const {
        for (int a = 0; a < 3; ++a)
            if (v[a] != o.v[a]) return v[a] < o.v[a];
        return false;
    }
    std::string text() const { return std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]); }
};

class TreeWalk {
public:
    TreeWalk(VdbCursor& c, const VdbGridEntry& grid, uint32_t value_bytes, bool half)
        : m_c(c), m_grid(grid), m_value_bytes(value_bytes), m_stored_bytes(half ? 2 : value_bytes), m_half(half) {}

    void topology() {
        m_c.skip(4, "tree buffer count");
        m_c.skip(m_value_bytes, "background value");
        const uint64_t counts_at = m_c.pos();
        const uint32_t tiles = m_c.value<uint32_t>("root tile count");
        const uint32_t children = m_c.value<uint32_t>("root child count");
        const uint64_t tile_bytes = 12 + m_value_bytes + 1, child_bytes = 12 + 2 * 4096 + 1;
        if (tiles > m_c.left() / tile_bytes || children > (m_c.left() - tiles * tile_bytes) / child_bytes)
            fail("the root claims " + std::to_string(tiles) + " tiles and " + std::to_string(children) +
                     " children, more than the file holds",
                 counts_at);
        std::vector<Coord3> tile_coords;
        tile_coords.reserve(tiles);
        for (uint32_t t = 0; t < tiles; ++t) {
            tile_coords.push_back(root_coord("root tile", tile_coords.empty() ? nullptr : &tile_coords.back()));
            m_c.skip(m_value_bytes, "root tile value");
            const uint64_t at = m_c.pos();
            if (m_c.value<uint8_t>("root tile active flag") > 1) fail("a root tile's active flag is not 0 or 1", at);
        }
        Coord3 previous{};
        for (uint32_t n = 0; n < children; ++n) {
            const uint64_t at = m_c.pos();
            const Coord3 o = root_coord("root child", n ? &previous : nullptr);
            if (std::binary_search(tile_coords.begin(), tile_coords.end(), o))
                fail("a root child at " + o.text() + " where the root also has a tile", at);
            previous = o;
            internal_topology(kUpperLog2);
        }
    }

    // The buffers follow the topology in the file; OpenVDB reads them in the same order.
    // A seekable stream (io::File) skips the buffers' copy of the mask and uses the topology's;
    // the sizes depend only on its count of active values, which both copies must agree on.
    void buffers() {
        for (const uint16_t topology_count : m_leaf_active) {
            const uint64_t at = m_c.pos();
            Mask mask(kLeafLog2);
            m_c.bytes(mask.words.data(), mask.words.size() * 8, "leaf value mask");
            if (mask.count_on() != topology_count)
                fail("a leaf's value mask in the buffers has " + std::to_string(mask.count_on()) +
                         " active values, its topology " + std::to_string(topology_count),
                     at);
            compressed_values(mask.bits(), mask.count_on(), "leaf values");
        }
    }

    // The memory the nodes take once read (NodeUnion slots of 8 bytes, leaf buffers, masks).
    uint64_t memory_bytes() const {
        return m_nodes[kUpperLog2] * ((uint64_t(1) << 15) * 8 + 2 * 4096) +
               m_nodes[kLowerLog2] * ((uint64_t(1) << 12) * 8 + 2 * 512) +
               uint64_t(m_leaf_active.size()) * (512 * uint64_t(m_value_bytes) + 64 + 64);
    }

private:
    [[noreturn]] void fail(const std::string& what, uint64_t at) const {
        m_c.fail("grid '" + m_grid.name + "': " + what, at);
    }

    // A root entry's origin: aligned to a root child's span, within +-2^30, and after `previous`
    // (OpenVDB writes them in its map's order; it would read buffers in that order regardless).
    Coord3 root_coord(const char* what, const Coord3* previous) {
        const uint64_t at = m_c.pos();
        Coord3 o;
        m_c.bytes(o.v, sizeof o.v, what);
        for (int a = 0; a < 3; ++a)
            if (o.v[a] % kRootChildSpan != 0 || o.v[a] < -kCoordLimit || o.v[a] > kCoordLimit)
                fail(std::string(what) + " at " + o.text() + " is not a multiple of 4096 within +-2^30", at);
        if (previous && !(*previous < o))
            fail(std::string(what) + " at " + o.text() + " is not after the previous one at " + previous->text(), at);
        return o;
    }

    void internal_topology(int log2dim) {
        ++m_nodes[log2dim];
        Mask children(log2dim), values(log2dim);
        m_c.bytes(children.words.data(), children.words.size() * 8, "node child mask");
        m_c.bytes(values.words.data(), values.words.size() * 8, "node value mask");
        compressed_values(values.bits(), values.count_on(), "node tile values");
        for (size_t i = 0; i < children.bits(); ++i) {
            if (!children.on(i)) continue;
            if (log2dim == kUpperLog2) {
                internal_topology(kLowerLog2);
            } else {
                Mask leaf(kLeafLog2);
                m_c.bytes(leaf.words.data(), leaf.words.size() * 8, "leaf value mask");
                m_leaf_active.push_back(uint16_t(leaf.count_on()));
            }
        }
    }

    // io::readCompressedValues for n values of which the node's value mask has `active` on.
    void compressed_values(uint64_t n, uint64_t active, const char* what) {
        const uint64_t at = m_c.pos();
        const uint8_t meta = m_c.value<uint8_t>("per-node compression metadata");
        if (meta > 6) fail(std::string(what) + ": per-node compression metadata " + std::to_string(meta) + " (0 to 6 exist)", at);
        if (meta == 2 || meta == 4 || meta == 5) m_c.skip(m_value_bytes, "inactive value");
        if (meta == 5) m_c.skip(m_value_bytes, "second inactive value");
        if (meta == 3 || meta == 4 || meta == 5) m_c.skip(n / 8, "inactive value selection mask");
        const uint64_t count = (m_grid.compression & kActiveMask) && meta != 6 ? active : n;
        if (m_half && count == 0) return;  // HalfReader reads nothing for no values
        chunk(count * m_stored_bytes, what);
    }

    // io::readData: raw, or an int64 size then zip or blosc data (a size <= 0 is -(raw bytes)).
    void chunk(uint64_t bytes, const char* what) {
        if (!(m_grid.compression & (kZip | kBlosc))) {
            m_c.skip(bytes, what);
            return;
        }
        const uint64_t at = m_c.pos();
        const int64_t size = m_c.value<int64_t>("compressed chunk size");
        if (size <= 0) {
            if (size == INT64_MIN || uint64_t(-size) != bytes)
                fail(std::string(what) + ": an uncompressed chunk of " + std::to_string(size == INT64_MIN ? 0 : -size) +
                         " bytes where the node's masks call for " + std::to_string(bytes),
                     at);
            m_c.skip(bytes, what);
            return;
        }
        if (uint64_t(size) > m_c.left())
            fail(std::string(what) + ": a compressed chunk of " + std::to_string(size) + " bytes, " +
                     std::to_string(m_c.left()) + " left in the file",
                 at);
        if (!(m_grid.compression & kBlosc)) {  // zlib's uncompress is told both sizes
            m_c.skip(uint64_t(size), what);
            return;
        }
        // Blosc's header (16 bytes: versions, flags, type size, then uint32 uncompressed bytes,
        // block size and compressed bytes) is what blosc_decompress trusts; OpenVDB 10 passes
        // it the chunk without its length.
        uint8_t header[16];
        if (size < 16) fail(std::string(what) + ": a blosc chunk of " + std::to_string(size) + " bytes (16 is its header)", at);
        m_c.bytes(header, 16, "blosc header");
        uint32_t nbytes, blocksize, cbytes;
        std::memcpy(&nbytes, header + 4, 4);
        std::memcpy(&blocksize, header + 8, 4);
        std::memcpy(&cbytes, header + 12, 4);
        if (cbytes != uint64_t(size) || nbytes != bytes || (nbytes > 0 && (blocksize == 0 || blocksize > nbytes)))
            fail(std::string(what) + ": a blosc chunk of " + std::to_string(size) + " bytes whose header says " +
                     std::to_string(cbytes) + " compressed, " + std::to_string(nbytes) + " uncompressed in blocks of " +
                     std::to_string(blocksize) + " where the node's masks call for " + std::to_string(bytes),
                 at);
        m_c.skip(uint64_t(size) - 16, what);
    }

    VdbCursor& m_c;
    const VdbGridEntry& m_grid;
    const uint32_t m_value_bytes, m_stored_bytes;
    const bool m_half;
    uint64_t m_nodes[kUpperLog2 + 1] = {};
    std::vector<uint16_t> m_leaf_active;  // active values per leaf, in file order (the buffers' order)
};

// The name OpenVDB gives the caller: a unique name is "name\x1e[n]" for duplicates.
std::string plain_name(const std::string& unique) { return unique.substr(0, unique.find('\x1e')); }

const VdbGridEntry& tree_owner(const std::string& path, const VdbHeader& h, const VdbGridEntry& e) {
    if (e.instance_parent.empty()) return e;
    for (const VdbGridEntry& p : h.grids)
        if (p.name == e.instance_parent && p.instance_parent.empty()) return p;
    throw Error(path + ": grid '" + e.name + "' is an instance of '" + e.instance_parent +
                "', which the file does not hold (not a valid OpenVDB file)");
}

void check_one_tree(const std::string& path, const VdbGridEntry& g, uint64_t memory_cap) {
    std::string base = g.type;
    const std::string half_suffix = "_HalfFloat";
    const bool half = base.size() > half_suffix.size() && base.ends_with(half_suffix);
    if (half) base.resize(base.size() - half_suffix.size());
    const uint32_t value_bytes = base == "Tree_float_5_4_3" ? 4 : base == "Tree_double_5_4_3" ? 8 : 0;
    if (!value_bytes)
        throw Error(path + ": grid '" + g.name + "' has the tree type '" + g.type +
                    "'; voxray reads Tree_float_5_4_3 and Tree_double_5_4_3 (optionally _HalfFloat)");
    VdbCursor c(path);
    c.seek(g.tree_pos, "tree");
    TreeWalk walk(c, g, value_bytes, half);
    walk.topology();
    if (c.pos() != g.block_pos)
        c.fail("grid '" + g.name + "': its tree's topology ends at byte " + std::to_string(c.pos()) +
                   ", not where its buffers start (" + std::to_string(g.block_pos) + ")",
               c.pos());
    walk.buffers();
    if (c.pos() > g.end_pos)
        c.fail("grid '" + g.name + "': its buffers end at byte " + std::to_string(c.pos()) + ", past the grid's end (" +
                   std::to_string(g.end_pos) + ")",
               c.pos());
    // The tree is read in full before the dense copy is made: its nodes count against the cap,
    // beyond the skeleton any small grid has (one 5-level node alone takes 264 KiB).
    constexpr uint64_t kSkeletonAllowance = uint64_t(16) << 20;
    if (walk.memory_bytes() > memory_cap + kSkeletonAllowance)
        throw Error(path + ": grid '" + g.name + "': its tree would take " + std::to_string(walk.memory_bytes() >> 20) +
                    " MiB in memory, more than the memory cap of " + std::to_string(memory_cap >> 20) +
                    " MiB (+16 MiB for the tree's skeleton)");
}

}  // namespace

void check_vdb_tree(const std::string& path, const VdbHeader& header, const std::string& name, uint64_t memory_cap_bytes) {
    bool found = false;
    for (const VdbGridEntry& e : header.grids) {
        if (e.name != name && plain_name(e.name) != name) continue;
        found = true;
        check_one_tree(path, tree_owner(path, header, e), memory_cap_bytes);
    }
    if (!found) throw Error(path + ": no grid named '" + name + "' in the file's descriptors");
}

}  // namespace voxray::io
