// A bounded reader over an OpenVDB file, for the hand checks that run before libopenvdb sees
// it (vdb_header.cpp: the outer structure; vdb_tree_check.cpp: a grid's tree). Every read
// checks the bytes that remain first, so a size taken from the file can never make the check
// itself read or allocate past the end.
#pragma once

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>

#include "voxray/core/error.h"

namespace voxray::io {

class VdbCursor {
public:
    explicit VdbCursor(const std::string& path) : m_path(path), m_in(path, std::ios::binary) {
        if (!m_in) throw Error(path + ": cannot open");
        m_in.seekg(0, std::ios::end);
        m_size = uint64_t(m_in.tellg());
        m_in.seekg(0);
    }
    uint64_t size() const { return m_size; }
    uint64_t pos() const { return m_pos; }
    uint64_t left() const { return m_size - m_pos; }
    [[noreturn]] void fail(const std::string& what, uint64_t at) const {
        throw Error(SourceLoc{m_path, 0, 0, (long long)at}, what + " (not a valid OpenVDB file)");
    }
    void seek(uint64_t p, const char* what) {
        if (p > m_size)
            fail(std::string(what) + " offset " + std::to_string(p) + " is past the end of the " +
                     std::to_string(m_size) + "-byte file",
                 m_pos);
        m_pos = p;
        m_in.clear();
        m_in.seekg(std::streamoff(p));
    }
    void bytes(void* out, uint64_t n, const char* what) {
        if (n > left())
            fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
                     std::to_string(left()) + " left",
                 m_pos);
        if (n && !m_in.read(static_cast<char*>(out), std::streamsize(n))) fail(std::string("cannot read ") + what, m_pos);
        m_pos += n;
    }
    void skip(uint64_t n, const char* what) {
        if (n > left())
            fail(std::string("truncated: ") + what + " of " + std::to_string(n) + " bytes, " + std::to_string(left()) +
                     " left",
                 m_pos);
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
        std::string s(std::min<uint64_t>(n, left()), '\0');
        bytes(s.data(), n, what);
        return s;
    }

private:
    std::string m_path;
    std::ifstream m_in;
    uint64_t m_size = 0, m_pos = 0;
};

}  // namespace voxray::io
