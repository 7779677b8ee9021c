// NIfTI-1 reader on headers built here: sform, qform, pixdim only, both byte orders, .nii.gz,
// scl_slope recorded, unsupported datatypes rejected.
#include <nifti/nifti1.h>

#include "io_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

nifti_1_header base_header(short datatype, short bitpix) {
    nifti_1_header h{};
    h.sizeof_hdr = 348;
    h.dim[0] = 3; h.dim[1] = 3; h.dim[2] = 4; h.dim[3] = 5;
    for (int i = 4; i < 8; ++i) h.dim[i] = 1;
    h.datatype = datatype;
    h.bitpix = bitpix;
    h.pixdim[0] = 1; h.pixdim[1] = 0.5f; h.pixdim[2] = 2; h.pixdim[3] = 3;
    h.vox_offset = 352;
    h.xyzt_units = NIFTI_UNITS_MM;
    std::memcpy(h.magic, "n+1", 4);
    return h;
}

std::string nii(const nifti_1_header& h, const std::string& data) {
    return test::to_bytes(&h, sizeof h) + std::string(4, '\0') + data;
}

TEST(NiftiReader, PixdimOnlyLittleEndian) {
    TempDir dir;
    auto vals = test::ramp<int16_t>(3, 4, 5);
    test::write_file(dir.file("a.nii"), nii(base_header(DT_INT16, 16), test::to_bytes(vals)));
    Volume v = read_volume(dir.file("a.nii"));
    EXPECT_EQ(v.type(), VoxelType::i16);
    EXPECT_EQ(v.value(2, 3, 4), 432);
    test::expect_vec_near(v.geometry().world_from_index({1, 1, 1}), {0.5, 2, 3});
    EXPECT_EQ(v.space, "");
}

TEST(NiftiReader, BigEndianGzipWithSform) {
    TempDir dir;
    auto h = base_header(DT_UINT16, 16);
    h.sform_code = NIFTI_XFORM_SCANNER_ANAT;
    // i -> -x * 0.5, j -> +z * 2, k -> +y * 3, origin (10, 20, 30)
    float sx[4] = {-0.5f, 0, 0, 10}, sy[4] = {0, 0, 3, 20}, sz[4] = {0, 2, 0, 30};
    std::memcpy(h.srow_x, sx, 16); std::memcpy(h.srow_y, sy, 16); std::memcpy(h.srow_z, sz, 16);
    h.scl_slope = 2.0f; h.scl_inter = -1024.0f;
    std::string le = test::to_bytes(&h, sizeof h);
    // Byte-swap the fields by round-tripping through a helper: easiest is to swap every 2/4-byte
    // field we set. Swap the whole struct field by field.
    auto sw = [&](size_t off, size_t n) { std::reverse(le.begin() + long(off), le.begin() + long(off + n)); };
    sw(offsetof(nifti_1_header, sizeof_hdr), 4);
    for (int i = 0; i < 8; ++i) sw(offsetof(nifti_1_header, dim) + 2 * size_t(i), 2);
    for (int i = 0; i < 8; ++i) sw(offsetof(nifti_1_header, pixdim) + 4 * size_t(i), 4);
    for (size_t off : {offsetof(nifti_1_header, datatype), offsetof(nifti_1_header, bitpix),
                       offsetof(nifti_1_header, sform_code), offsetof(nifti_1_header, qform_code)})
        sw(off, 2);
    for (size_t off : {offsetof(nifti_1_header, vox_offset), offsetof(nifti_1_header, scl_slope),
                       offsetof(nifti_1_header, scl_inter)})
        sw(off, 4);
    for (int i = 0; i < 4; ++i)
        for (size_t off : {offsetof(nifti_1_header, srow_x), offsetof(nifti_1_header, srow_y), offsetof(nifti_1_header, srow_z)})
            sw(off + 4 * size_t(i), 4);
    auto vals = test::ramp<uint16_t>(3, 4, 5);
    test::write_file(dir.file("b.nii.gz"), test::gzip_bytes(le + std::string(4, '\0') + test::to_bytes_swapped(vals)));
    Volume v = read_volume(dir.file("b.nii.gz"));
    EXPECT_EQ(v.value(1, 2, 3), 321);
    EXPECT_EQ(v.space, "right-anterior-superior");
    EXPECT_EQ(v.value_slope, 2.0);
    EXPECT_EQ(v.value_intercept, -1024.0);
    const GridGeometry& g = v.geometry();
    test::expect_vec_near(g.world_from_index({0, 0, 0}), {10, 20, 30});
    test::expect_vec_near(g.world_from_index({2, 0, 0}), {9, 20, 30});
    test::expect_vec_near(g.world_from_index({0, 3, 0}), {10, 20, 36});
    test::expect_vec_near(g.world_from_index({0, 0, 4}), {10, 32, 30});
}

TEST(NiftiReader, QformQuaternionAndQfac) {
    TempDir dir;
    auto h = base_header(DT_UINT8, 8);
    h.qform_code = NIFTI_XFORM_SCANNER_ANAT;
    // 90 degrees about z: b = c = 0, d = sin(45 deg); a = cos(45 deg). i -> +y, j -> -x.
    h.quatern_d = float(std::sqrt(0.5));
    h.qoffset_x = 1; h.qoffset_y = 2; h.qoffset_z = 3;
    h.pixdim[0] = -1;  // qfac: k axis flipped
    test::write_file(dir.file("q.nii"), nii(h, std::string(60, '\0')));
    const GridGeometry g = read_volume(dir.file("q.nii")).geometry();
    test::expect_vec_near(g.world_from_index({0, 0, 0}), {1, 2, 3}, 1e-6);
    test::expect_vec_near(g.world_from_index({2, 0, 0}), {1, 3, 3}, 1e-6);
    test::expect_vec_near(g.world_from_index({0, 1, 0}), {-1, 2, 3}, 1e-6);
    test::expect_vec_near(g.world_from_index({0, 0, 1}), {1, 2, 0}, 1e-6);
}

TEST(NiftiReader, RejectsUnsupportedDatatypesAndFourD) {
    TempDir dir;
    std::string p = dir.file("r.nii");
    test::write_file(p, nii(base_header(DT_FLOAT64, 64), std::string(480, '\0')));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + " (byte 70): datatype float64 is not supported",
                        test::error_of([&] { read_volume(p); }));
    test::write_file(p, nii(base_header(DT_RGB24, 24), std::string(180, '\0')));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "datatype RGB24 is not supported", test::error_of([&] { read_volume(p); }));
    auto h = base_header(DT_UINT8, 8);
    h.dim[0] = 4; h.dim[4] = 2;
    test::write_file(p, nii(h, std::string(120, '\0')));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "4-D NIfTI (dim[4] = 2) is not supported", test::error_of([&] { read_volume(p); }));
}

}  // namespace
}  // namespace voxray
