// Helpers for the volume I/O tests: a fresh temp folder per test, writing bytes and gzip/zlib
// streams, and filling volumes with known values.
#pragma once

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::test {

class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("voxray_io_") + (info ? info->test_suite_name() : "x") + "_" +
                           (info ? info->name() : "y") + "_" + std::to_string(::getpid());
        for (char& c : name)
            if (c == '/') c = '_';
        m_path = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~TempDir() { std::filesystem::remove_all(m_path); }
    std::string file(const std::string& name) const { return (m_path / name).string(); }
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

inline std::string to_bytes(const void* p, size_t n) { return std::string(static_cast<const char*>(p), n); }

template <class T> std::string to_bytes(const std::vector<T>& v) { return to_bytes(v.data(), v.size() * sizeof(T)); }

// Byte-reversed elements, for big-endian payloads on a little-endian host.
template <class T> std::string to_bytes_swapped(const std::vector<T>& v) {
    std::string s = to_bytes(v);
    for (size_t i = 0; i < s.size(); i += sizeof(T)) std::reverse(s.begin() + long(i), s.begin() + long(i + sizeof(T)));
    return s;
}

inline void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
}

// windowBits 15+16: gzip wrapper; 15: zlib wrapper (MetaImage CompressedData).
inline std::string deflate_bytes(const std::string& in, bool gzip_wrapper = true) {
    z_stream zs{};
    deflateInit2(&zs, 6, Z_DEFLATED, gzip_wrapper ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&zs, uLong(in.size())) + 64, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    zs.avail_in = uInt(in.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = uInt(out.size());
    deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}
inline std::string gzip_bytes(const std::string& in) { return deflate_bytes(in, true); }

// Values i + 10 j + 100 k (mod the type's range), so every voxel says where it is.
template <class T> std::vector<T> ramp(int nx, int ny, int nz) {
    std::vector<T> v;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) v.push_back(T(i + 10 * j + 100 * k));
    return v;
}

inline void expect_vec_near(const Vec3d& a, const Vec3d& b, double tol = 1e-9) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Runs f and returns the voxray::Error message ("" when nothing was thrown).
template <class F> std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace voxray::test
