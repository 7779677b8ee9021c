// Writing a film to disk. The type follows the extension:
//  .png/.tif/.tiff/.jpg  display-referred, through an OpenColorIO display/view transform
//  .exr                  scene-linear half/float RGBA plus AOV layers (depth, normal, object id)
// Every write goes to a temporary file beside the target and is renamed over it only when
// complete, so a failed or interrupted write never leaves a half-written image.
#pragma once

#include <string>
#include <vector>

#include "voxray/film/film.h"

namespace voxray {

struct OutputOptions {
    std::string display = "sRGB";    // OCIO display; see list_displays()
    std::string view = "Standard";   // OCIO view of that display
    int png_bits = 8;                // 8 or 16
};

// Throws voxray::Error naming the file and what went wrong; the target is untouched then.
void write_image(const Film& film, const std::string& path, const OutputOptions& options);

// "out.png" -> "out.partial.png": where an interrupted render saves what it has.
std::string partial_path(const std::string& path);

// True for the extensions write_image understands.
bool is_supported_image_path(const std::string& path, std::string* why = nullptr);

// The displays and views of the active OCIO config ($OCIO if set, else voxray's built-in one).
std::vector<std::string> list_displays();
std::vector<std::string> list_views(const std::string& display);

}  // namespace voxray
