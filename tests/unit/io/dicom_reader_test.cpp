// DICOM series read through read_volume, against ground truth that does not come from the DICOM
// reader: the same phantom written by write_nrrd and read back, compared voxel by voxel at equal
// world positions (so origin, spacing, direction and slice order are all checked at once).
#include <algorithm>
#include <random>

#include "dicom_test_util.h"
#include "voxray/volume/io/dicom.h"

namespace voxray {
namespace {

using test::TempDir;

std::string numbered(int k) { return "IM" + std::to_string(k); }

std::string dicom_dir(const TempDir& tmp, const std::string& name = "series") {
    std::filesystem::create_directories(tmp.path() / name);
    return tmp.file(name);
}

// An axis-aligned phantom written as a series IM0, IM1, ... in a fresh folder, with its truth
// read back from NRRD.
struct NumberedSeries {
    TempDir tmp;
    Volume volume, truth;
    std::string dir;
    NumberedSeries(Vec3i dims, Vec3d spacing)
        : volume(test::dicom_phantom(dims, spacing, {0, 0, 0}, Mat3d(1.0))), truth(test::nrrd_truth(volume, tmp)),
          dir(dicom_dir(tmp)) {
        test::write_dicom_series(volume, dir, numbered);
    }
};

VolumeReadOptions quiet_options() {
    VolumeReadOptions o;
    o.quiet = true;
    return o;
}

void expect_same_geometry(const Volume& got, const Volume& truth) {
    // Same corners in the world whatever the index order: the box of sample centres.
    const Bounds3f a = got.geometry().world_bounds(), b = truth.geometry().world_bounds();
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a.lo[c], b.lo[c], 1e-3);
        EXPECT_NEAR(a.hi[c], b.hi[c], 1e-3);
    }
}

TEST(DicomReader, AxialSeriesMatchesTheNrrdOfTheSamePhantom) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({6, 5, 7}, {0.7, 0.6, 1.25}, {-20, 30, 15}, Mat3d(1.0));
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    test::write_dicom_series(v, dir, numbered);
    EXPECT_EQ(detect_volume_format(dir, {}), VolumeFormat::dicom);
    const Volume got = read_volume(dir, quiet_options());
    EXPECT_EQ(got.type(), VoxelType::i16);
    EXPECT_EQ(got.space, "left-posterior-superior");
    EXPECT_EQ(got.value_unit, "HU");
    EXPECT_EQ(got.dims(), truth.dims());
    EXPECT_NEAR(got.geometry().spacing.z, 1.25, 1e-9);
    EXPECT_NEAR(glm::length(got.geometry().origin - truth.geometry().origin), 0.0, 1e-6);
    test::expect_same_world_voxels(got, truth);
    // One file reads as one slice.
    const Volume one = read_volume(dir + "/IM3", quiet_options());
    EXPECT_EQ(one.dims(), Vec3i(6, 5, 1));
    EXPECT_EQ(one.value(2, 1, 0), truth.value(2, 1, 3));
}

TEST(DicomReader, ObliqueOrientation) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({5, 6, 4}, {0.8, 0.9, 2.0}, {10, -5, 40}, test::oblique_rotation());
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    test::write_dicom_series(v, dir, numbered);
    const Volume got = read_volume(dir, quiet_options());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(got.geometry().direction[c] - truth.geometry().direction[c]), 0.0, 1e-6);
    test::expect_same_world_voxels(got, truth);
}

TEST(DicomReader, PositionsDecreasingAlongTheNormal) {
    // The truth's k axis runs against row x column: the DICOM positions decrease along the normal.
    TempDir tmp;
    Mat3d d(Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, -1));
    const Volume v = test::dicom_phantom({4, 5, 6}, {1.0, 1.1, 1.5}, {0, 0, 100}, d);
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    test::write_dicom_series(v, dir, numbered);
    const Volume got = read_volume(dir, quiet_options());
    EXPECT_NEAR(got.geometry().direction[2].z, 1.0, 1e-12);  // sorted along +normal
    EXPECT_NEAR(got.geometry().origin.z, 100 - 5 * 1.5, 1e-9);
    test::expect_same_world_voxels(got, truth);
    expect_same_geometry(got, truth);
}

TEST(DicomReader, ShuffledFileNamesAndInstanceNumbers) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({4, 4, 9}, {1, 1, 0.5}, {0, 0, 0}, Mat3d(1.0));
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    std::vector<int> perm(9);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
    // File names and InstanceNumbers in a random order; only the positions tell.
    for (int k = 0; k < 9; ++k) {
        test::DicomSliceSpec s;
        s.instance = perm[size_t(k)] + 1;
        s.rows = 4, s.columns = 4;
        s.position = v.geometry().world_from_index(Vec3d(0, 0, k));
        s.pixels = test::stored_slice(v, k);
        test::write_dicom_slice(dir + "/x" + std::to_string(perm[size_t(k)] * 37 % 11) + "_" + std::to_string(k) + ".dcm", s);
    }
    test::expect_same_world_voxels(read_volume(dir, quiet_options()), truth);
}

TEST(DicomReader, DuplicateFileIsDroppedAndConflictIsAnError) {
    const NumberedSeries series({4, 4, 5}, {1, 1, 1});
    const Volume &v = series.volume, &truth = series.truth;
    const std::string& dir = series.dir;
    std::filesystem::copy_file(dir + "/IM2", dir + "/IM2-copy");
    test::expect_same_world_voxels(read_volume(dir, quiet_options()), truth);
    // Same position, other pixels.
    test::DicomSliceSpec s;
    s.rows = 4, s.columns = 4, s.instance = 99;
    s.position = v.geometry().world_from_index(Vec3d(0, 0, 3));
    s.pixels = test::stored_slice(v, 1);
    test::write_dicom_slice(dir + "/IM3-other", s);
    const std::string m = test::error_of([&] { read_volume(dir, quiet_options()); });
    EXPECT_NE(m.find("different pixels"), std::string::npos) << m;
    EXPECT_NE(m.find("IM3-other"), std::string::npos) << m;
}

TEST(DicomReader, MissingSliceIsAnErrorAndResamplesOnRequest) {
    const NumberedSeries series({4, 3, 6}, {1, 1, 2});
    const Volume &v = series.volume, &truth = series.truth;
    const std::string& dir = series.dir;
    std::filesystem::remove(dir + "/IM3");
    const std::string m = test::error_of([&] { read_volume(dir, quiet_options()); });
    EXPECT_NE(m.find("missing slice"), std::string::npos) << m;
    EXPECT_NE(m.find("IM2"), std::string::npos) << m;
    EXPECT_NE(m.find("IM4"), std::string::npos) << m;
    VolumeReadOptions o = quiet_options();
    o.dicom_resample = true;
    const Volume got = read_volume(dir, o);
    EXPECT_EQ(got.type(), VoxelType::f32);
    // The field is linear in k, so the interpolated slice is exact too.
    test::expect_same_world_voxels(got, truth, 1e-3);
}

TEST(DicomReader, GantryTiltIsReported) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({4, 4, 4}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0));
    const std::string dir = dicom_dir(tmp);
    for (int k = 0; k < 4; ++k) {
        test::DicomSliceSpec s;
        s.rows = 4, s.columns = 4, s.instance = k + 1;
        s.position = Vec3d(0, 0.5 * k, k);
        s.pixels = test::stored_slice(v, k);
        test::write_dicom_slice(dir + "/" + numbered(k), s);
    }
    const std::string m = test::error_of([&] { read_volume(dir, quiet_options()); });
    EXPECT_NE(m.find("gantry tilt"), std::string::npos) << m;
    EXPECT_NE(m.find("(0018,1120)"), std::string::npos) << m;
}

TEST(DicomReader, TwoSeriesListedAndChosen) {
    TempDir tmp;
    const std::string dir = dicom_dir(tmp);
    const Volume big = test::dicom_phantom({4, 4, 6}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0));
    const Volume small = test::dicom_phantom({5, 3, 3}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0), VoxelType::i16, 500);
    const Volume mr = test::dicom_phantom({3, 3, 9}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0), VoxelType::i16, 7);
    test::DicomSliceSpec a, b, c;
    a.series_uid = "1.2.3.100", a.description = "big CT";
    b.series_uid = "1.2.3.200", b.description = "scout";
    c.series_uid = "1.2.3.300", c.description = "an MR", c.modality = "MR";
    test::write_dicom_series(big, dir, [](int k) { return "a" + std::to_string(k); }, a);
    test::write_dicom_series(small, dir, [](int k) { return "b" + std::to_string(k); }, b);
    test::write_dicom_series(mr, dir, [](int k) { return "c" + std::to_string(k); }, c);
    const std::vector<DicomSeriesInfo> list = list_dicom_series(dir);
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list[0].uid, "1.2.3.100");
    EXPECT_EQ(list[0].slices, 6);
    EXPECT_EQ(list[0].description, "big CT");
    EXPECT_EQ(list[0].rows, 4);
    EXPECT_EQ(list[1].uid, "1.2.3.200");
    EXPECT_EQ(list[1].columns, 5);
    EXPECT_EQ(list[2].modality, "MR");
    // Default: the largest CT series, not the MR with more slices.
    VolumeReadOptions o = quiet_options();
    EXPECT_EQ(read_volume(dir, o).dims(), Vec3i(4, 4, 6));
    o.dicom_series = "1.2.3.200";
    EXPECT_EQ(read_volume(dir, o).dims(), Vec3i(5, 3, 3));
    o.dicom_series = "3";
    const Volume m = read_volume(dir, o);
    EXPECT_EQ(m.dims(), Vec3i(3, 3, 9));
    EXPECT_EQ(m.value_unit, "");
    o.dicom_series = "9";
    const std::string e = test::error_of([&] { read_volume(dir, o); });
    EXPECT_NE(e.find("no series '9'"), std::string::npos) << e;
    EXPECT_NE(e.find("1.2.3.300"), std::string::npos) << e;
}

TEST(DicomReader, RescaleInterceptKeepsAnIntegerType) {
    // Unsigned stored values with intercept -1024: HU in i16 (the values fit), exact.
    TempDir tmp;
    const Volume v = test::dicom_phantom({4, 4, 3}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0), VoxelType::i16, -1024);
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    test::DicomSliceSpec s;
    s.is_signed = false, s.intercept = -1024;
    test::write_dicom_series(v, dir, numbered, s);
    const Volume got = read_volume(dir, quiet_options());
    EXPECT_EQ(got.type(), VoxelType::i16);
    EXPECT_EQ(got.min_value(), -1024);
    test::expect_same_world_voxels(got, truth);
}

TEST(DicomReader, PerSliceRescale) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({4, 4, 4}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0), VoxelType::f32, -500);
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp);
    const double slopes[4] = {1, 0.5, 1, 0.25}, intercepts[4] = {0, -100.5, 7, -1024.25};
    for (int k = 0; k < 4; ++k) {
        test::DicomSliceSpec s;
        s.rows = 4, s.columns = 4, s.instance = k + 1;
        s.slope = slopes[k], s.intercept = intercepts[k];
        s.position = Vec3d(0, 0, k);
        s.pixels = test::stored_slice(v, k, s.slope, s.intercept);
        test::write_dicom_slice(dir + "/" + numbered(k), s);
    }
    const Volume got = read_volume(dir, quiet_options());
    EXPECT_EQ(got.type(), VoxelType::f32);
    test::expect_same_world_voxels(got, truth);
}

TEST(DicomReader, EnhancedMultiFrame) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({5, 4, 6}, {0.5, 0.75, 1.5}, {3, 4, 5}, test::oblique_rotation());
    const Volume truth = test::nrrd_truth(v, tmp);
    test::DicomSliceSpec s;
    s.rows = 4, s.columns = 5, s.frames = 6;
    s.row_dir = v.geometry().direction[0], s.col_dir = v.geometry().direction[1];
    s.col_spacing = 0.5, s.row_spacing = 0.75;
    // Frames stored in reverse, with a per-frame intercept.
    for (int f = 0; f < 6; ++f) {
        const int k = 5 - f;
        const double intercept = -10.0 * f;
        s.frame_positions.push_back(v.geometry().world_from_index(Vec3d(0, 0, k)));
        s.frame_intercepts.push_back(intercept);
        std::vector<uint16_t> px = test::stored_slice(v, k, 1.0, intercept);
        s.pixels.insert(s.pixels.end(), px.begin(), px.end());
    }
    const std::string file = tmp.file("enhanced.dcm");
    test::write_dicom_slice(file, s);
    EXPECT_EQ(detect_volume_format(file, {}), VolumeFormat::dicom);
    const Volume got = read_volume(file, quiet_options());
    EXPECT_EQ(got.dims(), Vec3i(5, 4, 6));
    EXPECT_EQ(got.type(), VoxelType::i16);
    test::expect_same_world_voxels(got, truth);
}

TEST(DicomReader, SizeIsCheckedAgainstTheMemoryCap) {
    TempDir tmp;
    const Volume v = test::dicom_phantom({8, 8, 4}, {1, 1, 1}, {0, 0, 0}, Mat3d(1.0));
    const std::string dir = dicom_dir(tmp);
    test::write_dicom_series(v, dir, numbered);
    VolumeReadOptions o = quiet_options();
    o.memory_cap_bytes = 500;  // 8 x 8 x 4 x 2 bytes = 512
    const std::string m = test::error_of([&] { read_volume(dir, o); });
    EXPECT_NE(m.find("more than the memory cap"), std::string::npos) << m;
}

TEST(DicomReader, DicomdirListsTheFiles) {
    // The DICOMDIR names the files (in a subfolder, by ReferencedFileID components); a DICOM file
    // it does not list is not read.
    TempDir tmp;
    const Volume v = test::dicom_phantom({4, 3, 5}, {1, 1, 2}, {0, 0, 0}, Mat3d(1.0));
    const Volume truth = test::nrrd_truth(v, tmp);
    const std::string dir = dicom_dir(tmp, "disc");
    std::filesystem::create_directories(dir + "/IMG");
    test::write_dicom_series(v, dir + "/IMG", [](int k) { return "I" + std::to_string(k); });
    test::DicomSliceSpec stray;
    stray.series_uid = "9.9.9", stray.rows = 2, stray.columns = 2, stray.pixels = {1, 2, 3, 4};
    test::write_dicom_slice(dir + "/STRAY", stray);
    gdcm::Writer w;
    gdcm::File& file = w.GetFile();
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = file.GetDataSet();
    test::put_text(ds, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.1.3.10");
    test::put_text(ds, 0x0008, 0x0018, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1125.42");
    std::vector<gdcm::DataSet> records;
    for (int k = 0; k < 5; ++k) {
        gdcm::DataSet r;
        test::put_text(r, 0x0004, 0x1430, gdcm::VR::CS, "IMAGE");
        test::put_text(r, 0x0004, 0x1500, gdcm::VR::CS, "IMG\\I" + std::to_string(k));
        records.push_back(r);
    }
    test::put_sequence(ds, 0x0004, 0x1220, records);
    w.SetFileName((dir + "/DICOMDIR").c_str());
    ASSERT_TRUE(w.Write());
    ASSERT_EQ(list_dicom_series(dir).size(), 1u);
    EXPECT_EQ(detect_volume_format(dir + "/DICOMDIR", {}), VolumeFormat::dicom);
    test::expect_same_world_voxels(read_volume(dir, quiet_options()), truth);
    test::expect_same_world_voxels(read_volume(dir + "/DICOMDIR", quiet_options()), truth);
}

TEST(DicomReader, FolderWithoutDicomIsATiffStackStill) {
    TempDir tmp;
    const std::string dir = dicom_dir(tmp);
    test::write_file(dir + "/notes.txt", "hello");
    EXPECT_EQ(detect_volume_format(dir, {}), VolumeFormat::tiff);
    EXPECT_FALSE(is_dicom_path(dir));
}

}  // namespace
}  // namespace voxray
