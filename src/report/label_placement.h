// Where a point's label goes: beside the point, in the first of eight positions (right, left,
// above, below, then the diagonals) where it overlaps no marker, no label placed before it and
// stays inside the frame; private to src/report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxray/report/svg_charts.h"

namespace voxray::report_detail {

// The width of `text` at the charts' 11 px sans-serif: 0.6 em per character (UTF-8 continuation
// bytes not counted), a bound that holds for DejaVu/Liberation Sans digits and letters.
double text_width(const std::string& text);
constexpr double kLabelHeight = 12.0;  // ascent + descent of the 11 px font

struct PlacedLabel {
    double x = 0, baseline = 0;  // where the start-anchored <text> goes
    report::ChartRect box;        // the pixels it covers
};

// `markers` may include the point's own marker; nothing is returned when no position is free.
std::optional<PlacedLabel> place_label(const std::string& text, double x, double y, const report::ChartRect& frame,
                                       const std::vector<report::ChartRect>& markers,
                                       const std::vector<report::ChartRect>& labels);

}  // namespace voxray::report_detail
