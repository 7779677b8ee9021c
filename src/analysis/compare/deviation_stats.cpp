#include "voxray/analysis/compare/deviation_stats.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_sort.h>

#include "voxray/core/error.h"

namespace voxray {

namespace {

// On value-sorted pairs: the smallest v with at least q of the weight at or below it.
double quantile_of_sorted(const std::vector<std::pair<double, double>>& vw, double q) {
    if (vw.empty()) return std::nan("");
    double total = 0;
    for (const auto& [v, w] : vw) total += w;
    const double target = q * total;
    double acc = 0;
    for (const auto& [v, w] : vw) {
        acc += w;
        if (acc >= target) return v;
    }
    return vw.back().first;
}

}  // namespace

double weighted_quantile(std::vector<std::pair<double, double>> vw, double q) {
    std::sort(vw.begin(), vw.end());
    return quantile_of_sorted(vw, q);
}

DeviationStats deviation_stats(const std::vector<SurfaceSample>& samples, const std::vector<SampleDeviation>& deviations,
                               double tolerance_mm) {
    if (samples.size() != deviations.size()) throw Error("deviation_stats: one deviation per sample is needed");
    DeviationStats s;
    s.samples = samples.size();
    s.tolerance = tolerance_mm;
    std::vector<std::pair<double, double>> vw;
    vw.reserve(samples.size());
    double sum = 0, sum_abs = 0, sum2 = 0, within = 0;
    s.min = INFINITY, s.max = -INFINITY;
    for (size_t i = 0; i < samples.size(); ++i) {
        const double w = samples[i].weight_mm2;
        const SampleDeviation& d = deviations[i];
        if (d.no_data != NoData::none) {
            s.no_data_area_mm2 += w;
            (d.no_data == NoData::outside_volume ? s.outside_volume : s.no_surface)++;
            continue;
        }
        const double x = d.distance;
        ++s.with_data;
        s.min = std::min(s.min, x), s.max = std::max(s.max, x);
        s.hausdorff = std::max(s.hausdorff, std::abs(x));
        if (!(w > 0)) continue;  // a vertex: extremes only
        s.area_mm2 += w;
        sum += w * x, sum_abs += w * std::abs(x), sum2 += w * x * x;
        within += std::abs(x) <= tolerance_mm ? w : 0.0;
        vw.emplace_back(x, w);
    }
    if (s.with_data == 0 || !(s.area_mm2 > 0)) {
        s.min = s.max = s.mean = s.mean_abs = s.rms = s.stddev = s.mean_standard_error = std::nan("");
        s.p1 = s.p5 = s.p50 = s.p95 = s.p99 = std::nan("");
        return s;
    }
    s.mean = sum / s.area_mm2;
    s.mean_abs = sum_abs / s.area_mm2;
    s.rms = std::sqrt(sum2 / s.area_mm2);
    s.stddev = std::sqrt(std::max(0.0, sum2 / s.area_mm2 - s.mean * s.mean));
    s.within_tolerance = within / s.area_mm2;
    double spread = 0;
    for (const auto& [x, w] : vw) spread += w * w * (x - s.mean) * (x - s.mean);
    s.mean_standard_error = std::sqrt(spread) / s.area_mm2;
    tbb::parallel_sort(vw.begin(), vw.end());  // once, for all the percentiles
    s.p1 = quantile_of_sorted(vw, 0.01);
    s.p5 = quantile_of_sorted(vw, 0.05);
    s.p50 = quantile_of_sorted(vw, 0.50);
    s.p95 = quantile_of_sorted(vw, 0.95);
    s.p99 = quantile_of_sorted(vw, 0.99);
    return s;
}

}  // namespace voxray
