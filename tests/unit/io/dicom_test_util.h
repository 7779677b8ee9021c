// Writing DICOM test series with GDCM's gdcm::Writer from a data set built tag by tag (so the
// test controls exactly what the file says), and comparing a DICOM read against ground truth:
// the same volume written as NRRD by write_nrrd and read back, matched voxel by voxel through
// the index<->world mapping of both.
#pragma once

#include <gdcmItem.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmWriter.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "io_test_util.h"
#include "voxray/volume/volume.h"

namespace voxray::test {

// A volume with a known integer field: every voxel differs from its neighbours along each axis,
// so a slip in slice order or in-plane flip shows.
inline Volume dicom_phantom(Vec3i dims, Vec3d spacing, Vec3d origin, Mat3d direction, VoxelType type = VoxelType::i16,
                            int offset = -1000) {
    GridGeometry g;
    g.dims = dims, g.spacing = spacing, g.origin = origin, g.direction = direction;
    Volume v(g, type);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.set_value(i, j, k, offset + 3 * i + 17 * j + 101 * k);
    v.update_range();
    return v;
}

// A rotation about an oblique axis, for a non-axial orientation.
inline Mat3d oblique_rotation() {
    const Vec3d axis = glm::normalize(Vec3d(1, 2, 3));
    const double a = 0.4;
    const double c = std::cos(a), s = std::sin(a), t = 1 - c;
    const Vec3d& u = axis;
    return Mat3d(Vec3d(t * u.x * u.x + c, t * u.x * u.y + s * u.z, t * u.x * u.z - s * u.y),
                 Vec3d(t * u.x * u.y - s * u.z, t * u.y * u.y + c, t * u.y * u.z + s * u.x),
                 Vec3d(t * u.x * u.z + s * u.y, t * u.y * u.z - s * u.x, t * u.z * u.z + c));
}

struct DicomSliceSpec {
    std::string series_uid = "1.2.826.0.1.3680043.2.1125.1";
    std::string modality = "CT", description = "test series";
    int instance = 1;
    Vec3d position{0.0};
    Vec3d row_dir{1, 0, 0}, col_dir{0, 1, 0};
    double row_spacing = 1.0, col_spacing = 1.0;
    double slope = 1.0, intercept = 0.0;
    bool write_rescale = true;
    int rows = 0, columns = 0;
    int frames = 1;
    bool is_signed = true;  // 16-bit stored pixels, signed or not
    std::vector<uint16_t> pixels;  // rows * columns * frames, as stored (bit pattern)
    // Enhanced multi-frame: per-frame positions and rescale (size == frames) instead of the root tags.
    std::vector<Vec3d> frame_positions;
    std::vector<double> frame_intercepts;
};

inline std::string ds_text(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}
inline std::string ds_list(std::initializer_list<double> vs) {
    std::string s;
    for (double v : vs) s += (s.empty() ? "" : "\\") + ds_text(v);
    return s;
}

inline void put_text(gdcm::DataSet& ds, uint16_t g, uint16_t e, gdcm::VR vr, std::string v) {
    if (v.size() % 2) v += vr == gdcm::VR::UI ? '\0' : ' ';
    gdcm::DataElement de(gdcm::Tag(g, e));
    de.SetVR(vr);
    de.SetByteValue(v.data(), uint32_t(v.size()));
    ds.Replace(de);
}
inline void put_us(gdcm::DataSet& ds, uint16_t g, uint16_t e, uint16_t v) {
    gdcm::DataElement de(gdcm::Tag(g, e));
    de.SetVR(gdcm::VR::US);
    de.SetByteValue(reinterpret_cast<const char*>(&v), 2);
    ds.Replace(de);
}
// A sequence of one item per data set.
inline void put_sequence(gdcm::DataSet& ds, uint16_t g, uint16_t e, const std::vector<gdcm::DataSet>& items) {
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems;
    sq->SetLengthToUndefined();
    for (const gdcm::DataSet& nested : items) {
        gdcm::Item item;
        item.SetVLToUndefined();
        item.SetNestedDataSet(nested);
        sq->AddItem(item);
    }
    gdcm::DataElement de(gdcm::Tag(g, e));
    de.SetVR(gdcm::VR::SQ);
    de.SetValue(*sq);
    de.SetVLToUndefined();
    ds.Replace(de);
}
inline gdcm::DataSet single(uint16_t g, uint16_t e, gdcm::VR vr, const std::string& v) {
    gdcm::DataSet d;
    put_text(d, g, e, vr, v);
    return d;
}

inline void write_dicom_slice(const std::string& path, const DicomSliceSpec& s) {
    gdcm::Writer w;
    gdcm::File& file = w.GetFile();
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = file.GetDataSet();
    const bool enhanced = !s.frame_positions.empty();
    put_text(ds, 0x0008, 0x0016, gdcm::VR::UI, enhanced ? "1.2.840.10008.5.1.4.1.1.2.1" : "1.2.840.10008.5.1.4.1.1.2");
    put_text(ds, 0x0008, 0x0018, gdcm::VR::UI, s.series_uid + "." + std::to_string(s.instance));
    put_text(ds, 0x0008, 0x0060, gdcm::VR::CS, s.modality);
    put_text(ds, 0x0008, 0x103E, gdcm::VR::LO, s.description);
    put_text(ds, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1125.9");
    put_text(ds, 0x0020, 0x000E, gdcm::VR::UI, s.series_uid);
    put_text(ds, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(s.instance));
    const std::string iop = ds_list({s.row_dir.x, s.row_dir.y, s.row_dir.z, s.col_dir.x, s.col_dir.y, s.col_dir.z});
    const std::string spacing = ds_list({s.row_spacing, s.col_spacing});
    if (!enhanced) {
        put_text(ds, 0x0020, 0x0032, gdcm::VR::DS, ds_list({s.position.x, s.position.y, s.position.z}));
        put_text(ds, 0x0020, 0x0037, gdcm::VR::DS, iop);
        put_text(ds, 0x0028, 0x0030, gdcm::VR::DS, spacing);
        if (s.write_rescale) {
            put_text(ds, 0x0028, 0x1052, gdcm::VR::DS, ds_text(s.intercept));
            put_text(ds, 0x0028, 0x1053, gdcm::VR::DS, ds_text(s.slope));
        }
    } else {
        put_text(ds, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(s.frames));
        gdcm::DataSet shared;
        put_sequence(shared, 0x0020, 0x9116, {single(0x0020, 0x0037, gdcm::VR::DS, iop)});
        put_sequence(shared, 0x0028, 0x9110, {single(0x0028, 0x0030, gdcm::VR::DS, spacing)});
        put_sequence(ds, 0x5200, 0x9229, {shared});
        std::vector<gdcm::DataSet> per_frame;
        for (int f = 0; f < s.frames; ++f) {
            gdcm::DataSet item;
            const Vec3d& p = s.frame_positions[size_t(f)];
            put_sequence(item, 0x0020, 0x9113, {single(0x0020, 0x0032, gdcm::VR::DS, ds_list({p.x, p.y, p.z}))});
            gdcm::DataSet vt;
            put_text(vt, 0x0028, 0x1052, gdcm::VR::DS, ds_text(s.frame_intercepts.empty() ? 0.0 : s.frame_intercepts[size_t(f)]));
            put_text(vt, 0x0028, 0x1053, gdcm::VR::DS, "1");
            put_text(vt, 0x0028, 0x1054, gdcm::VR::LO, "HU");
            put_sequence(item, 0x0028, 0x9145, {vt});
            per_frame.push_back(item);
        }
        put_sequence(ds, 0x5200, 0x9230, per_frame);
    }
    put_us(ds, 0x0028, 0x0002, 1);
    put_text(ds, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
    put_us(ds, 0x0028, 0x0010, uint16_t(s.rows));
    put_us(ds, 0x0028, 0x0011, uint16_t(s.columns));
    put_us(ds, 0x0028, 0x0100, 16);
    put_us(ds, 0x0028, 0x0101, 16);
    put_us(ds, 0x0028, 0x0102, 15);
    put_us(ds, 0x0028, 0x0103, s.is_signed ? 1 : 0);
    gdcm::DataElement px(gdcm::Tag(0x7FE0, 0x0010));
    px.SetVR(gdcm::VR::OW);
    px.SetByteValue(reinterpret_cast<const char*>(s.pixels.data()), uint32_t(s.pixels.size() * 2));
    ds.Replace(px);
    w.SetFileName(path.c_str());
    if (!w.Write()) throw Error(path + ": gdcm::Writer failed");
}

// Stored pixels of slice k of `v` (values converted back through slope/intercept).
inline std::vector<uint16_t> stored_slice(const Volume& v, int k, double slope = 1.0, double intercept = 0.0) {
    std::vector<uint16_t> out;
    for (int j = 0; j < v.dims().y; ++j)
        for (int i = 0; i < v.dims().x; ++i) {
            const long s = std::lround((v.value(i, j, k) - intercept) / slope);
            out.push_back(uint16_t(int16_t(s)));
        }
    return out;
}

// One file per slice of `v` (its geometry becomes IPP/IOP/PixelSpacing), named by `name(k)`.
inline void write_dicom_series(const Volume& v, const std::string& dir, const std::function<std::string(int)>& name,
                               DicomSliceSpec base = {}) {
    const GridGeometry& g = v.geometry();
    for (int k = 0; k < v.dims().z; ++k) {
        DicomSliceSpec s = base;
        s.instance = k + 1;
        s.rows = v.dims().y, s.columns = v.dims().x;
        s.row_dir = g.direction[0], s.col_dir = g.direction[1];
        s.col_spacing = g.spacing.x, s.row_spacing = g.spacing.y;
        s.position = g.world_from_index(Vec3d(0, 0, k));
        s.pixels = stored_slice(v, k, s.slope, s.intercept);
        write_dicom_slice(dir + "/" + name(k), s);
    }
}

// Every voxel of `got` equals the voxel of `truth` at the same world position, and both cover
// the same samples (same count; every position of `got` is a sample of `truth`).
inline void expect_same_world_voxels(const Volume& got, const Volume& truth, double tol = 0.0) {
    ASSERT_EQ(got.voxel_count(), truth.voxel_count());
    int failures = 0;
    for (int k = 0; k < got.dims().z; ++k)
        for (int j = 0; j < got.dims().y; ++j)
            for (int i = 0; i < got.dims().x; ++i) {
                const Vec3d world = got.geometry().world_from_index(Vec3d(i, j, k));
                const Vec3d q = truth.geometry().index_from_world(world);
                const Vec3i r(int(std::lround(q.x)), int(std::lround(q.y)), int(std::lround(q.z)));
                const bool on_grid = glm::length(q - Vec3d(r)) < 1e-4 && r.x >= 0 && r.y >= 0 && r.z >= 0 &&
                                     r.x < truth.dims().x && r.y < truth.dims().y && r.z < truth.dims().z;
                if (!on_grid || std::abs(got.value(i, j, k) - truth.value(r.x, r.y, r.z)) > tol) {
                    if (++failures <= 5)
                        ADD_FAILURE() << "voxel (" << i << "," << j << "," << k << ") at world (" << world.x << ", "
                                      << world.y << ", " << world.z << ") -> truth index (" << q.x << ", " << q.y
                                      << ", " << q.z << "): got " << got.value(i, j, k)
                                      << (on_grid ? " truth " + std::to_string(truth.value(r.x, r.y, r.z)) : " off the grid");
                }
            }
    EXPECT_EQ(failures, 0);
}

// The ground truth: `v` written by write_nrrd and read back by read_volume.
inline Volume nrrd_truth(const Volume& v, const TempDir& tmp) {
    const std::string p = tmp.file("truth.nrrd");
    write_nrrd(v, p);
    return read_volume(p);
}

}  // namespace voxray::test
