// The error metrics of a sweep: RMSE and max |difference| of the scene-linear films, and mean
// CIEDE2000 (colour/cie_lab_luv.h) of what a display shows of them.
#include <algorithm>
#include <cmath>

#include "voxray/analysis/sweep.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/core/error.h"

namespace voxray {

Lab lab_from_linear_srgb(const Vec3d& rgb) {
    static const Mat3d to_xyz = rgb_to_xyz(ColourSpace::linear_rec709);
    static const Vec3d white = xy_to_xyz(kWhiteD65);
    return xyz_to_lab(to_xyz * rgb, white);
}

ImageError compare_images(const Film& test, const Film& reference) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error("sweep: image is " + std::to_string(test.width()) + "x" + std::to_string(test.height()) +
                    " but the reference is " + std::to_string(reference.width()) + "x" +
                    std::to_string(reference.height()));
    // Display-referred comparison in Rec.709, whatever space each film holds.
    const Mat3d test_to_709 = conversion_matrix(test.space, ColourSpace::linear_rec709);
    const Mat3d reference_to_709 = conversion_matrix(reference.space, ColourSpace::linear_rec709);
    ImageError e;
    double sq = 0.0, de = 0.0;
    const size_t n = test.rgba.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec3d a(Vec3f(test.rgba[i])), b(Vec3f(reference.rgba[i]));
        for (int c = 0; c < 3; ++c) {
            const double d = a[c] - b[c];
            sq += d * d;
            e.max_abs = std::max(e.max_abs, std::abs(d));
        }
        de += delta_e_2000(lab_from_linear_srgb(glm::clamp(test_to_709 * a, 0.0, 1.0)),
                           lab_from_linear_srgb(glm::clamp(reference_to_709 * b, 0.0, 1.0)));
    }
    e.rmse = n ? std::sqrt(sq / double(3 * n)) : 0.0;
    e.mean_de2000 = n ? de / double(n) : 0.0;
    return e;
}

}  // namespace voxray
