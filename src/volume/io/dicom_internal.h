// Shared pieces of the DICOM reader (docs/dicom.md): what one frame says about itself, the
// geometry plan made from all frames of a series, and the steps that make a Volume of them.
//   dicom_structure.cpp    element headers checked before GDCM parses a file
//   dicom_tags.cpp         tag values from a GDCM data set, missing tags named (gggg,eeee)
//   dicom_series_scan.cpp  folder / DICOMDIR / file -> frame headers grouped by series
//   dicom_geometry.cpp     sorting along the normal, spacing, tilt, duplicates (pure functions)
//   dicom_resample.cpp     irregular stacks onto a regular grid (pure functions)
//   dicom_reader.cpp       pixels, rescale, voxel type, the Volume
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/core/math.h"
#include "voxray/volume/io/dicom.h"

namespace voxray::io {

// One frame of a series: a single-frame file, or one frame of an enhanced multi-frame object.
struct DicomFrame {
    std::string file;
    int frame = 0;                 // index in a multi-frame file
    int frames_in_file = 1;
    Vec3d position{0.0};           // ImagePositionPatient: centre of the first pixel, LPS mm
    Vec3d row_dir{1, 0, 0};        // ImageOrientationPatient[0..2]: along a row (column index i)
    Vec3d col_dir{0, 1, 0};        // ImageOrientationPatient[3..5]: down a column (row index j)
    double row_spacing = 1.0;      // PixelSpacing[0]: between rows (along j)
    double col_spacing = 1.0;      // PixelSpacing[1]: between columns (along i)
    int rows = 0, columns = 0;
    double slope = 1.0, intercept = 0.0;  // RescaleSlope / RescaleIntercept
    double slice_thickness = 0.0;  // only for a single-frame series (no positions to measure)
};

// What a file's header says, enough to group, list and plan without decoding pixels.
struct DicomFileHeader {
    std::string file;
    std::string series_uid, description, modality;
    int bits_allocated = 0, pixel_representation = 0, samples_per_pixel = 1;
    std::string photometric;
    // Where the pixel data's value starts: native (not encapsulated) data cut short is caught
    // before decoding (GDCM pads a short read).
    bool encapsulated = false;
    uint64_t pixel_value_offset = 0;
    std::vector<DicomFrame> frames;
};

// Checks every element header of a Part 10 file (dicom_structure.cpp) so that GDCM, whose
// assertions abort on malformed input, only ever sees well-formed files. Throws
// "file (byte N): ..." naming the element.
void check_dicom_structure(const std::string& file);

// Header of one file, read up to the pixel data. Throws voxray::Error naming the file and any
// missing required tag.
DicomFileHeader read_dicom_header(const std::string& file);
// Files of `path` that hold DICOM data (folder: recursively; DICOMDIR: its IMAGE records).
std::vector<std::string> dicom_files_of(const std::string& path);
bool has_dicm_magic(const std::string& file);
bool is_dicomdir_name(const std::string& path);

// The series a read uses: headers of its files, after choosing by VolumeReadOptions.
struct DicomSeries {
    DicomSeriesInfo info;
    std::vector<DicomFileHeader> headers;
};
std::vector<DicomSeries> scan_dicom_series(const std::string& path);

// How the frames of a series make a grid.
struct DicomStackPlan {
    std::vector<size_t> order;     // frame indices, sorted along the normal; duplicates dropped
    std::vector<double> offsets;   // position along the normal of each ordered frame, mm
    Vec3d origin{0.0};             // position of the first ordered frame
    Mat3d direction{1.0};          // columns: row_dir, col_dir, normal (right-handed)
    Vec3d spacing{1.0};            // col_spacing, row_spacing, slice gap (mean)
    bool regular = true;           // false: needs resampling (the caller asked for it)
    std::vector<std::string> warnings;
};

// Checks and sorts the frames. `same_pixels(a, b)` says whether two frames at one position hold
// the same pixels (a duplicate is dropped with a warning; different pixels are an error).
// Mixed orientation, size or pixel spacing, irregular gaps (a missing slice) and positions off
// the normal (gantry tilt) throw voxray::Error naming the frames -- unless `resample`, when all
// but mixed orientations give a plan with regular = false and a warning.
DicomStackPlan plan_dicom_stack(const std::vector<DicomFrame>& frames, bool resample,
                                const std::function<bool(size_t, size_t)>& same_pixels);

// "file" or "file (frame N)", for messages.
std::string frame_name(const DicomFrame& f);

// The regular grid a resampled stack lands on: the first frame's in-plane grid, along the
// normal from the first to the last offset at the smallest gap.
struct ResampleGrid {
    Vec3i dims{0};
    Vec3d origin{0.0}, spacing{1.0};
    Mat3d direction{1.0};
};
ResampleGrid resample_grid(const std::vector<DicomFrame>& frames, const DicomStackPlan& plan);
// Fills `out` (dims.x*dims.y*dims.z, x fastest) from the ordered frames' physical values
// (`pixels[n]` belongs to frames[plan.order[n]]): bilinear within each frame, linear between the
// two frames around each point along the normal; points outside every frame get `background`.
void resample_stack(const std::vector<DicomFrame>& frames, const DicomStackPlan& plan,
                    const std::vector<std::vector<float>>& pixels, const ResampleGrid& grid, float background,
                    float* out);

}  // namespace voxray::io
