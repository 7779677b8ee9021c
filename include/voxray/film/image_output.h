// Writing a film to disk. The type follows the extension:
//  .png/.tif/.tiff/.jpg  display-referred, through an OpenColorIO display/view transform
//  .exr                  scene-linear half/float RGBA plus AOV layers (depth, normal, object id)
// Every write goes to a temporary file beside the target and is renamed over it only when
// complete, so a failed or interrupted write never leaves a half-written image.
//
// Alpha. The film is premultiplied. EXR keeps it premultiplied (the OpenEXR convention).
// PNG and TIFF get straight (unassociated) alpha, the convention of those formats: colour is
// un-premultiplied in scene-linear, then sent through the display transform, so a half-covered
// edge pixel has the display colour of the surface, not of the surface darkened by coverage.
// JPEG has no alpha: the film is composited over black (the premultiplied colour as is).
//
// EXR channels (one part; only those the film has): R,G,B,A (half, or float with exr_half
// off), Z (float, depth in mm, inf = no hit), N.X,N.Y,N.Z (float, world-space unit normal),
// objectId (uint), and the path tracer's denoiser features albedo.R/G/B, normal.X/Y/Z and
// variance.R/G/B (float; docs/denoising.md). The chromaticities attribute gives the primaries and white of Film::space
// (Rec.709/D65 by default, ACES AP1 with the ACES white for an ACEScg film); colour is written
// in that space as it is, not converted.
//
// Working space. PNG/TIFF/JPEG take Film::space as the OCIO input colour space (by its name in
// the built-in config: "Linear Rec.709 (sRGB)", "ACEScg", "Linear Rec.2020", "CIE XYZ-D65"), so
// the same colour gives the same display pixels whichever space the film holds it in. A $OCIO
// config must have that name (or alias); only a Rec.709 film falls back to its scene_linear role.
// A data view ("Raw") shows the film's numbers unconverted, hence in the film's space.
#pragma once

#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "voxray/film/film.h"

namespace voxray {

// A part an EXR carries after the image: 32-bit unsigned channels and string attributes in
// its header (a path-traced render's resume state, integrator/progressive/resume_file.h).
struct ExrDataPart {
    std::string name;                   // the part's name
    std::vector<std::string> channels;  // uint32 channels, as many words per pixel
    std::vector<uint32_t> data;         // pixel after pixel, channels.size() words each
    std::vector<std::pair<std::string, std::string>> attributes;
};

struct OutputOptions {
    std::string display = "sRGB";    // OCIO display; see list_displays()
    std::string view = "Standard";   // OCIO view of that display
    int png_bits = 8;                // 8 or 16; also used for TIFF
    int jpeg_quality = 95;           // 1..100
    bool exr_half = true;            // EXR colour as half (depth, normals, ids are always 32-bit)
    // EXR only: string attributes on the image's header, and a data part after the image.
    std::vector<std::pair<std::string, std::string>> exr_attributes;
    const ExrDataPart* exr_data_part = nullptr;
};

// Throws voxray::Error naming the file and what went wrong; the target is untouched then.
void write_image(const Film& film, const std::string& path, const OutputOptions& options);

// "out.png" -> "out.partial.png": where an interrupted render saves what it has.
std::string partial_path(const std::string& path);

// True for the extensions write_image understands.
bool is_supported_image_path(const std::string& path, std::string* why = nullptr);
// ".png", ".tif", ".tiff", ".jpg", ".jpeg", ".exr"
const std::vector<std::string>& supported_image_extensions();

// The displays and views of the active OCIO config ($OCIO if set, else voxray's built-in one).
std::vector<std::string> list_displays();
std::vector<std::string> list_views(const std::string& display);

// The text of the OCIO config compiled into voxray (src/film/ocio/voxray-config.ocio).
std::string_view builtin_ocio_config();
// Where the active config comes from: "built-in" or "$OCIO=<path>".
std::string active_ocio_config_source();
// Throws voxray::Error unless display/view exist in the active config (with the names that do,
// and a did-you-mean); lets a CLI check its options before a long render.
void check_display_view(const std::string& display, const std::string& view);

}  // namespace voxray
