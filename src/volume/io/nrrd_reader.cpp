// NRRD reader: a hand-written parser (nrrd_header.cpp) rather than teem, because teem is not a
// Debian 12 -dev package we can link everywhere, its errors do not carry line:col, and we need
// the size checks before allocation to be ours (fuzzed). Attached and detached headers, single
// files, "LIST" and printf-pattern file lists, raw and gzip encodings.
#include <cmath>
#include <sstream>

#include "nrrd_header.h"

namespace voxray::io {
namespace {

// The writer's exact geometry (nrrd_writer.cpp): used only when it agrees with the standard
// fields, so an edited file falls back to what other tools read.
bool apply_voxray_geometry(const NrrdHeader& hdr, GridGeometry& g) {
    auto sp = hdr.metadata.find("voxray_spacing");
    auto dir = hdr.metadata.find("voxray_direction");
    if (sp == hdr.metadata.end() || dir == hdr.metadata.end()) return false;
    std::istringstream s(sp->second), d(dir->second);
    Vec3d spacing;
    Mat3d direction;
    if (!(s >> spacing.x >> spacing.y >> spacing.z)) return false;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!(d >> direction[c][r])) return false;
    for (int c = 0; c < 3; ++c) {
        if (!(spacing[c] > 0.0) || !std::isfinite(spacing[c])) return false;
        Vec3d want = direction[c] * spacing[c];
        Vec3d have = g.direction[c] * g.spacing[c];
        if (!(glm::length(want - have) <= 1e-9 * glm::length(have))) return false;
    }
    g.spacing = spacing;
    g.direction = direction;
    return true;
}

GridGeometry nrrd_geometry(const NrrdHeader& hdr) {
    GridGeometry g;
    if (!hdr.space_directions.empty()) {
        for (int a = 0; a < hdr.dimension; ++a) {
            Vec3d v = *hdr.space_directions[size_t(a)];
            g.spacing[a] = glm::length(v);
            g.direction[a] = v / g.spacing[a];
        }
        if (hdr.dimension == 2) {
            Vec3d n = glm::cross(g.direction[0], g.direction[1]);
            double len = glm::length(n);
            g.direction[2] = len > 0.0 ? n / len : Vec3d(0, 0, 1);
        }
        apply_voxray_geometry(hdr, g);
    } else {
        for (size_t a = 0; a < hdr.spacings.size(); ++a) g.spacing[int(a)] = hdr.spacings[a];
    }
    if (hdr.space_origin) g.origin = *hdr.space_origin;
    return g;
}

}  // namespace

Volume read_nrrd(const std::string& path, const VolumeReadOptions& options) {
    TextHeader h(path);
    NrrdHeader hdr = parse_nrrd_header(h);
    int64_t dims[3] = {hdr.sizes[0], hdr.sizes[1], hdr.dimension == 3 ? hdr.sizes[2] : 1};
    const FieldAt& sizes_at = hdr.fields.at("sizes");
    SourceLoc sizes_loc = h.loc(sizes_at.line, sizes_at.value_col);
    uint64_t bytes = checked_volume_bytes(dims, hdr.type, options.memory_cap_bytes, sizes_loc);

    PayloadSpec spec;
    spec.compression = hdr.encoding;
    spec.element_size = voxel_size(hdr.type);
    spec.swap_bytes = spec.element_size > 1 && hdr.big_endian.value_or(false) != host_is_big_endian();
    if (hdr.data_files.empty()) {
        PayloadPart p;
        p.path = path;
        p.named_at = h.loc(1);
        p.offset = hdr.data_offset;
        spec.parts.push_back(p);
    } else {
        spec.parts = hdr.data_files;
        if (bytes % spec.parts.size() != 0 || (bytes / spec.parts.size()) % spec.element_size != 0) {
            const FieldAt& f = hdr.fields.at("data file");
            h.fail(f.line, f.value_col, std::to_string(spec.parts.size()) + " data files cannot hold equal shares of " +
                                            std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                                            std::to_string(dims[2]) + " voxels");
        }
    }
    for (PayloadPart& p : spec.parts) {
        p.line_skip = uint64_t(hdr.line_skip);
        p.byte_skip = hdr.byte_skip > 0 ? uint64_t(hdr.byte_skip) : 0;
        p.data_at_end = hdr.byte_skip == -1;
    }

    check_payload_fits(spec, bytes);
    Volume vol = allocate_volume(dims, hdr.type, options, sizes_loc);
    GridGeometry g = nrrd_geometry(hdr);
    g.dims = vol.dims();
    vol.geometry() = g;
    vol.space = hdr.space;
    vol.metadata = hdr.metadata;
    vol.metadata.erase("voxray_spacing");
    vol.metadata.erase("voxray_direction");
    read_payload(spec, vol.bytes());
    return vol;
}

}  // namespace voxray::io
