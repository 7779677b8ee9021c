// Escaping, base64 and in-memory PNGs for self-contained pages.
#include "voxray/report/embed.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <unistd.h>

#include "voxray/core/error.h"

namespace voxray::report {

std::string html_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;  // &apos; is not HTML 4; &#39; is valid everywhere
        default: out += c;
        }
    }
    return out;
}

std::string base64_encode(const std::vector<uint8_t>& bytes) {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
        for (int shift = 18; shift >= 0; shift -= 6) out += alphabet[(v >> shift) & 63];
    }
    const size_t rest = bytes.size() - i;
    if (rest > 0) {
        const uint32_t v = uint32_t(bytes[i]) << 16 | (rest == 2 ? uint32_t(bytes[i + 1]) << 8 : 0);
        out += alphabet[(v >> 18) & 63];
        out += alphabet[(v >> 12) & 63];
        out += rest == 2 ? alphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::vector<uint8_t> encode_png(const Film& film, const OutputOptions& options) {
    // Through write_image itself, not a second copy of the display path: a temporary file is a
    // few kB for a report figure and guarantees the same pixels as `voxray render -o x.png`.
    static thread_local std::mt19937_64 engine{std::random_device{}()};
    const std::filesystem::path temp = std::filesystem::temp_directory_path() /
        ("voxray-report-" + std::to_string(::getpid()) + "-" + std::to_string(engine() % 1000000000ull) + ".png");
    struct RemoveOnExit {
        const std::filesystem::path& path;
        ~RemoveOnExit() {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    } remove_on_exit{temp};
    return write_png(film, temp.string(), options);
}

std::vector<uint8_t> write_png(const Film& film, const std::string& path, const OutputOptions& options) {
    write_image(film, path, options);
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw Error(path + ": cannot read back the encoded PNG");
    return png;
}

std::string png_data_uri(const std::vector<uint8_t>& png) { return "data:image/png;base64," + base64_encode(png); }

std::pair<int, int> png_dimensions(const std::vector<uint8_t>& png) {
    // Signature (8 bytes), then the IHDR chunk: length (4), "IHDR" (4), width (4), height (4).
    static constexpr uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (png.size() < 24 || !std::equal(signature, signature + 8, png.begin()) ||
        std::string(png.begin() + 12, png.begin() + 16) != "IHDR")
        throw Error("not a PNG image (" + std::to_string(png.size()) + " bytes without the PNG signature and IHDR)");
    auto be32 = [&](size_t at) {
        return int(uint32_t(png[at]) << 24 | uint32_t(png[at + 1]) << 16 | uint32_t(png[at + 2]) << 8 | png[at + 3]);
    };
    return {be32(16), be32(20)};
}

}  // namespace voxray::report
