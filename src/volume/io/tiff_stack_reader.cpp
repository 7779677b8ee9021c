// TIFF stacks through OpenImageIO: a multi-page TIFF (each subimage one slice), a printf
// pattern ("slices/s%04d.tif", numbered from 0 or 1 on, until the first gap), or a folder of
// .tif/.tiff files in name order. Slices must agree in size and type and have one channel.
// TIFF has no 3-D geometry: spacing and origin come from VolumeReadOptions::raw (default 1 mm).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>

#include "readers.h"

namespace voxray::io {
namespace {

namespace fs = std::filesystem;

std::optional<VoxelType> oiio_voxel_type(OIIO::TypeDesc t) {
    switch (t.basetype) {
        case OIIO::TypeDesc::UINT8: return VoxelType::u8;
        case OIIO::TypeDesc::INT8: return VoxelType::i8;
        case OIIO::TypeDesc::UINT16: return VoxelType::u16;
        case OIIO::TypeDesc::INT16: return VoxelType::i16;
        case OIIO::TypeDesc::UINT32: return VoxelType::u32;
        case OIIO::TypeDesc::INT32: return VoxelType::i32;
        case OIIO::TypeDesc::FLOAT: return VoxelType::f32;
        default: return std::nullopt;
    }
}

// One slice source: a file and the subimage in it.
struct SliceRef {
    std::string path;
    int subimage = 0;
};

std::vector<SliceRef> list_slices(const std::string& path) {
    std::vector<SliceRef> out;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(path, ec)) {
            std::string ext = lower(e.path().extension().string());
            if (e.is_regular_file() && (ext == ".tif" || ext == ".tiff")) names.push_back(e.path().string());
        }
        std::sort(names.begin(), names.end());
        for (auto& n : names) out.push_back({n, 0});
        if (out.empty()) throw Error(path + ": folder holds no .tif or .tiff files");
        return out;
    }
    if (path.find('%') != std::string::npos) {
        // Validated like NRRD patterns: exactly one integer conversion.
        for (int start : {0, 1}) {
            for (int i = start; i < start + 100000; ++i) {
                char buf[4096];
                int n = std::snprintf(buf, sizeof buf, path.c_str(), i);
                if (n <= 0 || size_t(n) >= sizeof buf || !fs::is_regular_file(buf, ec)) break;
                out.push_back({buf, 0});
            }
            if (!out.empty()) return out;
        }
        throw Error(path + ": no file matches the pattern (numbered from 0 or 1)");
    }
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": cannot read TIFF: " + OIIO::geterror());
    for (int s = 0; in->seek_subimage(s, 0); ++s) out.push_back({path, s});
    return out;
}

void check_pattern(const std::string& path) {
    int conversions = 0;
    for (size_t i = 0; i < path.size(); ++i) {
        if (path[i] != '%') continue;
        if (i + 1 < path.size() && path[i + 1] == '%') { ++i; continue; }
        size_t j = i + 1;
        while (j < path.size() && (path[j] == '0' || (path[j] >= '1' && path[j] <= '9'))) ++j;
        if (j >= path.size() || path[j] != 'd' || j - i > 4)
            throw Error(path + ": a slice pattern must use one %d-style number, like s%04d.tif");
        ++conversions;
        i = j;
    }
    if (conversions != 1) throw Error(path + ": a slice pattern must use exactly one %d-style number");
}

}  // namespace

Volume read_tiff_stack(const std::string& path, const VolumeReadOptions& options) {
    if (path.find('%') != std::string::npos) check_pattern(path);
    std::vector<SliceRef> slices = list_slices(path);
    OIIO::ImageSpec first;
    {
        auto in = OIIO::ImageInput::open(slices[0].path);
        if (!in || !in->seek_subimage(slices[0].subimage, 0)) throw Error(slices[0].path + ": cannot read image");
        first = in->spec();
    }
    auto type = oiio_voxel_type(first.format);
    if (!type) throw Error(slices[0].path + ": pixel type " + std::string(first.format.c_str()) + " is not supported");
    if (first.nchannels != 1)
        throw Error(slices[0].path + ": has " + std::to_string(first.nchannels) + " channels; a volume slice needs 1");
    int64_t dims[3] = {first.width, first.height, int64_t(slices.size())};
    if (first.depth > 1) throw Error(slices[0].path + ": 3-D TIFF tiles (depth > 1) are not supported");
    Volume vol = allocate_volume(dims, *type, options, SourceLoc{slices[0].path});
    const size_t slice_bytes = size_t(dims[0]) * size_t(dims[1]) * voxel_size(*type);
    std::unique_ptr<OIIO::ImageInput> in;
    std::string open_path;
    for (size_t k = 0; k < slices.size(); ++k) {
        const SliceRef& s = slices[k];
        if (!in || open_path != s.path) {
            in = OIIO::ImageInput::open(s.path);
            open_path = s.path;
            if (!in) throw Error(s.path + ": cannot read TIFF: " + OIIO::geterror());
        }
        if (!in->seek_subimage(s.subimage, 0)) throw Error(s.path + ": cannot read page " + std::to_string(s.subimage));
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.width != first.width || spec.height != first.height || spec.nchannels != 1 ||
            spec.format != first.format)
            throw Error(s.path + ": slice " + std::to_string(k) + " is " + std::to_string(spec.width) + "x" +
                        std::to_string(spec.height) + " " + spec.format.c_str() + " with " +
                        std::to_string(spec.nchannels) + " channels, unlike the first slice");
        std::byte* dst = vol.bytes().data() + k * slice_bytes;
        if (!in->read_image(s.subimage, 0, 0, 1, first.format, dst))
            throw Error(s.path + ": cannot read slice " + std::to_string(k) + ": " + in->geterror());
    }
    if (options.raw) {
        vol.geometry().spacing = options.raw->spacing;
        vol.geometry().origin = options.raw->origin;
    }
    return vol;
}

}  // namespace voxray::io
