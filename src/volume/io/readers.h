// The per-format readers behind read_volume (read_volume.cpp dispatches). Each validates its
// header completely, then allocates the Volume, then reads the payload through data_stream.h.
#pragma once

#include <string>
#include <vector>

#include "data_stream.h"
#include "text_header.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::io {

Volume read_raw(const std::string& path, const VolumeReadOptions& options);
Volume read_nrrd(const std::string& path, const VolumeReadOptions& options);
Volume read_metaimage(const std::string& path, const VolumeReadOptions& options);
Volume read_nifti(const std::string& path, const VolumeReadOptions& options);
Volume read_tiff_stack(const std::string& path, const VolumeReadOptions& options);
Volume read_dicom(const std::string& path, const VolumeReadOptions& options);  // dicom_reader.cpp
Volume read_vdb(const std::string& path, const VolumeReadOptions& options);

// Data file names as NRRD and MetaImage list them (data_files.cpp):
//   printf form "slice%03d.raw 1 40 1" -> slice001.raw ... slice040.raw
// `words` are the tokens of the value; throws at their columns on a bad pattern or range.
std::vector<std::string> expand_file_pattern(const TextHeader& h, int line, const std::vector<Token>& words);
// A relative data file name is relative to the header's folder.
std::string resolve_beside(const std::string& header_path, std::string_view name);

// Allocates the volume after the size check (the only way readers create one).
Volume allocate_volume(const int64_t dims[3], VoxelType type, const VolumeReadOptions& options,
                       const SourceLoc& sizes_at);

}  // namespace voxray::io
