// Resampling an irregular DICOM stack (missing slices, uneven gaps, gantry tilt, mixed sizes)
// onto a regular grid, only when asked (--dicom-resample). The grid keeps the first slice's
// in-plane pixels and runs along the normal at the smallest gap, so slices at regular positions
// are reproduced exactly and only the holes are interpolated. Each point takes the two slices
// around it along the normal, samples each bilinearly in that slice's own plane (which absorbs
// a tilt's in-plane shift), and blends them linearly.
#include <algorithm>
#include <cmath>

#include "dicom_internal.h"

namespace voxray::io {
namespace {

// Bilinear sample of frame `f`'s pixels at the in-plane position of `world`; false outside.
bool sample_frame(const DicomFrame& f, const std::vector<float>& px, const Vec3d& world, float& out) {
    const Vec3d d = world - f.position;
    double u = glm::dot(d, f.row_dir) / f.col_spacing, v = glm::dot(d, f.col_dir) / f.row_spacing;
    // Points on the grid of the slice itself must give its pixels exactly.
    if (std::abs(u - std::round(u)) < 1e-6) u = std::round(u);
    if (std::abs(v - std::round(v)) < 1e-6) v = std::round(v);
    if (u < 0 || v < 0 || u > f.columns - 1 || v > f.rows - 1) return false;
    const int i0 = std::min(int(u), f.columns - 1), j0 = std::min(int(v), f.rows - 1);
    const int i1 = std::min(i0 + 1, f.columns - 1), j1 = std::min(j0 + 1, f.rows - 1);
    const double a = u - i0, b = v - j0;
    auto at = [&](int i, int j) { return double(px[size_t(j) * size_t(f.columns) + size_t(i)]); };
    double s = (1 - b) * ((1 - a) * at(i0, j0) + (a > 0 ? a * at(i1, j0) : 0.0));
    if (b > 0) s += b * ((1 - a) * at(i0, j1) + (a > 0 ? a * at(i1, j1) : 0.0));
    out = float(s);
    return true;
}

}  // namespace

ResampleGrid resample_grid(const std::vector<DicomFrame>& frames, const DicomStackPlan& plan) {
    const DicomFrame& first = frames[plan.order.front()];
    ResampleGrid g;
    g.origin = first.position;
    g.direction = plan.direction;
    g.spacing = Vec3d(first.col_spacing, first.row_spacing, plan.spacing.z);
    g.dims = Vec3i(first.columns, first.rows, 1);
    const size_t m = plan.offsets.size();
    if (m >= 2) {
        double min_gap = 1e300;
        for (size_t k = 0; k + 1 < m; ++k) min_gap = std::min(min_gap, plan.offsets[k + 1] - plan.offsets[k]);
        const double length = plan.offsets.back() - plan.offsets.front();
        const double count = std::round(length / min_gap) + 1;
        if (count > 1e5) throw Error("DICOM resampling would need " + std::to_string(int64_t(count)) + " slices");
        g.dims.z = int(count);
        g.spacing.z = length / (count - 1);
    }
    return g;
}

void resample_stack(const std::vector<DicomFrame>& frames, const DicomStackPlan& plan,
                    const std::vector<std::vector<float>>& pixels, const ResampleGrid& grid, float background,
                    float* out) {
    const size_t m = plan.offsets.size();
    const Vec3d normal = plan.direction[2];
    for (int k = 0; k < grid.dims.z; ++k) {
        const double z = plan.offsets.front() + k * grid.spacing.z;
        // The slices around z: s0 at or below, s1 above (equal when z is on a slice).
        size_t s1 = size_t(std::lower_bound(plan.offsets.begin(), plan.offsets.end(), z - 1e-6 * grid.spacing.z) -
                           plan.offsets.begin());
        s1 = std::min(s1, m - 1);
        size_t s0 = s1;
        double w1 = 0;
        if (std::abs(plan.offsets[s1] - z) > 1e-6 * grid.spacing.z && s1 > 0) {
            s0 = s1 - 1;
            w1 = (z - plan.offsets[s0]) / (plan.offsets[s1] - plan.offsets[s0]);
        }
        for (int j = 0; j < grid.dims.y; ++j)
            for (int i = 0; i < grid.dims.x; ++i) {
                const Vec3d in_plane = grid.origin + grid.direction[0] * (i * grid.spacing.x) +
                                       grid.direction[1] * (j * grid.spacing.y);
                const Vec3d world = in_plane + normal * (z - glm::dot(in_plane, normal));
                float a = background, b = background;
                const bool ha = sample_frame(frames[plan.order[s0]], pixels[s0], world, a);
                const bool hb = w1 > 0 && sample_frame(frames[plan.order[s1]], pixels[s1], world, b);
                float v = background;
                if (w1 == 0)
                    v = ha ? a : background;
                else if (ha && hb)
                    v = float((1 - w1) * a + w1 * b);
                else if (ha || hb)
                    v = ha ? a : b;  // at the edge of one of the two slices: the one that covers it
                out[(size_t(k) * size_t(grid.dims.y) + size_t(j)) * size_t(grid.dims.x) + size_t(i)] = v;
            }
    }
}

}  // namespace voxray::io
