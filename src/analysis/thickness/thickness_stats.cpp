// Area-weighted statistics of the face points' thickness (thickness.h), and the minimum over
// every point.
#include <algorithm>
#include <cmath>
#include <limits>

#include "voxray/analysis/thickness/thickness.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

ThicknessStats thickness_stats(const std::vector<ThicknessPoint>& points, const std::vector<double>& thickness,
                               std::optional<double> min_wall_mm) {
    if (points.size() != thickness.size()) throw Error("thickness_stats: one thickness per point is needed");
    ThicknessStats s;
    std::vector<std::pair<double, double>> vw;
    double sum = 0, sum2 = 0, thin = 0;
    s.min = INFINITY, s.max = -INFINITY;
    for (size_t i = 0; i < points.size(); ++i) {
        if (points[i].vertex >= 0) continue;  // vertices are not area-uniform
        ++s.points;
        const double w = points[i].weight_mm2, x = thickness[i];
        if (!std::isfinite(x)) {
            s.no_data_area_mm2 += w;
            continue;
        }
        ++s.with_data;
        s.area_mm2 += w;
        sum += w * x, sum2 += w * x * x;
        if (min_wall_mm && x < *min_wall_mm) thin += w;
        s.min = std::min(s.min, x), s.max = std::max(s.max, x);
        vw.emplace_back(x, w);
    }
    if (s.with_data == 0 || !(s.area_mm2 > 0)) {
        s.min = s.max = s.mean = s.stddev = s.p1 = s.p5 = s.p50 = s.p95 = s.p99 = kNaN;
        return s;
    }
    s.mean = sum / s.area_mm2;
    s.stddev = std::sqrt(std::max(0.0, sum2 / s.area_mm2 - s.mean * s.mean));
    s.thin_fraction = thin / s.area_mm2;
    std::sort(vw.begin(), vw.end());
    double total = 0;
    for (const auto& [x, w] : vw) total += w;
    const std::pair<double*, double> qs[] = {{&s.p1, 0.01}, {&s.p5, 0.05}, {&s.p50, 0.5}, {&s.p95, 0.95}, {&s.p99, 0.99}};
    for (const auto& [out, q] : qs) {
        double acc = 0;
        *out = vw.back().first;
        for (const auto& [x, w] : vw)
            if ((acc += w) >= q * total) {
                *out = x;
                break;
            }
    }
    return s;
}

std::pair<double, Vec3d> thickness_minimum(const ThicknessResult& r, const std::vector<double>& thickness) {
    double best = INFINITY;
    Vec3d at(0.0);
    for (size_t i = 0; i < thickness.size() && i < r.points.size(); ++i)
        if (std::isfinite(thickness[i]) && thickness[i] < best) best = thickness[i], at = r.points[i].point;
    return {std::isfinite(best) ? best : kNaN, at};
}

}  // namespace voxray
