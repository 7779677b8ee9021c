// Area-weighted statistics of signed deviations (one direction of a compare): the distribution
// figures (mean, RMS, percentiles, within tolerance, areas) come from the samples that stand for
// area (the face points, uniform in area); the extremes (min, max, Hausdorff) from every sample,
// vertices included. No-data samples are counted apart, never folded in as zero.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/analysis/compare/deviation.h"

namespace voxray {

struct DeviationStats {
    uint64_t samples = 0, with_data = 0;
    uint64_t outside_volume = 0, no_surface = 0;  // the no-data samples by reason
    double area_mm2 = 0, no_data_area_mm2 = 0;
    double min = 0, max = 0, mean = 0, mean_abs = 0, rms = 0, stddev = 0;
    // The sampling error of `mean`: sqrt(sum w^2 (d - mean)^2) / sum w, as for independent
    // samples (the per-triangle stratification makes the true error smaller still).
    double mean_standard_error = 0;
    double p1 = 0, p5 = 0, p50 = 0, p95 = 0, p99 = 0;  // weighted percentiles of the signed distance
    double hausdorff = 0;                              // max |d|: the one-sided Hausdorff distance
    double within_tolerance = 0;                       // area fraction with |d| <= tolerance
    double tolerance = 0;
};

DeviationStats deviation_stats(const std::vector<SurfaceSample>& samples, const std::vector<SampleDeviation>& deviations,
                               double tolerance_mm);

// The weighted q-quantile (q in [0, 1]) of values: the smallest v with at least q of the weight
// at or below it.
double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double q);

}  // namespace voxray
