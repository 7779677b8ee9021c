// Raw voxels: the caller supplies the layout (RawLayout). The file must hold exactly
// header_bytes + dims x type size bytes (after gunzip when compressed): a size that does not
// match is almost always a wrong --dims/--type, and reading a prefix would hide that.
#include "readers.h"

namespace voxray::io {

Volume read_raw(const std::string& path, const VolumeReadOptions& options) {
    SourceLoc here;
    here.file = path;
    if (!options.raw)
        throw Error(here, "raw volume needs its layout: dimensions and voxel type (e.g. --dims 256,256,128 "
                          "--type u16)");
    const RawLayout& layout = *options.raw;
    const int64_t dims[3] = {layout.dims.x, layout.dims.y, layout.dims.z};
    uint64_t bytes = checked_volume_bytes(dims, layout.type, options.memory_cap_bytes, here);
    uint64_t size = file_size_or_throw(path, here);
    bool gzip = layout.gzip || has_gzip_magic(path) ||
                (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0);
    if (!gzip && (layout.header_bytes > size || size - layout.header_bytes != bytes)) {
        SourceLoc at = here;
        at.byte_offset = (long long)size;
        throw Error(at, "raw file has " + std::to_string(size) + " bytes but header " +
                            std::to_string(layout.header_bytes) + " + " + std::to_string(dims[0]) + " x " +
                            std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " " +
                            voxel_type_name(layout.type) + " voxels is " +
                            std::to_string(layout.header_bytes + bytes) + " (check dims, type and header bytes)");
    }
    for (int a = 0; a < 3; ++a)
        if (!(layout.spacing[a] > 0.0) || !std::isfinite(layout.spacing[a]))
            throw Error(here, "raw spacing must be positive on every axis");

    PayloadSpec spec;
    PayloadPart part;
    part.path = path;
    part.named_at = here;
    part.byte_skip = layout.header_bytes;
    spec.parts.push_back(part);
    spec.compression = gzip ? Compression::deflate : Compression::none;
    spec.element_size = voxel_size(layout.type);
    spec.swap_bytes = spec.element_size > 1 && layout.big_endian != host_is_big_endian();
    spec.allow_trailing = false;

    check_payload_fits(spec, bytes);
    Volume vol = allocate_volume(dims, layout.type, options, here);
    vol.geometry().spacing = layout.spacing;
    vol.geometry().origin = layout.origin;
    read_payload(spec, vol.bytes());
    return vol;
}

}  // namespace voxray::io
