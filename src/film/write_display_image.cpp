// PNG/TIFF/JPEG: the film goes through the OCIO display/view transform from its working space
// (Film::space; the only place where scene-linear becomes display-referred, STYLE habit 8) and
// is quantised here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "image_writers.h"
#include "ocio_config.h"
#include "voxray/core/error.h"

namespace voxray::film_detail {

namespace {

// Straight colour for formats with alpha, composited over black for those without (the
// premultiplied colour is exactly "over black"). Both are linear per channel, so they commute with
// the 3x3 between working spaces: the result is the same whichever space the film is in. Alpha is clamped: coverage outside [0,1] is an
// integrator bug that must not turn into wrapped integers.
std::vector<float> display_input(const Film& film, bool keep_alpha) {
    std::vector<float> px(film.rgba.size() * 4);
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const Vec4f c = film.rgba[i];
        const float a = std::clamp(c.a, 0.f, 1.f);  // NaN stays NaN, handled in quantise()
        Vec3f rgb(c);
        if (keep_alpha) rgb = a > 0.f ? rgb / a : Vec3f(0.f);
        px[4 * i + 0] = rgb.r;
        px[4 * i + 1] = rgb.g;
        px[4 * i + 2] = rgb.b;
        px[4 * i + 3] = keep_alpha ? a : 1.f;
    }
    return px;
}

// [0,1] -> integer code with rounding; NaN and negatives become 0 (the comparison is false).
template <class T> T quantise(float v) {
    constexpr float top = float(std::numeric_limits<T>::max());
    const float clamped = v > 0.f ? std::min(v, 1.f) : 0.f;
    return T(std::lround(clamped * top));
}

template <class T> std::vector<T> quantise_all(const std::vector<float>& px, int channels) {
    const size_t n = px.size() / 4;
    std::vector<T> out(n * size_t(channels));
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < channels; ++c) out[i * size_t(channels) + size_t(c)] = quantise<T>(px[4 * i + size_t(c)]);
    return out;
}

void write_oiio(const std::string& path, const OIIO::ImageSpec& spec, const void* pixels) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    if (!out) throw Error("OpenImageIO cannot write this file type: " + OIIO::geterror());
    if (!out->open(path, spec)) throw Error("cannot open for writing: " + out->geterror());
    if (!out->write_image(spec.format, pixels)) {
        std::string why = out->geterror();
        out->close();
        throw Error("writing pixels failed: " + why);
    }
    if (!out->close()) throw Error("finishing the file failed: " + out->geterror());
}

}  // namespace

void write_display_image(const Film& film, const std::string& path, const OutputOptions& options,
                         DisplayFormat format) {
    const bool jpeg = format == DisplayFormat::jpeg;
    const int bits = jpeg ? 8 : options.png_bits;
    if (bits != 8 && bits != 16) throw Error("bit depth must be 8 or 16, got " + std::to_string(bits));

    std::vector<float> px = display_input(film, !jpeg);
    OCIO::ConstCPUProcessorRcPtr cpu = display_processor(film.space, options.display, options.view);
    try {
        OCIO::PackedImageDesc desc(px.data(), film.width(), film.height(), 4);
        cpu->apply(desc);
    } catch (const OCIO::Exception& e) {
        throw Error(std::string("OCIO display transform failed: ") + e.what());
    }

    const int channels = jpeg ? 3 : 4;
    OIIO::ImageSpec spec(film.width(), film.height(), channels, bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    if (!jpeg) {
        spec.alpha_channel = 3;
        // Without this OIIO assumes premultiplied input and divides by alpha a second time.
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    if (jpeg) spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(options.jpeg_quality, 1, 100)));
    // A data view ("Raw") passes the film's values through: they are the working space's, not
    // sRGB-encoded, so such a file gets no sRGB chunk and says what its numbers are.
    const bool data = view_is_data(options.display, options.view);
    if (options.display == "sRGB" && !data) spec.attribute("oiio:ColorSpace", "sRGB");  // PNG sRGB chunk
    spec.attribute("Software", "voxray " VOXRAY_VERSION);
    std::string description = "OCIO display '" + options.display + "', view '" + options.view + "'";
    if (data) description += std::string(", film values in ") + ocio_colourspace_name(film.space) + " unconverted";
    spec.attribute("ImageDescription", description);

    if (bits == 16) {
        std::vector<uint16_t> q = quantise_all<uint16_t>(px, channels);
        write_oiio(path, spec, q.data());
    } else {
        std::vector<uint8_t> q = quantise_all<uint8_t>(px, channels);
        write_oiio(path, spec, q.data());
    }
}

}  // namespace voxray::film_detail
