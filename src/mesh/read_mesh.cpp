// Mesh files by content: gzip is unwrapped (bounded), then the first bytes decide the format.
// The extension is never trusted, since ".stl" covers two formats and exporters mislabel both.
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "mesh_readers.h"

namespace voxray {

const char* mesh_format_name(MeshFormat f) {
    switch (f) {
        case MeshFormat::stl_binary: return "binary STL";
        case MeshFormat::stl_ascii: return "ASCII STL";
        case MeshFormat::obj: return "OBJ";
        case MeshFormat::ply_ascii: return "ASCII PLY";
        case MeshFormat::ply_binary: return "binary PLY";
        case MeshFormat::threemf: return "3MF";
    }
    return "?";
}

namespace mesh_io {

void check_memory(uint64_t bytes, const MeshReadOptions& options, const SourceLoc& loc, const std::string& what) {
    if (bytes > uint64_t(std::numeric_limits<ptrdiff_t>::max()) / 2 ||
        (options.max_memory_bytes != 0 && bytes > options.max_memory_bytes))
        throw Error(loc, what + " need " + std::to_string(bytes) + " bytes, more than the memory limit of " +
                             std::to_string(options.max_memory_bytes) + " bytes");
}

bool parse_number(std::string_view word, double& value) {
    if (word.empty()) return false;
    if (word[0] == '+') word.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ptr != word.data() + word.size() || word.empty()) return false;
    if (ec == std::errc::result_out_of_range) {
        const std::string copy(word);
        value = std::strtod(copy.c_str(), nullptr);  // +-HUGE_VAL on overflow, 0 or denormal below
    } else if (ec != std::errc()) {
        return false;
    }
    return true;
}

float coordinate_as_float(double v, const SourceLoc& loc) {
    if (std::isfinite(v) && std::fabs(v) > double(std::numeric_limits<float>::max())) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        throw Error(loc, std::string("coordinate ") + text + " is beyond the range of a 32-bit float");
    }
    return float(v);
}

uint32_t VertexMerger::add(const Vec3f& p) {
    std::array<uint32_t, 3> key;
    for (int a = 0; a < 3; ++a) {
        float v = p[a] == 0.0f ? 0.0f : p[a];  // -0 and +0 are one point
        std::memcpy(&key[size_t(a)], &v, 4);
    }
    auto [it, inserted] = m_index.try_emplace(key, uint32_t(m_mesh.positions.size()));
    if (inserted) m_mesh.positions.push_back(p);
    return it->second;
}

}  // namespace mesh_io

namespace {

using namespace mesh_io;

bool has_gzip_magic(std::string_view b) { return b.size() >= 2 && uint8_t(b[0]) == 0x1f && uint8_t(b[1]) == 0x8b; }

// Decompressed size bound when the options set none: far above any mesh we can trace, far below
// what a gzip bomb would ask for.
constexpr uint64_t kDefaultGzipLimit = uint64_t(4) << 30;

std::string gunzip(std::string_view in, const std::string& name, const MeshReadOptions& options) {
    const uint64_t limit = options.max_memory_bytes ? options.max_memory_bytes : kDefaultGzipLimit;
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) throw Error(name + ": cannot initialise zlib");
    std::unique_ptr<z_stream, int (*)(z_stream*)> guard(&zs, inflateEnd);
    std::string out;
    size_t pos = 0;
    char buf[1 << 16];
    for (;;) {
        zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + pos));
        zs.avail_in = uInt(std::min<size_t>(in.size() - pos, 1u << 30));
        zs.next_out = reinterpret_cast<Bytef*>(buf);
        zs.avail_out = sizeof buf;
        int ret = inflate(&zs, Z_NO_FLUSH);
        size_t consumed = size_t(reinterpret_cast<const char*>(zs.next_in) - (in.data() + pos));
        pos += consumed;
        size_t produced = sizeof buf - zs.avail_out;
        if (out.size() + produced > limit)
            throw Error(at_byte(name, pos), "gzip data expands to more than " + std::to_string(limit) +
                                                " bytes (the memory limit)");
        out.append(buf, produced);
        if (ret == Z_STREAM_END) {
            // Concatenated members are valid gzip; anything else after the stream is ignored.
            if (has_gzip_magic(in.substr(pos))) {
                inflateReset(&zs);
                continue;
            }
            break;
        }
        if (ret == Z_BUF_ERROR && pos >= in.size())
            throw Error(at_byte(name, pos), "gzip data ends early (truncated file?)");
        if (ret != Z_OK && ret != Z_BUF_ERROR)
            throw Error(at_byte(name, pos), std::string("corrupt gzip data: ") + (zs.msg ? zs.msg : "zlib error"));
    }
    return out;
}

bool looks_binary(std::string_view b, size_t n) {
    n = std::min(n, b.size());
    for (size_t i = 0; i < n; ++i) {
        unsigned char c = (unsigned char)b[i];
        if (c == 0 || c == 127 || (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v')) return true;
    }
    return false;
}

bool starts_with_word(std::string_view b, std::string_view word) {
    size_t i = 0;
    while (i < b.size() && (b[i] == ' ' || b[i] == '\t' || b[i] == '\r' || b[i] == '\n')) ++i;
    return b.substr(i, word.size()) == word &&
           (i + word.size() == b.size() || std::isspace((unsigned char)b[i + word.size()]));
}

// OBJ has no magic: a text file whose first statement is an OBJ keyword.
bool looks_like_obj(std::string_view b) {
    static const std::string_view keywords[] = {"v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s", "usemtl", "mtllib"};
    size_t pos = 0;
    while (pos < b.size()) {
        size_t end = b.find('\n', pos);
        if (end == std::string_view::npos) end = b.size();
        std::string_view line = b.substr(pos, end - pos);
        pos = end + 1;
        size_t i = line.find_first_not_of(" \t\r");
        if (i == std::string_view::npos || line[i] == '#') continue;
        size_t j = line.find_first_of(" \t\r", i);
        std::string_view word = line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
        return std::find(std::begin(keywords), std::end(keywords), word) != std::end(keywords) &&
               j != std::string_view::npos;
    }
    return false;
}

MeshFile read_decoded(std::string_view b, const std::string& name, const MeshReadOptions& options, int depth) {
    MeshFile file;
    file.mesh.name = name;
    if (b.empty()) throw Error(name + ": the file is empty (0 bytes), not a mesh");
    if (has_gzip_magic(b)) {
        if (depth > 0) throw Error(at_byte(name, 0), "gzip inside gzip is not supported");
        const std::string inner = gunzip(b, name, options);
        return read_decoded(inner, name, options, depth + 1);
    }
    if (b.size() >= 4 && b.substr(0, 4) == std::string_view("PK\x03\x04", 4)) {
        file.format = MeshFormat::threemf;
        read_3mf(b, name, options, file);
    } else if (b.substr(0, 4) == "ply\n" || b.substr(0, 5) == "ply\r\n") {
        read_ply(b, name, options, file);
        file.format = b.find("format ascii") < b.find("end_header") ? MeshFormat::ply_ascii : MeshFormat::ply_binary;
    } else if (b.size() >= 84) {
        uint32_t count;
        std::memcpy(&count, b.data() + 80, 4);
        const bool exact = 84 + 50 * uint64_t(count) == b.size();
        if (!exact && starts_with_word(b, "solid") && !looks_binary(b, 4096)) {
            file.format = MeshFormat::stl_ascii;
            read_stl_ascii(b, name, options, file);
        } else if (!exact && !looks_binary(b, 4096) && looks_like_obj(b)) {
            file.format = MeshFormat::obj;
            read_obj(b, name, options, file);
        } else if (!exact && !looks_binary(b, 4096)) {
            throw Error(name + ": not a mesh file: a text file that is neither ASCII STL (\"solid\") nor OBJ "
                               "(v/f lines) nor PLY (\"ply\")");
        } else {
            file.format = MeshFormat::stl_binary;
            read_stl_binary(b, name, options, file);
        }
    } else if (starts_with_word(b, "solid") && !looks_binary(b, b.size())) {
        file.format = MeshFormat::stl_ascii;
        read_stl_ascii(b, name, options, file);
    } else if (!looks_binary(b, b.size()) && looks_like_obj(b)) {
        file.format = MeshFormat::obj;
        read_obj(b, name, options, file);
    } else {
        throw Error(name + ": not a mesh file (" + std::to_string(b.size()) +
                    " bytes): no STL, OBJ, PLY or 3MF signature, and too short for a binary STL (84 bytes)");
    }
    return file;
}

}  // namespace

MeshFile read_mesh_bytes(const std::string& bytes, const std::string& name, const MeshReadOptions& options) {
    return read_decoded(bytes, name, options, 0);
}

MeshFile read_mesh(const std::string& path, const MeshReadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such file");
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": not a regular file");
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw Error(path + ": cannot read its size: " + ec.message());
    check_memory(size, options, at_byte(path, 0), "the file's " + std::to_string(size) + " bytes");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw Error(path + ": cannot open for reading");
    std::string bytes(size, '\0');
    if (size && std::fread(bytes.data(), 1, size, f.get()) != size) throw Error(path + ": read error");
    return read_decoded(bytes, path, options, 0);
}

}  // namespace voxray
