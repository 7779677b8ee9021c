// Scene-linear OpenEXR: the film as rendered (premultiplied, in the film's working space, which
// the chromaticities attribute names) plus its AOVs as extra channels of one part, each in its own type: colour half (or float), depth and normals
// float, object ids uint -- so ids and depths survive exactly. The path tracer's denoiser
// features are layers named as OIDN names its inputs: albedo.R/G/B, normal.X/Y/Z, and
// variance.R/G/B (docs/denoising.md).
#include <cstring>
#include <memory>
#include <vector>

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include "image_writers.h"
#include "ocio_config.h"
#include "voxray/core/error.h"

namespace voxray::film_detail {

namespace {

struct Channel {
    std::string name;
    OIIO::TypeDesc type;
};

// Append one value of the channel's type to a packed pixel.
void put(std::byte*& p, OIIO::TypeDesc type, float v) {
    if (type == OIIO::TypeDesc::HALF) {
        const half h(v);
        std::memcpy(p, &h, sizeof h);
        p += sizeof h;
    } else {
        std::memcpy(p, &v, sizeof v);
        p += sizeof v;
    }
}

void put_u32(std::byte*& p, uint32_t v) {
    std::memcpy(p, &v, sizeof v);
    p += sizeof v;
}

}  // namespace

void write_exr(const Film& film, const std::string& path, const OutputOptions& options) {
    const OIIO::TypeDesc colour = options.exr_half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
    std::vector<Channel> channels = {{"R", colour}, {"G", colour}, {"B", colour}, {"A", colour}};
    const AovSet& aovs = film.aovs();
    if (aovs.depth) channels.push_back({"Z", OIIO::TypeDesc::FLOAT});
    if (aovs.normal)
        for (const char* n : {"N.X", "N.Y", "N.Z"}) channels.push_back({n, OIIO::TypeDesc::FLOAT});
    if (aovs.object_id) channels.push_back({"objectId", OIIO::TypeDesc::UINT32});
    const auto layer = [&](bool on, const char* name, const char* xyz) {
        for (int c = 0; on && c < 3; ++c) channels.push_back({std::string(name) + "." + xyz[c], OIIO::TypeDesc::FLOAT});
    };
    layer(aovs.albedo, "albedo", "RGB");
    layer(aovs.feature_normal, "normal", "XYZ");
    layer(aovs.variance, "variance", "RGB");

    OIIO::ImageSpec spec(film.width(), film.height(), int(channels.size()), colour);
    spec.channelnames.clear();
    for (const Channel& c : channels) {
        spec.channelnames.push_back(c.name);
        spec.channelformats.push_back(c.type);
    }
    spec.alpha_channel = 3;
    spec.z_channel = aovs.depth ? 4 : -1;
    spec.attribute("compression", "zip");  // lossless, so AOVs read back bit-exact
    // OpenEXR's chromaticities: red, green, blue, white xy of the film's space, as floats.
    const RgbPrimaries p = primaries(film.space);
    const float chromaticities[8] = {float(p.red.x),  float(p.red.y),  float(p.green.x), float(p.green.y),
                                     float(p.blue.x), float(p.blue.y), float(p.white.x), float(p.white.y)};
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chromaticities);
    spec.attribute("oiio:ColorSpace", ocio_colourspace_name(film.space));
    spec.attribute("Software", "voxray " VOXRAY_VERSION);
    for (const auto& [key, value] : options.exr_attributes) spec.attribute(key, value);

    // Packed native per-channel data, as OIIO expects for TypeUnknown.
    const size_t pixel_bytes = spec.pixel_bytes(true);
    const size_t n = film.rgba.size();
    std::vector<std::byte> data(n * pixel_bytes);
    for (size_t i = 0; i < n; ++i) {
        std::byte* p = data.data() + i * pixel_bytes;
        for (int c = 0; c < 4; ++c) put(p, colour, film.rgba[i][c]);
        if (aovs.depth) put(p, OIIO::TypeDesc::FLOAT, film.depth[i]);
        if (aovs.normal)
            for (int c = 0; c < 3; ++c) put(p, OIIO::TypeDesc::FLOAT, film.normal[i][c]);
        if (aovs.object_id) put_u32(p, film.object_id[i]);
        for (const std::vector<Vec3f>* v : {&film.albedo, &film.feature_normal, &film.variance})
            if (!v->empty())
                for (int c = 0; c < 3; ++c) put(p, OIIO::TypeDesc::FLOAT, (*v)[i][c]);
    }

    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    if (!out) throw Error("OpenImageIO cannot write EXR: " + OIIO::geterror());
    const ExrDataPart* part = options.exr_data_part;
    OIIO::ImageSpec part_spec;
    if (part) {
        // A multi-part file: the image first (what every reader shows), the data part after.
        if (part->data.size() != film.rgba.size() * part->channels.size())
            throw Error("the EXR data part '" + part->name + "' does not fit the image");
        part_spec = OIIO::ImageSpec(film.width(), film.height(), int(part->channels.size()), OIIO::TypeDesc::UINT32);
        part_spec.channelnames = part->channels;
        part_spec.attribute("compression", "zip");
        part_spec.attribute("oiio:subimagename", part->name);
        for (const auto& [key, value] : part->attributes) part_spec.attribute(key, value);
        spec.attribute("oiio:subimagename", "rgba");
    }
    const OIIO::ImageSpec specs[2] = {spec, part_spec};
    if (!(part ? out->open(path, 2, specs) : out->open(path, spec)))
        throw Error("cannot open for writing: " + out->geterror());
    auto write = [&](OIIO::TypeDesc type, const void* pixels) {
        if (!out->write_image(type, pixels)) {
            std::string why = out->geterror();
            out->close();
            throw Error("writing pixels failed: " + why);
        }
    };
    write(OIIO::TypeDesc::UNKNOWN, data.data());
    if (part) {
        if (!out->open(path, part_spec, OIIO::ImageOutput::AppendSubimage))
            throw Error("cannot add the EXR part '" + part->name + "': " + out->geterror());
        write(OIIO::TypeDesc::UINT32, part->data.data());
    }
    if (!out->close()) throw Error("finishing the file failed: " + out->geterror());
}

}  // namespace voxray::film_detail
