// Shared by the volume fuzzers: readers take paths, so each input is written to a per-process
// scratch file (on /dev/shm when there is one) and read back. Only voxray::Error is an accepted
// outcome; any other exception, crash, leak or sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "voxray/core/error.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::fuzz {

// The cap keeps libFuzzer's own 2 GB malloc limit out of reach: a header that asks for more
// must be refused by the reader, not by the fuzzer.
constexpr uint64_t kFuzzMemoryCap = uint64_t(8) << 20;

inline std::string scratch_path(const char* name) {
    static const std::string dir = [] {
        std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
        auto d = base / ("voxray-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d.string();
    }();
    return dir + "/" + name;
}

inline void write_scratch(const std::string& path, const uint8_t* data, size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
}

inline void read_expecting_only_voxray_errors(const std::string& path, const VolumeReadOptions& options) {
    try {
        Volume v = read_volume(path, options);
        // Touch the result so a bogus size would show up under ASan.
        volatile double sink = v.min_value() + v.max_value() + double(v.size_bytes());
        (void)sink;
    } catch (const Error&) {
    }
}

inline void fuzz_file(const char* name, const uint8_t* data, size_t size) {
    const std::string path = scratch_path(name);
    write_scratch(path, data, size);
    VolumeReadOptions options;
    options.memory_cap_bytes = kFuzzMemoryCap;
    read_expecting_only_voxray_errors(path, options);
}

}  // namespace voxray::fuzz
