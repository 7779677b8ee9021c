// The per-format writers behind write_image (image_output.cpp), private to src/film. Each
// writes a complete file at `path` (a temporary; the caller renames it) and throws
// voxray::Error with the reason on any failure.
#pragma once

#include <string>

#include "voxray/film/image_output.h"

namespace voxray::film_detail {

enum class DisplayFormat { png, tiff, jpeg };

// Display-referred: OCIO display/view transform, then 8- or 16-bit integers.
void write_display_image(const Film& film, const std::string& path, const OutputOptions& options,
                         DisplayFormat format);

// Scene-linear OpenEXR with the film's AOVs as extra channels of the one part.
void write_exr(const Film& film, const std::string& path, const OutputOptions& options);

}  // namespace voxray::film_detail
