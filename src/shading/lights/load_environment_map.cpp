// load_environment_map: a lat-long image through OpenImageIO into linear RGB texels, with an
// error at the [[light]] table for each way the file can be wrong (environment_map.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "voxray/shading/lights/environment_map.h"

namespace voxray {

namespace {

constexpr const char* kAccepted = "a lat-long EXR or HDR (linear), or PNG, JPEG or TIFF (sRGB if 8/16-bit)";

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// Integer pixels are display-encoded (sRGB) unless the file says otherwise; float pixels
// (EXR, HDR, float TIFF) are scene-linear.
bool is_srgb_encoded(const OIIO::ImageSpec& spec) {
    if (spec.format.is_floating_point()) return false;
    std::string space = spec.get_string_attribute("oiio:ColorSpace");
    std::transform(space.begin(), space.end(), space.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return space.find("linear") == std::string::npos && space.rfind("lin_", 0) != 0;
}

}  // namespace

std::shared_ptr<const EnvironmentMap> load_environment_map(const std::string& path, const SourceLoc& loc) {
    const std::string what = "environment map '" + path + "'";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(loc, what + " does not exist; `file` must name " + kAccepted);
    if (std::filesystem::is_directory(path, ec))
        throw Error(loc, what + " is a directory; `file` must name " + kAccepted);

    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        const std::string why = OIIO::geterror();
        throw Error(loc, what + " is not an image OpenImageIO can read" + (why.empty() ? "" : " (" + why + ")") +
                             "; use " + kAccepted);
    }
    const OIIO::ImageSpec spec = in->spec();
    const int w = spec.width, h = spec.height, nc = spec.nchannels;
    // The shape first, before reading a large file's pixels.
    if (w <= 0 || h <= 0 || w != 2 * h)
        throw Error(loc, what + " is " + std::to_string(w) + "x" + std::to_string(h) +
                             "; a lat-long map must be twice as wide as it is tall (width = 2 x height, e.g. 2048x1024)");
    if (nc < 1 || nc > 64) throw Error(loc, what + " has " + std::to_string(nc) + " channels; use " + kAccepted);
    // Checked before anything is allocated from the header: an 8K map (8192x4096) is the
    // largest a render needs, and holds about 1 GiB while it is read.
    constexpr int64_t kMaxTexels = int64_t(8192) * 4096;
    if (int64_t(w) * int64_t(h) > kMaxTexels)
        throw Error(loc, what + " is " + std::to_string(w) + "x" + std::to_string(h) +
                             "; environment maps of up to 8192x4096 texels are read (resample it, e.g. oiiotool --resize 8192x4096)");

    std::vector<float> pixels(size_t(w) * size_t(h) * size_t(nc));
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
        const std::string why = in->geterror();
        throw Error(loc, what + ": cannot read its pixels" + (why.empty() ? "" : " (" + why + ")"));
    }
    in->close();

    const bool srgb = is_srgb_encoded(spec);
    std::vector<Vec3f> texels(size_t(w) * size_t(h));
    for (size_t i = 0; i < texels.size(); ++i) {
        const float* p = &pixels[i * size_t(nc)];
        // Grey (and grey + alpha) to RGB; alpha and any further channels are not light.
        Vec3f c = nc >= 3 ? Vec3f(p[0], p[1], p[2]) : Vec3f(p[0]);
        if (srgb) c = Vec3f(srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z));
        texels[i] = c;
    }
    return std::make_shared<const EnvironmentMap>(std::move(texels), w, h, path, loc);
}

}  // namespace voxray
