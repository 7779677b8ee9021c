// Reading and writing volumes. Formats: raw (layout given by the caller), NRRD (attached and
// detached headers; raw and gzip encodings), MetaImage (.mha, .mhd + data file), NIfTI-1
// (.nii, .nii.gz), and TIFF stacks (multi-page TIFF or a numbered series) through OpenImageIO.
//
// Every reader validates the header before allocating: dims x type size must fit the file and
// VolumeReadOptions::memory_cap_bytes. Errors are voxray::Error with file:line:col for text
// headers and file (byte N) for binary ones. Voxels keep their native type.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

// What a raw file cannot say about itself.
struct RawLayout {
    Vec3i dims{0};
    VoxelType type = VoxelType::u8;
    Vec3d spacing{1.0};
    Vec3d origin{0.0};
    bool big_endian = false;
    uint64_t header_bytes = 0;  // bytes to skip before the first voxel
    bool gzip = false;          // also detected from the ".gz" suffix or the gzip magic
};

struct VolumeReadOptions {
    uint64_t memory_cap_bytes = uint64_t(16) << 30;  // refuse volumes larger than this
    std::optional<RawLayout> raw;                    // required for raw files
};

enum class VolumeFormat { raw, nrrd, metaimage, nifti, tiff };

// Picks the format from the content (magic bytes) first, then the extension.
VolumeFormat detect_volume_format(const std::string& path, const VolumeReadOptions& options);

Volume read_volume(const std::string& path, const VolumeReadOptions& options = {});

// Writes an attached-header NRRD (gzip encoding if gzip) with space origin and directions,
// atomically (temporary file, then rename).
void write_nrrd(const Volume& volume, const std::string& path, bool gzip = true);

}  // namespace voxray
