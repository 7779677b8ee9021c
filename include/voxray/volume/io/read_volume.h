// Reading and writing volumes. Formats: raw (layout given by the caller), NRRD (attached and
// detached headers; raw and gzip encodings), MetaImage (.mha, .mhd + data file), NIfTI-1
// (.nii, .nii.gz), TIFF stacks (multi-page TIFF or a numbered series) through OpenImageIO, and
// DICOM series (a folder, a DICOMDIR or a file) through GDCM (voxray/volume/io/dicom.h).
// OpenVDB (.vdb) through libopenvdb: one float/half/double grid, dense over its active
// bounding box (docs/openvdb.md; write_vdb.h writes them).
//
// Every reader validates the header before allocating: dims x type size must fit the file and
// VolumeReadOptions::memory_cap_bytes. Errors are voxray::Error with file:line:col for text
// headers and file (byte N) for binary ones. Voxels keep their native type.
//
// Choices (details in each src/volume/io/*_reader.cpp):
// - 2-D NRRD/MetaImage images read as one slice (dims z = 1); 4-D and multi-channel are refused.
// - NRRD: an unknown field is an error with "did you mean" (the spec says so); key:=value pairs
//   go to Volume::metadata. MetaImage: unknown keys are user fields (as in MetaIO) and kept in
//   metadata, unless within edit distance 2 of a known key -- then a typo error.
// - Volume::space keeps the file's own frame (NIfTI: right-anterior-superior; MetaImage: ITK's
//   left-posterior-superior; NRRD: its "space"), never converted.
// - NIfTI scl_slope/scl_inter are recorded in Volume::value_slope/value_intercept; voxels stay.
// - Compressed payloads are inflated straight into the volume; data that decompresses shorter
//   or longer than the header says is an error.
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
    // DICOM (docs/dicom.md): which series of a folder -- a SeriesInstanceUID or its 1-based
    // number in `voxray info DIR`; empty: the largest CT series.
    std::string dicom_series;
    // DICOM: resample irregular spacing, missing slices and gantry tilt onto a regular grid (f32,
    // with a warning) instead of refusing them.
    bool dicom_resample = false;
    // Do not print the chosen series and reader warnings on stderr (DICOM).
    bool quiet = false;
    // OpenVDB: the grid to read, by name. Empty: "density" if present, else the first
    // float-valued grid (the choice is recorded in Volume::metadata["vdb_grid"]).
    std::string grid;
};

enum class VolumeFormat { raw, nrrd, metaimage, nifti, tiff, dicom, vdb };

// Picks the format from the content (magic bytes) first, then the extension.
VolumeFormat detect_volume_format(const std::string& path, const VolumeReadOptions& options);

Volume read_volume(const std::string& path, const VolumeReadOptions& options = {});

// Writes an attached-header NRRD (gzip encoding if gzip) with space origin and directions,
// atomically (temporary file, then rename).
void write_nrrd(const Volume& volume, const std::string& path, bool gzip = true);

}  // namespace voxray
