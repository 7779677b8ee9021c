// `--iso auto`: the ISO-50 threshold, midway between the background peak and the material peak
// of the volume's histogram (the usual rule for CT surfaces). Which two peaks: when the mesh is
// known, the adjacent pair of peaks whose interval holds the median value at the mesh's
// vertices (the mesh lies on the boundary it was made from, e.g. air|bone rather than
// air|tissue); otherwise the two most prominent peaks. The peaks found are reported.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxray/volume/volume.h"

namespace voxray {

struct HistogramPeak {
    double value = 0;       // the bin centre
    double fraction = 0;    // of the voxels in the bin (smoothed)
    double prominence = 0;  // height over the higher of the two saddles to a higher peak (fraction)
    double mass = 0;        // fraction of all voxels above that saddle level: what makes it a material
};

struct IsoThreshold {
    double iso = 0;
    HistogramPeak background, material;
    std::vector<HistogramPeak> peaks;  // every significant peak, by value
    std::string how;                   // a sentence saying which peaks and why
};

// `values_at_mesh`: the field at the mesh's vertices, or empty. Throws when the histogram has
// fewer than two peaks (a constant or one-material volume: give --iso explicitly).
IsoThreshold auto_iso_threshold(const Volume& volume, const std::vector<float>& values_at_mesh = {});

// What compare, thickness and porosity use: the given value (how = "given (--iso)", no peaks),
// else auto_iso_threshold's.
IsoThreshold given_or_auto_iso(std::optional<double> given, const Volume& volume,
                               const std::vector<float>& values_at_mesh = {});

}  // namespace voxray
