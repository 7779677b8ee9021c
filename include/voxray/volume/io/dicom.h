// DICOM series: listing what a folder (or DICOMDIR, or one file) holds, for `voxray info DIR`
// and for choosing a series. Reading goes through read_volume (VolumeFormat::dicom) with
// VolumeReadOptions::dicom_series / dicom_resample; docs/dicom.md describes what is read.
#pragma once

#include <string>
#include <vector>

#include "voxray/volume/io/read_volume.h"

namespace voxray {

struct DicomSeriesInfo {
    int number = 0;           // 1-based, in listing order (the N of --series N)
    std::string uid;          // SeriesInstanceUID (0020,000E)
    std::string description;  // SeriesDescription (0008,103E), may be empty
    std::string modality;     // Modality (0008,0060), e.g. "CT"
    int rows = 0, columns = 0;
    int slices = 0;           // frames over all files (a multi-frame file counts its frames)
    std::vector<std::string> files;
};

// Every series under `path` (a folder, searched recursively; a DICOMDIR; or one DICOM file),
// in a stable order (modality, then UID). Files that are not DICOM are skipped; none at all is an
// error.
std::vector<DicomSeriesInfo> list_dicom_series(const std::string& path);

// The series `selector` names (a UID or its 1-based number; empty: the CT series with the most
// slices, else the series with the most slices). Throws naming the known series when none matches.
const DicomSeriesInfo& choose_dicom_series(const std::vector<DicomSeriesInfo>& series, const std::string& selector,
                                           const std::string& path);

// True when `path` is a DICOM file ("DICM" at byte 128), a DICOMDIR, or a folder holding one.
bool is_dicom_path(const std::string& path);

}  // namespace voxray
