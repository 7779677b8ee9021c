// A structural walk over a DICOM Part 10 file before GDCM sees it. Debian's GDCM is built with
// assertions on, and a malformed element header (an unknown VR, a length past the end, items
// that do not nest) aborts the process inside gdcm::Reader instead of returning false -- the
// fuzzer finds such files within seconds. So every element header is checked here first: the
// preamble, the meta group and the transfer syntax, then each element's tag order, VR and
// length against the bytes that remain, and sequences/items/encapsulated fragments nesting
// properly (depth-limited). Values are skipped, not read: the walk costs one read per header.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <string>

#include "dicom_internal.h"

namespace voxray::io {
namespace {

constexpr uint32_t kUndefined = 0xFFFFFFFFu;
constexpr int kMaxDepth = 16;

class Walker {
public:
    Walker(const std::string& file) : m_file(file), m_in(file, std::ios::binary) {
        m_in.seekg(0, std::ios::end);
        m_size = uint64_t(m_in.tellg());
        m_in.seekg(0);
    }

    [[noreturn]] void fail(uint64_t at, const std::string& what) const {
        throw Error(SourceLoc{m_file, 0, 0, (long long)at}, what);
    }

    void read(uint64_t at, void* out, size_t n) {
        if (at + n > m_size) fail(at, "truncated: the file ends inside an element header");
        m_in.seekg(std::streamoff(at));
        m_in.read(static_cast<char*>(out), std::streamsize(n));
        if (!m_in) fail(at, "cannot read");
    }
    uint16_t u16(uint64_t at) {
        unsigned char b[2];
        read(at, b, 2);
        return uint16_t(b[0] | (b[1] << 8));
    }
    uint32_t u32(uint64_t at) {
        unsigned char b[4];
        read(at, b, 4);
        return uint32_t(b[0]) | (uint32_t(b[1]) << 8) | (uint32_t(b[2]) << 16) | (uint32_t(b[3]) << 24);
    }

    static std::string tag_str(uint16_t g, uint16_t e) {
        char b[16];
        std::snprintf(b, sizeof b, "(%04X,%04X)", g, e);
        return b;
    }

    static bool long_length_vr(const char vr[2]) {
        static const std::set<std::string> k = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "UC", "UN", "UR", "UT"};
        return k.count(std::string(vr, 2)) != 0;
    }
    static bool known_vr(const char vr[2]) {
        static const std::set<std::string> k = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO",
                                                "LT", "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ",
                                                "SS", "ST", "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};
        return k.count(std::string(vr, 2)) != 0;
    }

    // One element header at `pos`: tag, VR (explicit), value length and where the value starts.
    struct Header {
        uint16_t group = 0, element = 0;
        char vr[2] = {0, 0};
        uint32_t length = 0;
        uint64_t value = 0;
    };
    Header header(uint64_t pos, bool explicit_vr) {
        Header h;
        h.group = u16(pos), h.element = u16(pos + 2);
        if (h.group == 0xFFFE) {  // item and delimiters have no VR in any syntax
            h.length = u32(pos + 4);
            h.value = pos + 8;
            return h;
        }
        if (!explicit_vr) {
            h.length = u32(pos + 4);
            h.value = pos + 8;
            return h;
        }
        read(pos + 4, h.vr, 2);
        if (!known_vr(h.vr))
            fail(pos, "element " + tag_str(h.group, h.element) + " has an unknown VR '" + printable(h.vr) + "'");
        if (long_length_vr(h.vr)) {
            h.length = u32(pos + 8);
            h.value = pos + 12;
        } else {
            h.length = u16(pos + 6);
            h.value = pos + 8;
        }
        return h;
    }
    static std::string printable(const char vr[2]) {
        std::string s;
        for (int i = 0; i < 2; ++i) s += (vr[i] >= 32 && vr[i] < 127) ? vr[i] : '?';
        return s;
    }

    // Elements from `pos` to `end`; with `until_item_end`, stops after (FFFE,E00D). Returns the
    // position after the last element.
    uint64_t data_set(uint64_t pos, uint64_t end, bool explicit_vr, int depth, bool until_item_end) {
        if (depth > kMaxDepth) fail(pos, "sequences nested deeper than " + std::to_string(kMaxDepth));
        uint32_t last = 0;
        bool first = true;
        while (pos < end) {
            const Header h = header(pos, explicit_vr);
            if (h.group == 0xFFFE) {
                if (until_item_end && h.element == 0xE00D) return h.value;
                fail(pos, "unexpected " + tag_str(h.group, h.element) + " inside a data set");
            }
            const uint32_t tag = (uint32_t(h.group) << 16) | h.element;
            if (!first && tag <= last)
                fail(pos, "element " + tag_str(h.group, h.element) + " is out of order (after " +
                              tag_str(uint16_t(last >> 16), uint16_t(last)) + ")");
            first = false, last = tag;
            const bool sq = explicit_vr ? std::memcmp(h.vr, "SQ", 2) == 0 : false;
            if (h.length == kUndefined) {
                const bool pixels = h.group == 0x7FE0 && h.element == 0x0010;
                if (explicit_vr && !sq && !pixels && std::memcmp(h.vr, "UN", 2) != 0)
                    fail(pos, "element " + tag_str(h.group, h.element) + " has an undefined length but VR " +
                                  printable(h.vr));
                pos = pixels ? fragments(h.value, end) : items(h.value, end, explicit_vr, depth + 1, kUndefined);
                continue;
            }
            if (h.value + h.length > end)
                fail(pos, "truncated: element " + tag_str(h.group, h.element) + " needs " + std::to_string(h.length) +
                              " bytes from byte " + std::to_string(h.value) + ", the data ends at byte " +
                              std::to_string(end));
            if (sq) items(h.value, h.value + h.length, explicit_vr, depth + 1, h.length);
            pos = h.value + h.length;
        }
        if (until_item_end) fail(pos, "an item of undefined length has no item delimiter (FFFE,E00D)");
        return pos;
    }

    // Items of a sequence from `pos`: up to `end` (defined length) or to (FFFE,E0DD).
    uint64_t items(uint64_t pos, uint64_t end, bool explicit_vr, int depth, uint32_t length) {
        while (pos < end) {
            const Header h = header(pos, explicit_vr);
            if (h.group != 0xFFFE) fail(pos, "expected an item (FFFE,E000), found " + tag_str(h.group, h.element));
            if (h.element == 0xE0DD) {
                if (length != kUndefined) fail(pos, "sequence delimiter (FFFE,E0DD) in a sequence of defined length");
                return h.value;
            }
            if (h.element != 0xE000) fail(pos, "expected an item (FFFE,E000), found " + tag_str(h.group, h.element));
            if (h.length == kUndefined) {
                pos = data_set(h.value, end, explicit_vr, depth, true);
            } else {
                if (h.value + h.length > end) fail(pos, "truncated: an item runs past the end of its sequence");
                data_set(h.value, h.value + h.length, explicit_vr, depth, false);
                pos = h.value + h.length;
            }
        }
        if (length == kUndefined) fail(pos, "truncated: a sequence of undefined length has no delimiter (FFFE,E0DD)");
        return pos;
    }

    // Encapsulated pixel data: fragments of defined length, then (FFFE,E0DD).
    uint64_t fragments(uint64_t pos, uint64_t end) {
        while (pos < end) {
            const uint16_t g = u16(pos), e = u16(pos + 2);
            const uint32_t n = u32(pos + 4);
            if (g == 0xFFFE && e == 0xE0DD) return pos + 8;
            if (g != 0xFFFE || e != 0xE000) fail(pos, "expected a pixel data fragment (FFFE,E000), found " + tag_str(g, e));
            if (n == kUndefined || pos + 8 + n > end) fail(pos, "truncated: a pixel data fragment runs past the end of the file");
            pos += 8 + n;
        }
        fail(pos, "truncated: encapsulated pixel data has no sequence delimiter (FFFE,E0DD)");
    }

    void walk() {
        if (m_size < 132) fail(0, "too short for a DICOM file (no 128-byte preamble and \"DICM\")");
        char magic[4];
        read(128, magic, 4);
        if (std::memcmp(magic, "DICM", 4) != 0) fail(128, "no \"DICM\" at byte 128 (not a DICOM Part 10 file)");
        // The meta group: explicit VR little endian, group 0002 only.
        uint64_t pos = 132;
        std::string syntax;
        while (pos + 8 <= m_size && u16(pos) == 0x0002) {
            const Header h = header(pos, true);
            if (h.length == kUndefined || h.value + h.length > m_size)
                fail(pos, "truncated: meta element " + tag_str(h.group, h.element) + " runs past the end of the file");
            if (h.element == 0x0010) {
                if (h.length > 64) fail(pos, "TransferSyntaxUID (0002,0010) is longer than 64 bytes");
                syntax.resize(h.length);
                read(h.value, syntax.data(), h.length);
                while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' ')) syntax.pop_back();
            }
            pos = h.value + h.length;
        }
        if (syntax.empty()) fail(132, "TransferSyntaxUID (0002,0010) is missing from the meta group");
        // A UID is digits and dots; GDCM asserts on some other values (a fuzzer's
        // "1.NRR2.8D0004\ntype40" aborted inside FileMetaInformation::Read).
        if (syntax.find_first_not_of("0123456789.") != std::string::npos)
            fail(132, "TransferSyntaxUID (0002,0010) is not a UID (only digits and dots): \"" + syntax + "\"");
        if (syntax == "1.2.840.10008.1.2.2")
            fail(132, "the retired Explicit VR Big Endian transfer syntax is not supported (convert with gdcmconv --raw)");
        if (syntax == "1.2.840.10008.1.2.1.99")
            fail(132, "the Deflated Explicit VR Little Endian transfer syntax is not supported (convert with gdcmconv --raw)");
        data_set(pos, m_size, syntax != "1.2.840.10008.1.2", 0, false);
    }

private:
    std::string m_file;
    std::ifstream m_in;
    uint64_t m_size = 0;
};

}  // namespace

void check_dicom_structure(const std::string& file) {
    Walker w(file);
    w.walk();
}

}  // namespace voxray::io
