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

// A time-against-error chart (voxray sweep's Pareto front, the path tracer's convergence): points
// in series, optionally joined in order of x, each point optionally labelled. Axes end on round
// ticks (1-2-5 steps; on a log axis the decades, with 2 and 5 between them when fewer than three
// decades show); a log axis where the values span more than 1.5 decades (Axis::scale auto).
// Labels are placed beside their points where they overlap no other label, no point and stay
// inside the chart; a label with no such place is left out and its text kept in the point's
// <title> tooltip (ScatterLayout::hidden_labels counts them).
enum class AxisScale { automatic, linear, log };
struct ChartAxis {
    std::string label;  // with units, e.g. "render time (s)"
    AxisScale scale = AxisScale::automatic;
};
struct ScatterPoint {
    double x = 0, y = 0;
    std::string label;  // empty: none
};
struct ScatterSeries {
    std::string name, colour = "#1f77b4";
    std::vector<ScatterPoint> points;
    bool joined = false;  // a line through the points in order of x
    bool ringed = false;  // a ring around each point (the Pareto front)
};
struct ScatterChart {
    std::string title;
    ChartAxis x, y;
    std::vector<ScatterSeries> series;
};
// A rectangle in the chart's pixels (y down).
struct ChartRect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool overlaps(const ChartRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    bool inside(const ChartRect& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};
// What svg_scatter decided: the scales, the plot's frame, each point's marker and each placed
// label's box (text width estimated at 0.6 em of the 11 px font, a safe bound for sans-serif).
struct ScatterLayout {
    bool x_log = false, y_log = false;
    ChartRect plot;
    std::vector<ChartRect> markers, labels;
    int hidden_labels = 0;
};

// Throws voxray::Error on no points, a non-finite value, or a log axis given a value <= 0.
std::string svg_scatter(const ScatterChart& chart, int width = 760, int height = 480, ScatterLayout* layout = nullptr);

}  // namespace voxray::report
