// The DICOM stack geometry (src/volume/io/dicom_geometry.cpp, dicom_resample.cpp) on frame
// headers alone: sorting along the normal, spacing from positions, duplicates, missing slices,
// gantry tilt, mixed orientations, and the resampled grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "../../../src/volume/io/dicom_internal.h"
#include "io_test_util.h"

namespace voxray::io {
namespace {

std::vector<DicomFrame> axial_stack(const std::vector<double>& z, Vec3d row = {1, 0, 0}, Vec3d col = {0, 1, 0}) {
    std::vector<DicomFrame> out;
    const Vec3d n = glm::cross(row, col);
    for (size_t k = 0; k < z.size(); ++k) {
        DicomFrame f;
        f.file = "f" + std::to_string(k) + ".dcm";
        f.rows = 4, f.columns = 5;
        f.row_dir = row, f.col_dir = col;
        f.row_spacing = 0.5, f.col_spacing = 0.7;
        f.position = Vec3d(-10, 20, 0) + n * z[k];
        out.push_back(f);
    }
    return out;
}

bool never_same(size_t, size_t) { return false; }

TEST(DicomGeometry, SortsByPositionAlongTheNormalNotByFileOrder) {
    auto frames = axial_stack({3, 0, 2, 1, 4});
    DicomStackPlan p = plan_dicom_stack(frames, false, never_same);
    EXPECT_EQ(p.order, (std::vector<size_t>{1, 3, 2, 0, 4}));
    EXPECT_TRUE(p.regular);
    EXPECT_DOUBLE_EQ(p.spacing.x, 0.7);  // PixelSpacing[1]: between columns
    EXPECT_DOUBLE_EQ(p.spacing.y, 0.5);  // PixelSpacing[0]: between rows
    EXPECT_NEAR(p.spacing.z, 1.0, 1e-12);
    EXPECT_EQ(p.origin, Vec3d(-10, 20, 0));
    EXPECT_EQ(p.direction[2], Vec3d(0, 0, 1));
}

TEST(DicomGeometry, SpacingComesFromPositionsNotSliceThickness) {
    auto frames = axial_stack({0, 2.5, 5, 7.5});
    for (DicomFrame& f : frames) f.slice_thickness = 1.0;
    EXPECT_NEAR(plan_dicom_stack(frames, false, never_same).spacing.z, 2.5, 1e-12);
}

TEST(DicomGeometry, DecreasingPositionsGiveAPositiveNormalAndARightHandedFrame) {
    // Row/column along +x/-y: normal -z; the slices are listed from high to low along it.
    auto frames = axial_stack({0, 1, 2, 3}, {1, 0, 0}, {0, -1, 0});
    std::reverse(frames.begin(), frames.end());
    DicomStackPlan p = plan_dicom_stack(frames, false, never_same);
    EXPECT_EQ(p.order, (std::vector<size_t>{3, 2, 1, 0}));
    EXPECT_GT(glm::determinant(p.direction), 0.0);
    EXPECT_NEAR(p.spacing.z, 1.0, 1e-12);
}

TEST(DicomGeometry, DuplicateWithSamePixelsIsDroppedWithAWarning) {
    auto frames = axial_stack({0, 1, 1, 2});
    DicomStackPlan p = plan_dicom_stack(frames, false, [](size_t, size_t) { return true; });
    EXPECT_EQ(p.order.size(), 3u);
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_NE(p.warnings[0].find("duplicate slice dropped"), std::string::npos) << p.warnings[0];
    EXPECT_TRUE(p.regular);
}

TEST(DicomGeometry, SamePositionWithDifferentPixelsIsAnError) {
    auto frames = axial_stack({0, 1, 1, 2});
    const std::string m = test::error_of([&] { plan_dicom_stack(frames, false, never_same); });
    EXPECT_NE(m.find("different pixels"), std::string::npos) << m;
    EXPECT_NE(m.find("f1.dcm"), std::string::npos) << m;
    EXPECT_NE(m.find("f2.dcm"), std::string::npos) << m;
}

TEST(DicomGeometry, MissingSliceIsAnErrorNamingTheGap) {
    auto frames = axial_stack({0, 1, 2, 4, 5});
    const std::string m = test::error_of([&] { plan_dicom_stack(frames, false, never_same); });
    EXPECT_NE(m.find("irregular"), std::string::npos) << m;
    EXPECT_NE(m.find("missing slice"), std::string::npos) << m;
    EXPECT_NE(m.find("f2.dcm"), std::string::npos) << m;
    EXPECT_NE(m.find("f3.dcm"), std::string::npos) << m;
    EXPECT_NE(m.find("--dicom-resample"), std::string::npos) << m;
}

TEST(DicomGeometry, RoundedPositionsAreStillRegular) {
    auto frames = axial_stack({0, 1.0004, 1.9997, 3.0002});
    EXPECT_TRUE(plan_dicom_stack(frames, false, never_same).regular);
}

TEST(DicomGeometry, GantryTiltIsDetected) {
    auto frames = axial_stack({0, 1, 2, 3});
    for (size_t k = 0; k < frames.size(); ++k) frames[k].position.y += 0.3 * double(k);  // ~16.7 degrees
    const std::string m = test::error_of([&] { plan_dicom_stack(frames, false, never_same); });
    EXPECT_NE(m.find("gantry tilt of about 16.7"), std::string::npos) << m;
    DicomStackPlan p = plan_dicom_stack(frames, true, never_same);
    EXPECT_FALSE(p.regular);
    EXPECT_FALSE(p.warnings.empty());
}

TEST(DicomGeometry, MixedOrientationsAreAnErrorEvenWhenResampling) {
    auto frames = axial_stack({0, 1, 2});
    frames[1].row_dir = glm::normalize(Vec3d(1, 0.1, 0));
    for (bool resample : {false, true}) {
        const std::string m = test::error_of([&] { plan_dicom_stack(frames, resample, never_same); });
        EXPECT_NE(m.find("mixes orientations"), std::string::npos) << m;
        EXPECT_NE(m.find("f1.dcm"), std::string::npos) << m;
    }
}

TEST(DicomGeometry, MixedSizesAreAnError) {
    auto frames = axial_stack({0, 1, 2});
    frames[2].rows = 8;
    const std::string m = test::error_of([&] { plan_dicom_stack(frames, false, never_same); });
    EXPECT_NE(m.find("mixes image sizes"), std::string::npos) << m;
}

TEST(DicomGeometry, ResamplingFillsAMissingSliceAndKeepsTheOthersExact) {
    auto frames = axial_stack({0, 1, 2, 4, 5});
    DicomStackPlan p = plan_dicom_stack(frames, true, never_same);
    ASSERT_FALSE(p.regular);
    ResampleGrid g = resample_grid(frames, p);
    EXPECT_EQ(g.dims, Vec3i(5, 4, 6));
    EXPECT_NEAR(g.spacing.z, 1.0, 1e-12);
    // Pixel value = 10 * z + i + 100 * j: linear, so interpolation is exact everywhere.
    std::vector<std::vector<float>> px;
    for (size_t n = 0; n < p.order.size(); ++n) {
        std::vector<float> s;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) s.push_back(float(10 * p.offsets[n] + i + 100 * j));
        px.push_back(s);
    }
    std::vector<float> out(size_t(g.dims.x * g.dims.y * g.dims.z));
    resample_stack(frames, p, px, g, -1.0f, out.data());
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i)
                EXPECT_FLOAT_EQ(out[size_t((k * 4 + j) * 5 + i)], float(10 * k + i + 100 * j)) << i << "," << j << "," << k;
}

TEST(DicomGeometry, ResamplingUndoesATiltShift) {
    // Each slice is shifted by one column along the row direction: the resampled grid (the first
    // slice's plane) sees pixel value = world x, whatever the slice.
    auto frames = axial_stack({0, 1, 2});
    for (size_t k = 0; k < frames.size(); ++k) frames[k].position.x += 0.7 * double(k);
    DicomStackPlan p = plan_dicom_stack(frames, true, never_same);
    ResampleGrid g = resample_grid(frames, p);
    std::vector<std::vector<float>> px;
    for (size_t n = 0; n < p.order.size(); ++n) {
        std::vector<float> s;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) s.push_back(float(frames[p.order[n]].position.x + 0.7 * i));
        px.push_back(s);
    }
    std::vector<float> out(size_t(g.dims.x * g.dims.y * g.dims.z));
    resample_stack(frames, p, px, g, -999.0f, out.data());
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 5; ++i) {
            const float v = out[size_t((k * 4 + 0) * 5 + i)];
            if (i >= k)
                EXPECT_NEAR(v, -10 + 0.7 * i, 1e-4) << i << "," << k;
            else
                EXPECT_EQ(v, -999.0f) << "outside the shifted slice: " << i << "," << k;
        }
}

}  // namespace
}  // namespace voxray::io

namespace voxray::io {
namespace {

TEST(DicomGeometry, ResamplingMixedSizesUsesTheFirstSlicesGrid) {
    // The middle slice is larger (6 x 8 pixels); the grid keeps the first slice's 5 x 4.
    auto frames = axial_stack({0, 1, 2});
    frames[1].columns = 6, frames[1].rows = 8;
    DicomStackPlan p = plan_dicom_stack(frames, true, never_same);
    ASSERT_FALSE(p.regular);
    ResampleGrid g = resample_grid(frames, p);
    EXPECT_EQ(g.dims, Vec3i(5, 4, 3));
    std::vector<std::vector<float>> px;
    for (size_t n = 0; n < p.order.size(); ++n) {
        const DicomFrame& f = frames[p.order[n]];
        std::vector<float> s;
        for (int j = 0; j < f.rows; ++j)
            for (int i = 0; i < f.columns; ++i) s.push_back(float(1000 * n + 10 * j + i));
        px.push_back(s);
    }
    std::vector<float> out(size_t(g.dims.x * g.dims.y * g.dims.z));
    resample_stack(frames, p, px, g, -1.0f, out.data());
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) EXPECT_EQ(out[size_t((k * 4 + j) * 5 + i)], float(1000 * k + 10 * j + i));
}

}  // namespace
}  // namespace voxray::io
