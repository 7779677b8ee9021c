#include "data_stream.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

namespace voxray::io {
namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

std::string bytes_str(uint64_t n) { return std::to_string(n) + " bytes"; }

SourceLoc at_byte(const std::string& path, uint64_t offset) {
    SourceLoc loc;
    loc.file = path;
    loc.byte_offset = (long long)std::min<uint64_t>(offset, uint64_t(std::numeric_limits<long long>::max()));
    return loc;
}

// Skips `lines` newline-terminated lines; returns the file offset after them.
uint64_t skip_lines(std::FILE* f, const std::string& path, uint64_t start, uint64_t lines) {
    uint64_t pos = start;
    if (std::fseek(f, long(start), SEEK_SET) != 0) throw Error(at_byte(path, start), "cannot seek");
    for (uint64_t done = 0; done < lines;) {
        int c = std::fgetc(f);
        if (c == EOF)
            throw Error(at_byte(path, pos), "file ends after " + std::to_string(done) + " of " +
                                                std::to_string(lines) + " lines to skip");
        ++pos;
        if (c == '\n') ++done;
    }
    return pos;
}

void read_uncompressed(std::FILE* f, const PayloadPart& part, const PayloadSpec& spec, uint64_t start,
                       uint64_t size, std::span<std::byte> out) {
    uint64_t offset = start + part.byte_skip;
    if (part.data_at_end) {
        if (size - start < out.size())
            throw Error(at_byte(part.path, size), "data truncated: need " + bytes_str(out.size()) +
                                                      " at the end of the file, it has " + bytes_str(size - start) +
                                                      " after the header");
        offset = size - out.size();
    }
    if (offset > size || size - offset < out.size())
        throw Error(at_byte(part.path, size),
                    "data truncated: need " + bytes_str(out.size()) + " from byte " + std::to_string(offset) +
                        ", the file has only " + bytes_str(offset > size ? 0 : size - offset));
    if (!spec.allow_trailing && size - offset > out.size())
        throw Error(at_byte(part.path, offset + out.size()),
                    "file is " + bytes_str(size - offset - out.size()) + " longer than the " +
                        bytes_str(out.size()) + " of voxel data (wrong dims, type or header size?)");
    if (std::fseek(f, long(offset), SEEK_SET) != 0 || std::fread(out.data(), 1, out.size(), f) != out.size())
        throw Error(at_byte(part.path, offset), "read error");
}

class Inflater {
public:
    Inflater(std::FILE* f, const std::string& path, uint64_t start) : m_file(f), m_path(path), m_pos(start) {
        m_in.resize(size_t(1) << 18);
        if (inflateInit2(&m_zs, 15 + 32) != Z_OK) throw Error(path + ": cannot initialise zlib");
    }
    ~Inflater() { inflateEnd(&m_zs); }

    // Inflates up to out.size() bytes; returns how many were produced. Stops early only at the
    // end of the last stream in the file.
    size_t inflate_into(std::byte* out, size_t n) {
        size_t produced = 0;
        while (produced < n && !m_finished) {
            if (m_zs.avail_in == 0 && !refill()) {
                throw Error(at_byte(m_path, m_pos), "compressed data ends early (truncated file?)");
            }
            m_zs.next_out = reinterpret_cast<Bytef*>(out + produced);
            m_zs.avail_out = uInt(std::min<size_t>(n - produced, 1u << 30));
            uInt before = m_zs.avail_out;
            int ret = inflate(&m_zs, Z_NO_FLUSH);
            produced += before - m_zs.avail_out;
            if (ret == Z_STREAM_END) {
                // Another gzip member may follow (concatenated .gz files are valid gzip).
                if (m_zs.avail_in == 0) refill();
                if (m_zs.avail_in >= 2 && m_zs.next_in[0] == 0x1f && m_zs.next_in[1] == 0x8b)
                    inflateReset(&m_zs);
                else
                    m_finished = true;
            } else if (ret != Z_OK && ret != Z_BUF_ERROR) {
                throw Error(at_byte(m_path, m_pos - m_zs.avail_in),
                            std::string("corrupt compressed data: ") + (m_zs.msg ? m_zs.msg : "zlib error"));
            }
        }
        return produced;
    }
    bool finished() const { return m_finished; }

private:
    bool refill() {
        size_t got = std::fread(m_in.data(), 1, m_in.size(), m_file);
        m_pos += got;
        m_zs.next_in = reinterpret_cast<Bytef*>(m_in.data());
        m_zs.avail_in = uInt(got);
        return got > 0;
    }

    std::FILE* m_file;
    std::string m_path;
    uint64_t m_pos;
    z_stream m_zs{};
    std::vector<unsigned char> m_in;
    bool m_finished = false;
};

void read_deflate(std::FILE* f, const PayloadPart& part, uint64_t start, std::span<std::byte> out) {
    if (part.data_at_end) throw Error(part.named_at, "data at the end of the file ('-1' skip) needs raw encoding");
    Inflater z(f, part.path, start);
    std::byte scratch[1 << 14];
    for (uint64_t skipped = 0; skipped < part.byte_skip;) {
        size_t want = size_t(std::min<uint64_t>(sizeof scratch, part.byte_skip - skipped));
        size_t got = z.inflate_into(scratch, want);
        skipped += got;
        if (got < want)
            throw Error(at_byte(part.path, start), "decompressed data ends within the " +
                                                       bytes_str(part.byte_skip) + " to skip");
    }
    size_t got = z.inflate_into(out.data(), out.size());
    if (got < out.size())
        throw Error(at_byte(part.path, start), "decompressed data too short: got " + bytes_str(got) +
                                                   ", need " + bytes_str(out.size()));
    if (!z.finished() && z.inflate_into(scratch, 1) > 0)
        throw Error(at_byte(part.path, start), "decompressed data too long: more than the " +
                                                   bytes_str(out.size()) + " the header describes");
}

}  // namespace

bool host_is_big_endian() { return std::endian::native == std::endian::big; }

uint64_t checked_volume_bytes(const int64_t dims[3], VoxelType type, uint64_t memory_cap, const SourceLoc& loc) {
    uint64_t total = voxel_size(type);
    for (int a = 0; a < 3; ++a) {
        if (dims[a] <= 0)
            throw Error(loc, "size " + std::to_string(dims[a]) + " on axis " + std::to_string(a) + " must be positive");
        if (dims[a] > std::numeric_limits<int32_t>::max())
            throw Error(loc, "size " + std::to_string(dims[a]) + " on axis " + std::to_string(a) +
                                 " is larger than 2147483647");
        if (total > std::numeric_limits<uint64_t>::max() / uint64_t(dims[a]))
            throw Error(loc, "sizes " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                                 std::to_string(dims[2]) + " overflow 64 bits");
        total *= uint64_t(dims[a]);
    }
    if (total > memory_cap || total > uint64_t(std::numeric_limits<ptrdiff_t>::max()))
        throw Error(loc, std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
                             " " + voxel_type_name(type) + " voxels need " + bytes_str(total) +
                             ", more than the memory cap of " + bytes_str(memory_cap));
    return total;
}

uint64_t file_size_or_throw(const std::string& path, const SourceLoc& named_at) {
    std::error_code ec;
    auto st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) throw Error(named_at, "data file '" + path + "' does not exist");
    if (!std::filesystem::is_regular_file(st)) throw Error(named_at, "'" + path + "' is not a regular file");
    uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw Error(named_at, "cannot read the size of '" + path + "': " + ec.message());
    return size;
}

bool has_gzip_magic(const std::string& path) {
    FilePtr f(std::fopen(path.c_str(), "rb"));
    unsigned char m[2] = {0, 0};
    return f && std::fread(m, 1, 2, f.get()) == 2 && m[0] == 0x1f && m[1] == 0x8b;
}

void swap_bytes(std::span<std::byte> data, size_t element_size) {
    if (element_size <= 1) return;
    for (size_t i = 0; i + element_size <= data.size(); i += element_size)
        std::reverse(data.begin() + ptrdiff_t(i), data.begin() + ptrdiff_t(i + element_size));
}

void check_payload_fits(const PayloadSpec& spec, uint64_t bytes) {
    if (spec.parts.empty()) return;
    const uint64_t share = bytes / spec.parts.size();
    for (const PayloadPart& part : spec.parts) {
        uint64_t size = file_size_or_throw(part.path, part.named_at);
        // Every skipped line is at least one byte.
        uint64_t start = part.offset + part.line_skip;
        if (start > size || start < part.offset)
            throw Error(at_byte(part.path, size), "data truncated: the file ends before its data starts");
        uint64_t avail = size - start;
        Compression c = spec.compression;
        if (c == Compression::automatic) c = has_gzip_magic(part.path) ? Compression::deflate : Compression::none;
        if (c == Compression::none) {
            uint64_t need = share + (part.data_at_end ? 0 : part.byte_skip);
            if (need < share || avail < need)
                throw Error(at_byte(part.path, size), "data truncated: need " + bytes_str(need) +
                                                          " after byte " + std::to_string(start) + ", the file has " +
                                                          bytes_str(avail));
        } else {
            constexpr uint64_t kMaxRatio = 1032;
            uint64_t need = share + part.byte_skip;
            if (need >= share && avail < (uint64_t(1) << 50) && avail * kMaxRatio + 4096 < need)
                throw Error(at_byte(part.path, size), "decompressed data too short: " + bytes_str(avail) +
                                                          " of compressed data cannot hold " + bytes_str(need));
        }
    }
}

void read_payload(const PayloadSpec& spec, std::span<std::byte> out) {
    const size_t parts = spec.parts.size();
    if (parts == 0 || out.size() % parts != 0 || (out.size() / parts) % spec.element_size != 0)
        throw Error(parts ? spec.parts[0].named_at : SourceLoc{},
                    "the data cannot be split evenly over " + std::to_string(parts) + " data files");
    const size_t share = out.size() / parts;
    for (size_t p = 0; p < parts; ++p) {
        const PayloadPart& part = spec.parts[p];
        uint64_t size = file_size_or_throw(part.path, part.named_at);
        FilePtr f(std::fopen(part.path.c_str(), "rb"));
        if (!f) throw Error(part.named_at, "cannot open data file '" + part.path + "'");
        if (part.offset > size)
            throw Error(at_byte(part.path, size), "data truncated: the file ends before its data starts");
        uint64_t start = skip_lines(f.get(), part.path, part.offset, part.line_skip);
        std::span<std::byte> dst = out.subspan(p * share, share);
        Compression c = spec.compression;
        if (c == Compression::automatic) {
            unsigned char m[2] = {0, 0};
            size_t got = std::fread(m, 1, 2, f.get());
            c = (got == 2 && m[0] == 0x1f && m[1] == 0x8b) ? Compression::deflate : Compression::none;
            std::fseek(f.get(), long(start), SEEK_SET);
        }
        if (c == Compression::none)
            read_uncompressed(f.get(), part, spec, start, size, dst);
        else
            read_deflate(f.get(), part, start, dst);
    }
    if (spec.swap_bytes) swap_bytes(out, spec.element_size);
}

}  // namespace voxray::io
