// Reading one DICOM series into a Volume: choose the series, plan the grid from the headers
// (dicom_geometry.cpp), check the size against the memory cap, decode each file once through
// gdcm::ImageReader (which decodes JPEG lossless, JPEG-LS, JPEG 2000 and RLE with GDCM's own
// codecs), then apply RescaleSlope/RescaleIntercept.
//
// Voxel type (docs/dicom.md): without a rescale the stored type is kept. With integral slopes
// and intercepts (the usual CT: 1 and -1024) the values are whole numbers, so they go into the
// narrowest integer type holding the volume's actual range (u16 with -1024 becomes i16 when the
// values fit, else i32) -- never widened further than the data needs. Any fractional slope or
// intercept, or a range beyond i32, gives f32. Resampled stacks are f32.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>

#include <gdcmImage.h>
#include <gdcmImageReader.h>

#include "dicom_internal.h"
#include "readers.h"

namespace voxray::io {
namespace {

VoxelType stored_type(const DicomFileHeader& h) {
    const bool s = h.pixel_representation == 1;
    switch (h.bits_allocated) {
        case 8: return s ? VoxelType::i8 : VoxelType::u8;
        case 16: return s ? VoxelType::i16 : VoxelType::u16;
        default: return s ? VoxelType::i32 : VoxelType::u32;
    }
}

// Every frame's pixels of one file, in the stored type (frames contiguous).
std::vector<char> decode_file(const DicomFileHeader& h, const VolumeReadOptions& options) {
    const DicomFrame& f = h.frames.front();
    const int64_t dims[3] = {f.columns, f.rows, int64_t(h.frames.size())};
    const uint64_t bytes = checked_volume_bytes(dims, stored_type(h), options.memory_cap_bytes, SourceLoc{h.file});
    if (!h.encapsulated) {
        std::error_code ec;
        const uint64_t size = std::filesystem::file_size(h.file, ec);
        const uint64_t start = h.pixel_value_offset;
        if (!ec && size < start + bytes)
            throw Error(h.file + ": truncated pixel data: Columns x Rows x frames x " + std::to_string(h.bits_allocated / 8) +
                        " bytes needs " + std::to_string(bytes) + " bytes of (7FE0,0010) from byte " + std::to_string(start) +
                        ", the file holds " + std::to_string(size > start ? size - start : 0));
    }
    gdcm::ImageReader reader;
    reader.SetFileName(h.file.c_str());
    bool ok = false;
    try {
        ok = reader.Read();
    } catch (const std::exception& e) {
        throw Error(h.file + ": pixel data (7FE0,0010) could not be read (GDCM: " + e.what() + ")");
    }
    if (!ok) throw Error(h.file + ": pixel data (7FE0,0010) is truncated or corrupt (GDCM could not read the image)");
    const gdcm::Image& image = reader.GetImage();
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    const gdcm::Tag pixel_data(0x7FE0, 0x0010);
    if (ds.FindDataElement(pixel_data)) {
        // Uncompressed pixel data must hold every byte the header promises.
        const gdcm::ByteValue* bv = ds.GetDataElement(pixel_data).GetByteValue();
        if (bv && bv->GetLength() < bytes)
            throw Error(h.file + ": truncated pixel data: (7FE0,0010) holds " + std::to_string(bv->GetLength()) +
                        " bytes, Columns x Rows x frames x " + std::to_string(h.bits_allocated / 8) + " bytes needs " +
                        std::to_string(bytes));
    }
    const unsigned frames = image.GetNumberOfDimensions() >= 3 ? image.GetDimension(2) : 1;
    if (image.GetDimension(0) != unsigned(f.columns) || image.GetDimension(1) != unsigned(f.rows) ||
        frames != h.frames.size())
        throw Error(h.file + ": the decoded image is " + std::to_string(image.GetDimension(0)) + " x " +
                    std::to_string(image.GetDimension(1)) + " x " + std::to_string(frames) +
                    " but the header says " + std::to_string(f.columns) + " x " + std::to_string(f.rows) + " x " +
                    std::to_string(h.frames.size()));
    if (image.GetBufferLength() != bytes)
        throw Error(h.file + ": GDCM decodes " + std::to_string(image.GetBufferLength()) + " bytes, expected " +
                    std::to_string(bytes));
    std::vector<char> out(bytes);
    bool decoded = false;
    try {
        decoded = image.GetBuffer(out.data());
    } catch (const std::exception&) {
    }
    if (!decoded)
        throw Error(h.file + ": pixel data (7FE0,0010) could not be decoded (transfer syntax " +
                    std::string(gdcm::TransferSyntax::GetTSString(image.GetTransferSyntax())) + ")");
    return out;
}

struct FrameRef {
    size_t header = 0;
    int frame = 0;
};

// The integer type of the given size order that holds [lo, hi], or f32.
VoxelType integer_type_for(double lo, double hi) {
    for (VoxelType t : {VoxelType::u8, VoxelType::i8, VoxelType::u16, VoxelType::i16, VoxelType::i32}) {
        double tlo = 0, thi = 0;
        visit_voxel_type(t, [&](auto v) {
            using T = decltype(v);
            tlo = double(std::numeric_limits<T>::lowest()), thi = double(std::numeric_limits<T>::max());
        });
        if (lo >= tlo && hi <= thi) return t;
    }
    return VoxelType::f32;
}

void say(const VolumeReadOptions& options, const std::string& line) {
    if (!options.quiet) std::cerr << "voxray: " << line << "\n";
}

}  // namespace

Volume read_dicom(const std::string& path, const VolumeReadOptions& options) {
    std::vector<DicomSeries> all = scan_dicom_series(path);
    std::vector<DicomSeriesInfo> infos;
    for (const DicomSeries& s : all) infos.push_back(s.info);
    const DicomSeriesInfo& chosen = choose_dicom_series(infos, options.dicom_series, path);
    const DicomSeries& series = all[size_t(chosen.number) - 1];
    if (all.size() > 1 || !options.dicom_series.empty())
        say(options, "DICOM series " + std::to_string(chosen.number) + " of " + std::to_string(all.size()) + ": " +
                         chosen.uid + " " + chosen.modality + " '" + chosen.description + "' (" +
                         std::to_string(chosen.slices) + " slices" +
                         (options.dicom_series.empty() ? "; by default the largest CT series, choose with --series" : "") + ")");

    std::vector<DicomFrame> frames;
    std::vector<FrameRef> refs;
    const DicomFileHeader& h0 = series.headers.front();
    for (size_t h = 0; h < series.headers.size(); ++h) {
        const DicomFileHeader& hd = series.headers[h];
        if (hd.bits_allocated != h0.bits_allocated || hd.pixel_representation != h0.pixel_representation)
            throw Error("DICOM series mixes pixel formats: " + h0.file + " has BitsAllocated " +
                        std::to_string(h0.bits_allocated) + ", PixelRepresentation " +
                        std::to_string(h0.pixel_representation) + "; " + hd.file + " has " +
                        std::to_string(hd.bits_allocated) + ", " + std::to_string(hd.pixel_representation));
        for (const DicomFrame& f : hd.frames) {
            frames.push_back(f);
            refs.push_back({h, f.frame});
        }
    }
    const VoxelType stype = stored_type(h0);
    const size_t esize = voxel_size(stype);
    {
        const int64_t dims[3] = {frames[0].columns, frames[0].rows, int64_t(frames.size())};
        checked_volume_bytes(dims, stype, options.memory_cap_bytes, SourceLoc{path});
    }
    auto frame_bytes = [&](size_t i) { return size_t(frames[i].rows) * size_t(frames[i].columns) * esize; };
    auto same_pixels = [&](size_t a, size_t b) {
        std::vector<char> pa = decode_file(series.headers[refs[a].header], options);
        std::vector<char> pb = decode_file(series.headers[refs[b].header], options);
        if (frame_bytes(a) != frame_bytes(b)) return false;
        return std::memcmp(pa.data() + size_t(refs[a].frame) * frame_bytes(a),
                           pb.data() + size_t(refs[b].frame) * frame_bytes(b), frame_bytes(a)) == 0;
    };
    const DicomStackPlan plan = plan_dicom_stack(frames, options.dicom_resample, same_pixels);
    for (const std::string& w : plan.warnings) say(options, "warning: " + w);
    if (h0.photometric == "MONOCHROME1")
        say(options, "warning: " + h0.file + " is MONOCHROME1 (high values display dark); voxels kept as stored");

    // Where each kept frame goes: slice k of the volume.
    std::vector<int64_t> slice_of(frames.size(), -1);
    for (size_t k = 0; k < plan.order.size(); ++k) slice_of[plan.order[k]] = int64_t(k);
    std::vector<std::vector<size_t>> frames_of_header(series.headers.size());
    for (size_t i = 0; i < frames.size(); ++i) frames_of_header[refs[i].header].push_back(i);

    bool identity = true, integral = true;
    for (size_t i : plan.order) {
        identity &= frames[i].slope == 1.0 && frames[i].intercept == 0.0;
        integral &= frames[i].slope == std::floor(frames[i].slope) && frames[i].intercept == std::floor(frames[i].intercept);
    }
    // Calls f(p, value) for the n stored values of frame `frame` at src (one type dispatch per slice).
    auto each_physical = [&](size_t frame, const char* src, size_t n, auto&& f) {
        const double slope = frames[frame].slope, intercept = frames[frame].intercept;
        visit_voxel_type(stype, [&](auto t) {
            using T = decltype(t);
            for (size_t p = 0; p < n; ++p) {
                T x;
                std::memcpy(&x, src + p * sizeof(T), sizeof(T));
                f(p, double(x) * slope + intercept);
            }
        });
    };

    Volume vol;
    const std::string unit = chosen.modality == "CT" ? "HU" : "";
    if (!plan.regular) {
        // Physical values of every kept frame, then the regular grid.
        const ResampleGrid grid = resample_grid(frames, plan);
        const int64_t dims[3] = {grid.dims.x, grid.dims.y, grid.dims.z};
        // The grid and the frames' values as f32 exist together: half the cap each.
        checked_volume_bytes(dims, VoxelType::f32, options.memory_cap_bytes / 2, SourceLoc{path});
        const int64_t input[3] = {frames[0].columns, frames[0].rows, int64_t(plan.order.size())};
        checked_volume_bytes(input, VoxelType::f32, options.memory_cap_bytes / 2, SourceLoc{path});
        std::vector<std::vector<float>> px(plan.order.size());
        float background = std::numeric_limits<float>::max();
        for (size_t h = 0; h < series.headers.size(); ++h) {
            std::vector<char> buf = decode_file(series.headers[h], options);
            for (size_t i : frames_of_header[h]) {
                if (slice_of[i] < 0) continue;
                const size_t n = size_t(frames[i].rows) * size_t(frames[i].columns);
                std::vector<float>& dst = px[size_t(slice_of[i])];
                dst.resize(n);
                const char* src = buf.data() + size_t(frames[i].frame) * frame_bytes(i);
                each_physical(i, src, n, [&](size_t p, double v) {
                    dst[p] = float(v);
                    background = std::min(background, dst[p]);
                });
            }
        }
        vol = allocate_volume(dims, VoxelType::f32, options, SourceLoc{path});
        vol.geometry().origin = grid.origin;
        vol.geometry().spacing = grid.spacing;
        vol.geometry().direction = grid.direction;
        resample_stack(frames, plan, px, grid, background, vol.data<float>());
    } else {
        const int64_t dims[3] = {frames[0].columns, frames[0].rows, int64_t(plan.order.size())};
        Volume stored = allocate_volume(dims, stype, options, SourceLoc{path});
        const size_t slice_bytes = frame_bytes(0);
        for (size_t h = 0; h < series.headers.size(); ++h) {
            std::vector<char> buf = decode_file(series.headers[h], options);
            for (size_t i : frames_of_header[h])
                if (slice_of[i] >= 0)
                    std::memcpy(stored.bytes().data() + size_t(slice_of[i]) * slice_bytes,
                                buf.data() + size_t(frames[i].frame) * slice_bytes, slice_bytes);
        }
        if (identity) {
            vol = std::move(stored);
        } else {
            double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
            const size_t per_slice = size_t(dims[0]) * size_t(dims[1]);
            auto slice = [&](size_t k) { return reinterpret_cast<const char*>(stored.bytes().data()) + k * slice_bytes; };
            for (size_t k = 0; k < plan.order.size(); ++k)
                each_physical(plan.order[k], slice(k), per_slice, [&](size_t, double v) { lo = std::min(lo, v), hi = std::max(hi, v); });
            const VoxelType target = integral ? integer_type_for(lo, hi) : VoxelType::f32;
            vol = allocate_volume(dims, target, options, SourceLoc{path});
            visit_voxel_type(target, [&](auto t) {
                using T = decltype(t);
                T* dst = vol.data<T>();
                for (size_t k = 0; k < plan.order.size(); ++k)
                    each_physical(plan.order[k], slice(k), per_slice,
                                  [&](size_t p, double v) { dst[k * per_slice + p] = T(v); });
            });
        }
        vol.geometry().origin = plan.origin;
        vol.geometry().spacing = plan.spacing;
        vol.geometry().direction = plan.direction;
    }
    vol.space = "left-posterior-superior";
    vol.value_unit = unit;
    vol.metadata["SeriesInstanceUID"] = chosen.uid;
    vol.metadata["Modality"] = chosen.modality;
    if (!chosen.description.empty()) vol.metadata["SeriesDescription"] = chosen.description;
    vol.metadata["DICOM files"] = std::to_string(chosen.files.size());
    if (!plan.warnings.empty()) vol.metadata["DICOM warnings"] = std::to_string(plan.warnings.size());
    std::filesystem::path p(path);
    vol.name = !chosen.description.empty() ? chosen.description : p.filename().string();
    return vol;
}

}  // namespace voxray::io
