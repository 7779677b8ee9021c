// Point-to-plane ICP with the small-angle linearisation (Low, "Linear least-squares optimization
// for point-to-plane ICP", 2004), solved per iteration from 6x6 (7x7 with scale) normal equations.
#include "voxray/analysis/compare/icp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr int kMaxUnknowns = 7;  // rotation 3, translation 3, log-scale 1
constexpr size_t kGrain = 1024;  // points per task; also fixes the summation order (reproducible sums)

// Added to the diagonal relative to the total pair weight: far below what any direction the target
// pins down contributes (a weighted mean square of order one), yet enough to hold still a
// direction it leaves free, where the equations are singular.
constexpr double kRegulariser = 1e-10;

// Levenberg-Marquardt on top: while an iteration fails to lower the RMS by this ratio, the
// damping grows tenfold (to at most kMaxDamping), else it falls back tenfold. A fit that stops
// improving is at its minimum to within points trading triangles across facet edges (a faceted
// sphere, slipping about its centre), where undamped steps would jitter for ever; damped, they
// shrink below converged_mm.
constexpr double kStallRatio = 0.999;
constexpr double kMaxDamping = 1e6;
constexpr double kDampedNote = 1e3;  // three stalled iterations in a row: say the end was damped
constexpr const char* kDamped = ", damped once the RMS stopped falling (a flat minimum, or points trading triangles at edges)";

// Below reject_factor x median, this many times converged_mm is still kept: once aligned the median
// is float round-off, and a threshold at a few times round-off would drop good pairs at random.
constexpr double kRejectFloorFactor = 100.0;

// A source point's partner: the plane of the target triangle closest to it.
struct Pair {
    Vec3d normal{0.0};  // unit; zero when unpaired
    double offset = 0;  // the plane is normal . x = offset
    float distance = kInfinity;
    bool paired() const { return normal != Vec3d(0.0); }
};

// The fit as world_from_source(p) = scale * R (p - centroid) + centroid + translation.
struct Pose {
    Mat3d rotation{1.0};
    double scale = 1.0;
    Vec3d translation{0.0};
    Vec3d centroid{0.0};
    Vec3d apply(const Vec3d& p) const { return scale * (rotation * (p - centroid)) + centroid + translation; }
};

// The normal equations of one iteration. The unknowns are all in mm: the angle vector and the
// log-scale are multiplied by the source's RMS radius, so one regulariser suits every column.
struct NormalEquations {
    double a[kMaxUnknowns][kMaxUnknowns] = {};
    double b[kMaxUnknowns] = {};
    double weight = 0, weight2 = 0, weighted_r2 = 0;
    size_t pairs = 0;

    void add(const double* row, int n, double w, double r) {
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j <= i; ++j) a[i][j] += w * row[i] * row[j];
            b[i] -= w * row[i] * r;
        }
        weight += w;
        weight2 += w * w;
        weighted_r2 += w * r * r;
        ++pairs;
    }
    void join(const NormalEquations& o) {
        for (int i = 0; i < kMaxUnknowns; ++i) {
            for (int j = 0; j < kMaxUnknowns; ++j) a[i][j] += o.a[i][j];
            b[i] += o.b[i];
        }
        weight += o.weight;
        weight2 += o.weight2;
        weighted_r2 += o.weighted_r2;
        pairs += o.pairs;
    }
};

// Solves (A + lambda I) x = b by Cholesky, reading A's lower triangle; false if not positive definite.
bool solve_cholesky(const NormalEquations& eq, int n, double lambda, double* x) {
    double l[kMaxUnknowns][kMaxUnknowns] = {};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
            double sum = eq.a[i][j] + (i == j ? lambda : 0.0);
            for (int k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
            if (i == j) {
                if (!(sum > 0.0)) return false;
                l[i][i] = std::sqrt(sum);
            } else {
                l[i][j] = sum / l[j][j];
            }
        }
    double y[kMaxUnknowns];
    for (int i = 0; i < n; ++i) {
        double sum = eq.b[i];
        for (int k = 0; k < i; ++k) sum -= l[i][k] * y[k];
        y[i] = sum / l[i][i];
    }
    for (int i = n - 1; i >= 0; --i) {
        double sum = y[i];
        for (int k = i + 1; k < n; ++k) sum -= l[k][i] * x[k];
        x[i] = sum / l[i][i];
    }
    return true;
}

// The exact rotation by |omega| radians about omega (Rodrigues), with the series near zero so a
// tiny step stays accurate.
Mat3d rotation_of(const Vec3d& omega) {
    const double theta2 = glm::dot(omega, omega), theta = std::sqrt(theta2);
    const double a = theta < 1e-4 ? 1.0 - theta2 / 6.0 : std::sin(theta) / theta;
    const double b = theta < 1e-4 ? 0.5 - theta2 / 24.0 : (1.0 - std::cos(theta)) / theta2;
    // K v = omega x v (GLM matrices are built column by column).
    const Mat3d k(Vec3d(0.0, omega.z, -omega.y), Vec3d(-omega.z, 0.0, omega.x), Vec3d(omega.y, -omega.x, 0.0));
    return Mat3d(1.0) + a * k + b * (k * k);
}

// Gram-Schmidt on the columns: takes out the round-off that composing many rotations gathers.
Mat3d orthonormalised(const Mat3d& r) {
    const Vec3d x = glm::normalize(r[0]);
    const Vec3d y = glm::normalize(r[1] - glm::dot(x, r[1]) * x);
    return Mat3d(x, y, glm::cross(x, y));
}

Pair pair_with(const MeshBvh& target, const Vec3d& p, float search_mm) {
    Pair pair;
    ClosestPoint c;
    if (!target.closest_point(Vec3f(p), search_mm, c)) return pair;
    const TriangleMesh& mesh = target.mesh();
    const Triangle& t = mesh.triangles[c.triangle];
    const Vec3d a(mesh.positions[t.x]), b(mesh.positions[t.y]), d(mesh.positions[t.z]);
    const Vec3d n = glm::cross(b - a, d - a);
    const double length = glm::length(n);
    if (!(length > 0.0)) return pair;  // a degenerate triangle has no plane to slide on
    pair.normal = n / length;
    // The plane through the triangle's corner, not through c.point: the residual then stays exact
    // in double where the float closest point would floor it at float round-off.
    pair.offset = glm::dot(pair.normal, a);
    pair.distance = c.distance;
    return pair;
}

// reject_factor x the median distance of the paired points, floored (kRejectFloorFactor).
double rejection_mm(const std::vector<Pair>& pairs, const IcpOptions& options) {
    if (!(options.reject_factor > 0.0)) return kInfinity;
    std::vector<float> distances;
    distances.reserve(pairs.size());
    for (const Pair& p : pairs)
        if (p.paired()) distances.push_back(p.distance);
    if (distances.empty()) return kInfinity;
    auto mid = distances.begin() + distances.size() / 2;
    std::nth_element(distances.begin(), mid, distances.end());
    return std::max(options.reject_factor * double(*mid), kRejectFloorFactor * options.converged_mm);
}

// The distance below which the closest `fraction` of the paired weight lies (trimmed ICP).
double trimming_mm(const std::vector<Pair>& pairs, const std::vector<double>& weights, double fraction) {
    if (!(fraction < 1.0)) return kInfinity;
    std::vector<std::pair<float, double>> dw;
    dw.reserve(pairs.size());
    double total = 0;
    for (size_t i = 0; i < pairs.size(); ++i)
        if (pairs[i].paired()) {
            const double w = weights.empty() ? 1.0 : weights[i];
            dw.emplace_back(pairs[i].distance, w);
            total += w;
        }
    if (dw.empty()) return kInfinity;
    std::sort(dw.begin(), dw.end());
    double acc = 0;
    for (const auto& [d, w] : dw)
        if ((acc += w) >= fraction * total) return double(d);
    return double(dw.back().first);
}

template <class... Args> std::string format(const char* fmt, Args... args) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, fmt, args...);
    return buffer;
}

}  // namespace

Mat3d euler_rotation(const Vec3d& angles_deg) {
    const Vec3d r = angles_deg * (kPi / 180.0);
    return rotation_of(Vec3d(0, 0, r.z)) * rotation_of(Vec3d(0, r.y, 0)) * rotation_of(Vec3d(r.x, 0, 0));
}

Vec3d euler_angles_deg(const Mat3d& m) {
    // With R = Rz Ry Rx: R(2,0) = -sin y, R(2,1) / R(2,2) = tan x, R(1,0) / R(0,0) = tan z; GLM is m[col][row].
    const double y = std::asin(std::clamp(-m[0][2], -1.0, 1.0));
    const double x = std::atan2(m[1][2], m[2][2]);
    const double z = std::atan2(m[0][1], m[0][0]);
    return Vec3d(x, y, z) * (180.0 / kPi);
}

IcpResult align_icp(const std::vector<Vec3d>& source, const std::vector<double>& weights, const MeshBvh& target,
                    const IcpOptions& options) {
    if (!weights.empty() && weights.size() != source.size())
        throw Error("align_icp: expected one weight per source point (" + std::to_string(source.size()) +
                    "), got " + std::to_string(weights.size()));
    if (options.max_iterations < 0 || !(options.search_mm > 0.0) || !(options.converged_mm > 0.0))
        throw Error("align_icp: max_iterations must be >= 0, search_mm and converged_mm > 0");
    if (!(options.trim_fraction > 0.0 && options.trim_fraction <= 1.0)) throw Error("align_icp: trim_fraction must be in (0, 1]");
    if (options.scale && !(options.scale_min > 0.0 && options.scale_min <= 1.0 && options.scale_max >= 1.0))
        throw Error("align_icp: the scale bounds must hold 1 (0 < scale_min <= 1 <= scale_max)");
    auto weight = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };

    IcpResult result;
    Pose pose;
    double total = 0;
    for (size_t i = 0; i < source.size(); ++i) {
        pose.centroid += weight(i) * source[i];
        total += weight(i);
    }
    if (!(total > 0.0)) {
        result.message = "no source points (or all weights zero): nothing to align";
        return result;
    }
    pose.centroid /= total;
    double spread = 0;
    for (size_t i = 0; i < source.size(); ++i) {
        const Vec3d arm = source[i] - pose.centroid;
        spread += weight(i) * glm::dot(arm, arm);
    }
    const double radius = spread > 0.0 ? std::sqrt(spread / total) : 1.0;  // the source's RMS radius, mm

    const int unknowns = options.scale ? 7 : 6;
    std::vector<Vec3d> moved = source;  // pose.apply(source), the points as the current pose places them
    std::vector<Pair> pairs(source.size());
    double motion = kInfinity;
    double damping = kRegulariser, previous_rms = kInfinity;
    NormalEquations last;
    double last_kept_mm = kInfinity;
    for (int iteration = 0;; ++iteration) {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, source.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i != r.end(); ++i) pairs[i] = pair_with(target, moved[i], float(options.search_mm));
        });
        const double reject_mm = std::min(rejection_mm(pairs, options), trimming_mm(pairs, weights, options.trim_fraction));
        last_kept_mm = reject_mm;
        // Linearised about the moved centroid (centroid + translation, where the pose takes c):
        // y' = y + omega x (y - c') + dt + ds (y - c'), each row in mm per mm of unknown.
        const Vec3d center = pose.centroid + pose.translation;
        const NormalEquations eq = tbb::parallel_deterministic_reduce(
            tbb::blocked_range<size_t>(0, source.size(), kGrain), NormalEquations{},
            [&](const tbb::blocked_range<size_t>& r, NormalEquations sum) {
                for (size_t i = r.begin(); i != r.end(); ++i) {
                    const Pair& p = pairs[i];
                    if (!p.paired() || p.distance > reject_mm || !(weight(i) > 0.0)) continue;
                    const Vec3d arm = moved[i] - center;
                    const Vec3d turn = glm::cross(arm, p.normal) / radius;
                    const double row[kMaxUnknowns] = {turn.x, turn.y, turn.z, p.normal.x, p.normal.y, p.normal.z,
                                                      glm::dot(p.normal, arm) / radius};
                    sum.add(row, unknowns, weight(i), glm::dot(p.normal, moved[i]) - p.offset);
                }
                return sum;
            },
            [](NormalEquations a, const NormalEquations& b) {
                a.join(b);
                return a;
            });

        last = eq;
        const double rms = eq.weight > 0.0 ? std::sqrt(eq.weighted_r2 / eq.weight) : 0.0;
        if (iteration == 0) result.rms_before_mm = rms;
        const bool improved = rms < kStallRatio * previous_rms;
        damping = improved ? std::max(kRegulariser, 0.1 * damping) : std::min(10.0 * damping, kMaxDamping);
        previous_rms = rms;
        result.rms_after_mm = rms;
        result.pairs = eq.pairs;
        result.iterations = iteration;
        if (result.converged) {
            result.message = format("converged after %d iterations (the last moved points by %.2g mm at most)%s",
                                    iteration, motion, damping > kDampedNote * kRegulariser ? kDamped : "");
            break;
        }
        if (iteration == options.max_iterations) {
            result.message = format("stopped after %d iterations, not converged (the last moved points by up to %.3g mm)",
                                    iteration, motion);
            break;
        }
        if (eq.pairs < size_t(unknowns)) {
            result.message = format("only %zu source points lie within %.3g mm of the target; %d are needed",
                                    eq.pairs, options.search_mm, unknowns);
            break;
        }
        double step[kMaxUnknowns] = {};
        if (!solve_cholesky(eq, unknowns, damping * eq.weight, step)) {
            result.message = "the fit's normal equations are not positive definite (non-finite points?)";
            break;
        }
        pose.rotation = orthonormalised(rotation_of(Vec3d(step[0], step[1], step[2]) / radius) * pose.rotation);
        pose.translation += Vec3d(step[3], step[4], step[5]);
        if (options.scale) {
            pose.scale = std::clamp(pose.scale * std::exp(step[6] / radius), options.scale_min, options.scale_max);
            result.scale_at_bound = pose.scale <= options.scale_min || pose.scale >= options.scale_max;
        }

        motion = tbb::parallel_reduce(
            tbb::blocked_range<size_t>(0, source.size(), 256), 0.0,
            [&](const tbb::blocked_range<size_t>& r, double largest) {
                for (size_t i = r.begin(); i != r.end(); ++i) {
                    const Vec3d next = pose.apply(source[i]);
                    largest = std::max(largest, glm::length(next - moved[i]));
                    moved[i] = next;
                }
                return largest;
            },
            [](double a, double b) { return std::max(a, b); });
        result.converged = motion < options.converged_mm;
    }

    if (result.scale_at_bound)
        result.message = format("the scale ran onto its bound %.4g (allowed %.4g .. %.4g): the fit shrinks or swells the "
                                "mesh rather than placing it, so there is no fit", pose.scale, options.scale_min, options.scale_max);
    // The scale's standard error: Cov = sigma^2 (sum w^2 / sum w) A^-1 for independent residuals
    // of variance sigma^2; neighbouring residuals are correlated, so the weight per independent
    // one is at least options.correlation_weight.
    if (options.scale && last.pairs > size_t(unknowns) && last.weight > 0.0) {
        NormalEquations unit = last;
        for (int i = 0; i < kMaxUnknowns; ++i) unit.b[i] = i == 6 ? 1.0 : 0.0;
        double column[kMaxUnknowns] = {};
        if (solve_cholesky(unit, unknowns, kRegulariser * last.weight, column)) {
            const double sigma2 = last.weighted_r2 / last.weight;
            const double per_residual = std::max(last.weight2 / last.weight, options.correlation_weight);
            const double var_log = sigma2 * per_residual * column[6] / (radius * radius);
            result.scale_sigma = pose.scale * std::sqrt(std::max(0.0, var_log));
        }
    }
    // How much of the source the fit lays on the target.
    {
        double matched = 0;
        const double within = options.matched_mm > 0.0 ? options.matched_mm : last_kept_mm;
        for (size_t i = 0; i < source.size(); ++i)
            if (pairs[i].paired() && pairs[i].distance <= within) matched += weight(i);
        result.matched_fraction = matched / total;
    }
    result.scale = pose.scale;
    result.translation = pose.translation;
    result.rotation_deg = euler_angles_deg(pose.rotation);
    const Mat3d linear = pose.scale * pose.rotation;
    result.transform = Mat4d(linear);
    result.transform[3] = glm::dvec4(pose.centroid + pose.translation - linear * pose.centroid, 1.0);
    return result;
}

}  // namespace voxray
