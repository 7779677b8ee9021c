#include "voxray/analysis/compare/global_alignment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "voxray/analysis/compare/icp.h"
#include "voxray/core/error.h"

namespace voxray {

void symmetric_eigen(const Mat3d& m_in, Mat3d& vectors, Vec3d& values) {
    // GLM is column-major; a symmetric matrix reads the same either way.
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = 0.5 * (m_in[j][i] + m_in[i][j]);
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double scale = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-30 * std::max(scale, 1e-300)) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                // The rotation in the (p, q) plane that zeroes a[p][q] (Golub & Van Loan 8.4).
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 3; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] > a[y][y]; });
    for (int c = 0; c < 3; ++c) {
        values[c] = a[order[size_t(c)]][order[size_t(c)]];
        vectors[c] = Vec3d(v[0][order[size_t(c)]], v[1][order[size_t(c)]], v[2][order[size_t(c)]]);
    }
}

PrincipalFrame principal_frame(const std::vector<Vec3d>& points, const std::vector<double>& weights) {
    if (!weights.empty() && weights.size() != points.size()) throw Error("principal_frame: one weight per point is needed");
    PrincipalFrame f;
    double total = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        f.centroid += w * points[i];
        total += w;
    }
    if (!(total > 0)) return f;
    f.centroid /= total;
    Mat3d c(0.0);
    for (size_t i = 0; i < points.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        const Vec3d d = points[i] - f.centroid;
        c += w * glm::outerProduct(d, d);
    }
    symmetric_eigen(c / total, f.axes, f.variances);
    if (glm::determinant(f.axes) < 0) f.axes[2] = -f.axes[2];
    return f;
}

namespace {

// The 24 rotations of a cube: signed permutation matrices with determinant +1.
std::vector<Mat3d> cube_rotations() {
    std::vector<Mat3d> out;
    const std::array<std::array<int, 3>, 6> perms = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Mat3d m(0.0);
            for (int c = 0; c < 3; ++c) m[c][p[size_t(c)]] = (signs >> c) & 1 ? -1.0 : 1.0;
            if (glm::determinant(m) > 0) out.push_back(m);
        }
    return out;
}

Vec3d apply(const Mat4d& t, const Vec3d& p) { return Vec3d(t * glm::dvec4(p, 1.0)); }

}  // namespace

GlobalAlignment align_global(const std::vector<Vec3d>& source, const std::vector<double>& source_weights,
                             const std::vector<Vec3d>& target_points, const std::vector<double>& target_weights,
                             const MeshBvh& target, const GlobalAlignmentOptions& o) {
    GlobalAlignment g;
    if (source.size() < 10 || target_points.size() < 10) {
        g.message = "too few points on one of the surfaces for a pre-alignment";
        return g;
    }
    const PrincipalFrame fs = principal_frame(source, source_weights), ft = principal_frame(target_points, target_weights);
    const double vs = fs.variances.x + fs.variances.y + fs.variances.z, vt = ft.variances.x + ft.variances.y + ft.variances.z;
    g.scale = o.scale && vs > 0 && vt > 0 ? std::sqrt(vt / vs) : 1.0;

    // Even subsamples: a small one to screen every candidate, a larger one to refine the best few.
    auto subsample = [&](size_t n, std::vector<Vec3d>& pts, std::vector<double>& w) {
        const size_t stride = std::max<size_t>(1, source.size() / n);
        for (size_t i = 0; i < source.size(); i += stride) {
            pts.push_back(source[i]);
            w.push_back(source_weights.empty() ? 1.0 : source_weights[i]);
        }
    };
    std::vector<Vec3d> screen_pts, refine_pts;
    std::vector<double> screen_w, refine_w;
    subsample(std::max<size_t>(200, o.max_points / 3), screen_pts, screen_w);
    subsample(o.max_points, refine_pts, refine_w);
    IcpOptions icp;
    icp.search_mm = o.search_mm;
    icp.matched_mm = o.match_mm;
    icp.converged_mm = 1e-3 * o.match_mm;
    icp.scale = o.scale;
    icp.trim_fraction = 0.9;  // a candidate half off the scan should still move
    // One candidate's fit from `start` on the points given; more of the mesh on the scan first,
    // among near-equals (within 1 %) the smaller residual.
    auto fit_from = [&](const Mat4d& start, const std::vector<Vec3d>& pts, const std::vector<double>& w, int iterations) {
        std::vector<Vec3d> moved(pts.size());
        for (size_t i = 0; i < pts.size(); ++i) moved[i] = apply(start, pts[i]);
        icp.max_iterations = iterations;
        const IcpResult fit = align_icp(moved, w, target, icp);
        AlignmentCandidate c;
        c.transform = fit.transform * start;
        c.matched_fraction = fit.scale_at_bound ? 0.0 : fit.matched_fraction;
        c.rms_mm = fit.rms_after_mm;
        return c;
    };
    auto score = [&](const AlignmentCandidate& c) {
        return c.matched_fraction - 1e-2 * std::min(1.0, c.rms_mm / std::max(o.match_mm, 1e-9));
    };
    // Screening: every rotation, a few iterations on the small subsample.
    for (const Mat3d& flip : cube_rotations()) {
        const Mat3d rotation = ft.axes * flip * glm::transpose(fs.axes);
        Mat4d start(g.scale * rotation);
        start[3] = glm::dvec4(ft.centroid - g.scale * rotation * fs.centroid, 1.0);
        g.candidates.push_back(fit_from(start, screen_pts, screen_w, std::min(6, o.refine_iterations)));
    }
    // Refining: the best three, from where screening left them.
    std::vector<size_t> order(g.candidates.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return score(g.candidates[x]) > score(g.candidates[y]); });
    double best_score = -1;
    for (size_t k = 0; k < std::min<size_t>(3, order.size()); ++k) {
        AlignmentCandidate& c = g.candidates[order[k]];
        c = fit_from(c.transform, refine_pts, refine_w, o.refine_iterations);
        if (score(c) > best_score) best_score = score(c), g.best = order[k];
    }
    g.transform = g.candidates[g.best].transform;
    std::ostringstream m;
    m << "pre-aligned by principal axes: the best of " << g.candidates.size() << " candidate poses (3 refined) lays "
      << std::lround(100 * g.candidates[g.best].matched_fraction) << "% of the mesh within " << o.match_mm
      << " mm of the scan's surface";
    if (o.scale) m << ", scale from the principal extents " << g.scale;
    g.message = m.str();
    return g;
}

}  // namespace voxray
