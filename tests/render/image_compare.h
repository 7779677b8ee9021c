// Image metrics for regression tests: RMSE, max absolute error and the fraction of pixels whose
// error exceeds a threshold, over RGBA in scene-linear units. A comparison that fails writes the
// rendered image, the reference and a diff beside the test, and prints every figure.
#pragma once

#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray::test_images {

struct LinearImage {
    int width = 0, height = 0;
    std::vector<Vec4f> rgba;
};

struct ImageDifference {
    double rmse = 0.0;             // over all channels
    double max_abs = 0.0;          // largest channel difference
    double frac_over = 0.0;        // fraction of pixels with any channel off by more than `threshold`
    double threshold = 0.0;
    std::string describe() const;
};

LinearImage read_exr(const std::string& path);  // throws voxray::Error
void write_exr(const LinearImage& image, const std::string& path);
ImageDifference compare(const LinearImage& a, const LinearImage& b, double threshold);
// |a - b| per channel, alpha 1, for looking at.
LinearImage difference_image(const LinearImage& a, const LinearImage& b);

}  // namespace voxray::test_images
