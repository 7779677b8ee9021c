// The geometry of a DICOM series from its frames' headers alone (pure functions; the tests call
// them without files). Frames are sorted by ImagePositionPatient projected on the normal of
// ImageOrientationPatient -- never by file name or InstanceNumber, which scanners number in
// either direction -- so k always runs along +normal = row x column and the direction matrix
// is right-handed. The slice spacing comes from those positions (SliceThickness is the
// reconstructed slab width, not the distance between slices, and often differs).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "dicom_internal.h"
#include "voxray/report/number_text.h"

namespace voxray::io {
namespace {

// Positions and spacings in messages: six digits, enough for a DICOM decimal string's tenths
// of a micrometre at scanner coordinates of a few hundred mm.
std::string mm(double v) { return report::fmt(v, 6); }
std::string point(const Vec3d& p) { return report::point_text(p, 6); }

bool near(const Vec3d& a, const Vec3d& b, double tol) { return glm::length(a - b) <= tol; }

}  // namespace

std::string frame_name(const DicomFrame& f) {
    return f.frames_in_file > 1 ? f.file + " (frame " + std::to_string(f.frame + 1) + ")" : f.file;
}

DicomStackPlan plan_dicom_stack(const std::vector<DicomFrame>& frames, bool resample,
                                const std::function<bool(size_t, size_t)>& same_pixels) {
    if (frames.empty()) throw Error("DICOM series without frames");
    DicomStackPlan plan;
    const DicomFrame& ref = frames.front();
    auto fix_or_fail = [&](const std::string& what) {
        if (!resample) throw Error(what + "; pass --dicom-resample (scene: volume.dicom_resample = true) to resample onto a regular grid");
        plan.regular = false;
        plan.warnings.push_back(what + "; resampled onto a regular grid (f32)");
    };

    // One orientation for all frames (a series mixing them is two stacks in one UID).
    for (const DicomFrame& f : frames) {
        if (!near(f.row_dir, ref.row_dir, 1e-4) || !near(f.col_dir, ref.col_dir, 1e-4))
            throw Error("DICOM series mixes orientations: " + frame_name(ref) + " has ImageOrientationPatient (0020,0037) " +
                        point(ref.row_dir) + " " + point(ref.col_dir) + ", " + frame_name(f) + " has " +
                        point(f.row_dir) + " " + point(f.col_dir));
    }
    for (const DicomFrame& f : frames) {
        if (f.rows != ref.rows || f.columns != ref.columns) {
            fix_or_fail("DICOM series mixes image sizes: " + frame_name(ref) + " is " + std::to_string(ref.columns) +
                        " x " + std::to_string(ref.rows) + ", " + frame_name(f) + " is " + std::to_string(f.columns) +
                        " x " + std::to_string(f.rows) + " (Columns x Rows)");
            break;
        }
        if (std::abs(f.row_spacing - ref.row_spacing) > 1e-4 * ref.row_spacing ||
            std::abs(f.col_spacing - ref.col_spacing) > 1e-4 * ref.col_spacing) {
            fix_or_fail("DICOM series mixes pixel spacings: " + frame_name(ref) + " has PixelSpacing (0028,0030) " +
                        mm(ref.row_spacing) + "\\" + mm(ref.col_spacing) + ", " + frame_name(f) + " has " +
                        mm(f.row_spacing) + "\\" + mm(f.col_spacing));
            break;
        }
    }

    const Vec3d normal = glm::normalize(glm::cross(ref.row_dir, ref.col_dir));
    std::vector<size_t> order(frames.size());
    std::iota(order.begin(), order.end(), size_t(0));
    auto offset = [&](size_t i) { return glm::dot(frames[i].position, normal); };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return offset(a) < offset(b); });

    // Frames at one position: the same pixels twice (a copied file) or a real conflict.
    const double in_plane = std::min(ref.row_spacing, ref.col_spacing);
    const double same_tol = 1e-3 * std::max(1.0, in_plane);
    for (size_t n = 0; n < order.size(); ++n) {
        if (!plan.order.empty()) {
            const size_t prev = plan.order.back(), cur = order[n];
            if (near(frames[prev].position, frames[cur].position, same_tol)) {
                if (!same_pixels(prev, cur))
                    throw Error("DICOM frames " + frame_name(frames[prev]) + " and " + frame_name(frames[cur]) +
                                " share ImagePositionPatient " + point(frames[cur].position) +
                                " but hold different pixels (two acquisitions in one series?)");
                plan.warnings.push_back("duplicate slice dropped: " + frame_name(frames[cur]) + " repeats " +
                                        frame_name(frames[prev]) + " (same position, same pixels)");
                continue;
            }
        }
        plan.order.push_back(order[n]);
    }
    for (size_t i : plan.order) plan.offsets.push_back(offset(i));

    // Gantry tilt (or a sheared stack): positions must move along the normal only.
    const DicomFrame& first = frames[plan.order.front()];
    const double tilt_tol = 0.01 * in_plane + 1e-4;
    for (size_t n = 1; n < plan.order.size(); ++n) {
        const DicomFrame& f = frames[plan.order[n]];
        const Vec3d d = f.position - first.position;
        const double u = glm::dot(d, ref.row_dir), v = glm::dot(d, ref.col_dir);
        if (std::hypot(u, v) > tilt_tol) {
            const double along = std::abs(glm::dot(d, normal));
            const double deg = std::atan2(std::hypot(u, v), along) * 180.0 / kPi;
            char angle[16];
            std::snprintf(angle, sizeof angle, "%.1f", deg);
            fix_or_fail("DICOM slice positions are not along the normal of the image plane (gantry tilt of about " +
                        std::string(angle) + " degrees, GantryDetectorTilt (0018,1120)): " + frame_name(f) + " at " +
                        point(f.position) + " is " + mm(std::hypot(u, v)) + " mm off the normal through " +
                        frame_name(first) + " at " + point(first.position));
            break;
        }
    }

    // Regular spacing: every gap equal to the mean within 1% (scanners round positions).
    double gap = ref.slice_thickness > 0 ? ref.slice_thickness : 1.0;
    const size_t m = plan.order.size();
    if (m >= 2) {
        gap = (plan.offsets.back() - plan.offsets.front()) / double(m - 1);
        double lo = 1e300, hi = -1e300;
        size_t worst = 0;
        for (size_t k = 0; k + 1 < m; ++k) {
            const double g = plan.offsets[k + 1] - plan.offsets[k];
            if (g < lo) lo = g;
            if (g > hi) hi = g;
            if (std::abs(g - gap) > std::abs(plan.offsets[worst + 1] - plan.offsets[worst] - gap)) worst = k;
        }
        if (hi - lo > 0.01 * gap + 1e-4) {
            const DicomFrame& a = frames[plan.order[worst]];
            const DicomFrame& b = frames[plan.order[worst + 1]];
            const double g = plan.offsets[worst + 1] - plan.offsets[worst];
            fix_or_fail("DICOM slice spacing is irregular (gaps from " + mm(lo) + " to " + mm(hi) + " mm): between " +
                        frame_name(a) + " at " + point(a.position) + " and " + frame_name(b) + " at " +
                        point(b.position) + " the gap is " + mm(g) + " mm" +
                        (g > 1.5 * lo ? " (a missing slice?)" : ""));
        }
    }
    plan.origin = first.position;
    plan.direction = Mat3d(ref.row_dir, ref.col_dir, normal);
    plan.spacing = Vec3d(ref.col_spacing, ref.row_spacing, gap);
    return plan;
}

}  // namespace voxray::io
