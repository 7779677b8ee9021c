// --series and --dicom-resample, shared by the commands that read volumes (docs/dicom.md).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

struct DicomArgs {
    std::string series;
    bool resample = false;
};

inline void add_dicom_options(CLI::App* sub, DicomArgs& a) {
    sub->add_option("--series", a.series,
                    "DICOM folder: the series to read, a SeriesInstanceUID or its number in `voxray info DIR` "
                    "(default: the largest CT series)");
    sub->add_flag("--dicom-resample", a.resample,
                  "DICOM: resample missing slices, irregular spacing and gantry tilt onto a regular grid "
                  "instead of refusing them");
}

inline void apply_dicom_options(const DicomArgs& a, VolumeReadOptions& ro, bool quiet) {
    ro.dicom_series = a.series;
    ro.dicom_resample = a.resample;
    ro.quiet = quiet;
}

}  // namespace voxray::app
