// What a self-contained HTML page needs to carry its own content: escaped text, base64, and a
// film as an in-memory PNG for <img src="data:image/png;base64,...">. A report opens from a
// mail attachment or a CI artifact with no network and no files beside it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "voxray/film/image_output.h"

namespace voxray::report {

// &, <, >, " and ' as entities: safe in element text and in quoted attributes, HTML and SVG.
std::string html_escape(std::string_view text);

// RFC 4648 base64 with padding, no line breaks.
std::string base64_encode(const std::vector<uint8_t>& bytes);

// The film as a display-referred PNG, through write_image's OCIO display/view path, so the
// report shows exactly what `voxray render -o x.png` writes. Throws voxray::Error.
std::vector<uint8_t> encode_png(const Film& film, const OutputOptions& options = {});
// The same for a figure the report also keeps beside the page: writes `path` (write_image,
// atomically) and returns its bytes, so the image is encoded once rather than twice.
std::vector<uint8_t> write_png(const Film& film, const std::string& path, const OutputOptions& options = {});

// "data:image/png;base64,..."
std::string png_data_uri(const std::vector<uint8_t>& png);

// Width and height from the PNG's IHDR chunk; throws voxray::Error if `png` is not a PNG.
std::pair<int, int> png_dimensions(const std::vector<uint8_t>& png);

}  // namespace voxray::report
