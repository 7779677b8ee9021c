#include "voxray/analysis/compare/iso_threshold.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr int kBins = 256;
constexpr double kSmoothBins = 3.0;      // Gaussian sigma of the smoothing, in bins
// A peak counts when the voxels it holds above its saddles are at least this fraction of all
// voxels: a material, not a ripple on a partial-volume plateau or noise on a material's peak.
constexpr double kMinPeakMass = 0.01;

// Fraction of the voxels per bin over [lo, hi], smoothed with a Gaussian.
std::vector<double> smoothed_histogram(const Volume& v, double lo, double hi) {
    std::vector<double> h(kBins, 0.0);
    const double scale = kBins / (hi - lo);
    uint64_t n = 0;
    visit_voxel_type(v.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* d = v.data<T>();
        for (uint64_t i = 0; i < v.voxel_count(); ++i) {
            const double x = double(d[i]);
            if (!std::isfinite(x)) continue;
            h[size_t(std::clamp(int((x - lo) * scale), 0, kBins - 1))] += 1.0;
            ++n;
        }
    });
    const int r = int(std::ceil(3 * kSmoothBins));
    std::vector<double> w(size_t(2 * r + 1));
    for (int k = -r; k <= r; ++k) w[size_t(k + r)] = std::exp(-0.5 * k * k / (kSmoothBins * kSmoothBins));
    std::vector<double> out(kBins, 0.0);
    for (int b = 0; b < kBins; ++b) {
        double sum = 0, wsum = 0;
        for (int k = -r; k <= r; ++k)
            if (b + k >= 0 && b + k < kBins) sum += w[size_t(k + r)] * h[size_t(b + k)], wsum += w[size_t(k + r)];
        out[size_t(b)] = n ? sum / wsum / double(n) : 0.0;
    }
    return out;
}

struct RawPeak {
    int bin;
    double prominence;  // height over the higher of its two saddles
    double mass;        // the fraction of voxels above that level between the saddles
};

// Local maxima with their topographic prominence (height over the higher of the lowest points
// between them and the nearest higher peak on either side) and the mass above that level.
std::vector<RawPeak> peaks_with_prominence(const std::vector<double>& h) {
    std::vector<RawPeak> peaks;
    const int n = int(h.size());
    for (int b = 0; b < n; ++b) {
        const double l = b > 0 ? h[size_t(b - 1)] : -1.0, r = b + 1 < n ? h[size_t(b + 1)] : -1.0;
        if (!(h[size_t(b)] > l && h[size_t(b)] >= r)) continue;
        double left_min = h[size_t(b)], right_min = h[size_t(b)];
        int li = b, ri = b;
        int i = b - 1;
        for (; i >= 0 && h[size_t(i)] <= h[size_t(b)]; --i)
            if (h[size_t(i)] < left_min) left_min = h[size_t(i)], li = i;
        if (i < 0) left_min = 0.0;  // no higher peak to the left: the saddle is the floor
        int j = b + 1;
        for (; j < n && h[size_t(j)] <= h[size_t(b)]; ++j)
            if (h[size_t(j)] < right_min) right_min = h[size_t(j)], ri = j;
        if (j >= n) right_min = 0.0;
        const double base = std::max(left_min, right_min);
        double mass = 0.0;
        for (int k = li; k <= ri; ++k) mass += std::max(0.0, h[size_t(k)] - base);
        peaks.push_back(RawPeak{b, h[size_t(b)] - base, mass});
    }
    return peaks;
}

std::string describe(const HistogramPeak& p) {
    std::ostringstream s;
    s << p.value << " (" << 100.0 * p.fraction << "% of voxels per bin)";
    return s.str();
}

}  // namespace

IsoThreshold auto_iso_threshold(const Volume& volume, const std::vector<float>& values_at_mesh) {
    const double lo = volume.min_value(), hi = volume.max_value();
    if (!(hi > lo)) throw Error("--iso auto: the volume is constant; give --iso VALUE");
    const std::vector<double> h = smoothed_histogram(volume, lo, hi);
    const double bin = (hi - lo) / kBins;
    IsoThreshold out;
    for (const RawPeak& p : peaks_with_prominence(h))
        if (p.mass >= kMinPeakMass) {
            const int b = p.bin;
            // The vertex of the parabola through the peak bin and its neighbours: sub-bin position.
            double offset = 0.0;
            if (b > 0 && b + 1 < kBins) {
                const double l = h[size_t(b - 1)], c = h[size_t(b)], r = h[size_t(b + 1)], den = l - 2 * c + r;
                if (den < 0) offset = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
            }
            out.peaks.push_back(HistogramPeak{lo + (b + 0.5 + offset) * bin, h[size_t(b)], p.prominence, p.mass});
        }
    if (out.peaks.size() < 2)
        throw Error("--iso auto: the histogram has " + std::to_string(out.peaks.size()) +
                    " peak(s), not a background and a material; give --iso VALUE");

    std::ostringstream how;
    size_t a = 0, b = 1;
    bool chosen = false;
    if (!values_at_mesh.empty()) {
        std::vector<float> v(values_at_mesh.begin(), values_at_mesh.end());
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        const double median = v[v.size() / 2];
        for (size_t i = 0; i + 1 < out.peaks.size(); ++i)
            if (out.peaks[i].value <= median && median <= out.peaks[i + 1].value) {
                a = i, b = i + 1, chosen = true;
                how << "the adjacent peaks around the median value at the mesh's vertices (" << median << ")";
                break;
            }
        if (!chosen) how << "the median value at the mesh's vertices (" << median << ") lies outside every pair of peaks, so ";
    }
    if (!chosen) {
        // The two most prominent peaks, in value order.
        std::vector<size_t> order(out.peaks.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return out.peaks[x].prominence > out.peaks[y].prominence; });
        a = std::min(order[0], order[1]), b = std::max(order[0], order[1]);
        how << "the two most prominent peaks";
    }
    out.background = out.peaks[a];
    out.material = out.peaks[b];
    out.iso = 0.5 * (out.background.value + out.material.value);
    std::ostringstream text;
    text << "ISO-50 " << out.iso << ": midway between the background peak at " << describe(out.background)
         << " and the material peak at " << describe(out.material) << ", " << how.str() << "; " << out.peaks.size()
         << " peaks found";
    out.how = text.str();
    return out;
}

IsoThreshold given_or_auto_iso(std::optional<double> given, const Volume& volume, const std::vector<float>& values_at_mesh) {
    if (!given) return auto_iso_threshold(volume, values_at_mesh);
    IsoThreshold t;
    t.iso = *given;
    t.how = "given (--iso)";
    return t;
}

}  // namespace voxray
