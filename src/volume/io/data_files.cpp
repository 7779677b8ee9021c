// Data file lists shared by the NRRD and MetaImage readers, and the one checked allocation.
#include <cstdio>
#include <filesystem>

#include "readers.h"

namespace voxray::io {

std::string resolve_beside(const std::string& header_path, std::string_view name) {
    std::filesystem::path p{std::string(name)};
    if (p.is_absolute()) return p.string();
    return (std::filesystem::path(header_path).parent_path() / p).string();
}

std::vector<std::string> expand_file_pattern(const TextHeader& h, int line, const std::vector<Token>& words) {
    if (words.size() < 4)
        h.fail(line, words.empty() ? 0 : words[0].col,
               "a file pattern needs 'format min max step', e.g. 'slice%03d.raw 1 40 1'");
    const std::string fmt(words[0].text);
    // Allow exactly one integer conversion: %[0 -+#]*[0-9]*d (or i, u), plus "%%". Anything else
    // would hand user text to snprintf as a format.
    int conversions = 0;
    for (size_t i = 0; i < fmt.size(); ++i) {
        if (fmt[i] != '%') continue;
        if (i + 1 < fmt.size() && fmt[i + 1] == '%') { ++i; continue; }
        size_t j = i + 1;
        while (j < fmt.size() && std::string_view("0 -+#").find(fmt[j]) != std::string_view::npos) ++j;
        size_t width_start = j;
        while (j < fmt.size() && fmt[j] >= '0' && fmt[j] <= '9') ++j;
        if (j - width_start > 3 || j >= fmt.size() || (fmt[j] != 'd' && fmt[j] != 'i' && fmt[j] != 'u'))
            h.fail(line, words[0].col + int(i), "file pattern '" + fmt + "' must have one %d-style conversion");
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        h.fail(line, words[0].col, "file pattern '" + fmt + "' must have exactly one %d-style conversion");
    int64_t lo = parse_int(h, line, words[1], "pattern min");
    int64_t hi = parse_int(h, line, words[2], "pattern max");
    int64_t step = parse_int(h, line, words[3], "pattern step");
    constexpr int64_t kLimit = int64_t(1) << 31, kMaxFiles = 1 << 16;
    if (lo < -kLimit || lo >= kLimit || hi < -kLimit || hi >= kLimit || step <= -kLimit || step >= kLimit)
        h.fail(line, words[1].col, "file pattern numbers must lie within 32-bit integers");
    if (step == 0 || (hi - lo) / step < 0)
        h.fail(line, words[3].col, "pattern step " + std::to_string(step) + " never goes from " +
                                       std::to_string(lo) + " to " + std::to_string(hi));
    if ((hi - lo) / step >= kMaxFiles)
        h.fail(line, words[1].col, "file pattern range is larger than " + std::to_string(kMaxFiles) + " files");
    std::vector<std::string> names;
    for (int64_t v = lo; step > 0 ? v <= hi : v >= hi; v += step) {
        char buf[4096];
        int n = std::snprintf(buf, sizeof buf, fmt.c_str(), int(v));
        if (n < 0 || size_t(n) >= sizeof buf) h.fail(line, words[0].col, "file pattern gives a name too long");
        names.emplace_back(buf, size_t(n));
    }
    return names;
}

Volume allocate_volume(const int64_t dims[3], VoxelType type, const VolumeReadOptions& options,
                       const SourceLoc& sizes_at) {
    checked_volume_bytes(dims, type, options.memory_cap_bytes, sizes_at);
    GridGeometry g;
    g.dims = Vec3i(int(dims[0]), int(dims[1]), int(dims[2]));
    return Volume(g, type);
}

}  // namespace voxray::io
