// Charts as inline SVG text (no script, no fonts to fetch): a histogram with an optional shaded
// band, and a colour legend for a false-colour image. Each call returns one <svg> element.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace voxray::report {

// E.g. compare's signed deviation histogram: bins between increasing edges, the tolerance band
// shaded behind them in its own colour.
struct HistogramChart {
    std::vector<double> edges;   // bins + 1, strictly increasing
    std::vector<double> counts;  // one per bin, >= 0 (counts or areas)
    std::optional<std::pair<double, double>> band;  // [lo, hi] in x units, shaded
    std::string x_label, y_label, title;
    std::vector<std::string> bin_colours;  // empty, or one CSS colour per bin (diverging map)
};

// One <rect class="bin"> per bin (zero-height for empty bins, so the count always matches).
// Throws voxray::Error on mismatched sizes or non-increasing edges.
std::string svg_histogram(const HistogramChart& chart, int width = 640, int height = 260);

// The scale beside a false-colour image: a gradient through the stops, evenly spaced round
// ticks over their range (not one per stop: a 256-stop colour map would be unreadable).
struct ColourLegend {
    std::vector<std::pair<double, std::string>> stops;  // value -> CSS colour, increasing values
    std::string units;                                  // e.g. "mm", shown after the scale
    std::optional<std::pair<double, double>> band;      // e.g. the tolerance, marked over the bar
    std::string band_colour = "rgba(0,0,0,0.25)";
};

// Throws voxray::Error with fewer than two stops or non-increasing values.
std::string svg_colour_legend(const ColourLegend& legend, int width = 480, int height = 60);

}  // namespace voxray::report
