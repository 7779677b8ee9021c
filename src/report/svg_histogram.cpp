// svg_histogram: bars over increasing edges, linear axes from 0, the band shaded behind.
#include <algorithm>
#include <cmath>
#include <string>

#include "svg_format.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"
#include "voxray/report/svg_charts.h"

namespace voxray::report {

using report_detail::coord;
using report_detail::element;
using report_detail::tick_label;

namespace {

void check_chart(const HistogramChart& chart) {
    if (chart.edges.size() < 2) throw Error("histogram needs at least 2 edges, got " + std::to_string(chart.edges.size()));
    const size_t bins = chart.edges.size() - 1;
    if (chart.counts.size() != bins)
        throw Error("histogram has " + std::to_string(bins) + " bins but " + std::to_string(chart.counts.size()) + " counts");
    if (!chart.bin_colours.empty() && chart.bin_colours.size() != bins)
        throw Error("histogram has " + std::to_string(bins) + " bins but " + std::to_string(chart.bin_colours.size()) +
                    " bin colours");
    for (size_t i = 0; i < bins; ++i) {
        if (!std::isfinite(chart.edges[i]) || !std::isfinite(chart.edges[i + 1]) || !(chart.edges[i + 1] > chart.edges[i]))
            throw Error("histogram edges must be finite and strictly increasing; edge " + std::to_string(i + 1) + " is not");
        if (!std::isfinite(chart.counts[i]) || chart.counts[i] < 0.0)
            throw Error("histogram count " + std::to_string(i) + " must be finite and >= 0");
    }
}

}  // namespace

std::string svg_histogram(const HistogramChart& chart, int width, int height) {
    check_chart(chart);
    // Room for the title above, tick labels and the x label below, tick labels and the y label left.
    const double left = 62, right = 14, top = chart.title.empty() ? 12 : 30, bottom = 44;
    const double plot_w = width - left - right, plot_h = height - top - bottom, base = top + plot_h;
    if (plot_w < 20 || plot_h < 20)
        throw Error("a histogram of " + std::to_string(width) + "x" + std::to_string(height) + " pixels is too small");

    const double x_lo = chart.edges.front(), x_hi = chart.edges.back();
    const double max_count = std::max(*std::max_element(chart.counts.begin(), chart.counts.end()), 0.0);
    // The y axis ends on a tick at or above the tallest bar, so the top gridline is labelled.
    report_detail::Ticks y_ticks = report_detail::nice_ticks(0.0, max_count > 0 ? max_count : 1.0, 4);
    if (y_ticks.values.back() < max_count) y_ticks.values.push_back(y_ticks.values.back() + y_ticks.step);
    const double y_hi = y_ticks.values.back();
    auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * plot_w; };
    auto py = [&](double y) { return base - y / y_hi * plot_h; };

    std::string s = report_detail::svg_open("chart histogram", width, height, chart.title.empty() ? "histogram" : chart.title);
    if (!chart.title.empty()) s += "<title>" + html_escape(chart.title) + "</title>\n";

    if (chart.band) {
        // Clipped to the plotted range: a band wider than the data still stays in the frame.
        const double lo = std::clamp(chart.band->first, x_lo, x_hi), hi = std::clamp(chart.band->second, x_lo, x_hi);
        const std::string tip = "band [" + tick_label(chart.band->first, 1e-3) + ", " + tick_label(chart.band->second, 1e-3) + "]";
        if (hi > lo)
            s += element("rect", {{"class", "band"}, {"x", coord(px(lo))}, {"y", coord(top)}, {"width", coord(px(hi) - px(lo))},
                                  {"height", coord(plot_h)}, {"fill", "#fbe7a1"}},
                         "<title>" + tip + "</title>") + "\n";
    }
    for (const double y : y_ticks.values)
        s += element("line", {{"class", "grid"}, {"x1", coord(left)}, {"x2", coord(left + plot_w)}, {"y1", coord(py(y))},
                              {"y2", coord(py(y))}, {"stroke", "#e3e3e3"}}) + "\n";
    for (size_t i = 0; i + 1 < chart.edges.size(); ++i) {
        const double x0 = px(chart.edges[i]), x1 = px(chart.edges[i + 1]), y = py(chart.counts[i]);
        const std::string tip = std::string("[") + tick_label(chart.edges[i], 1e-4) + ", " + tick_label(chart.edges[i + 1], 1e-4) +
                                "): " + tick_label(chart.counts[i], 1e-3);
        s += element("rect", {{"class", "bin"}, {"x", coord(x0)}, {"y", coord(y)}, {"width", coord(x1 - x0)},
                              {"height", coord(base - y)}, {"fill", chart.bin_colours.empty() ? "#4a6fa5" : chart.bin_colours[i]},
                              {"stroke", "#555"}, {"stroke-width", "0.5"}},  // a near-white bin of a diverging map stays visible
                     "<title>" + tip + "</title>") + "\n";
    }

    // Axes, ticks and labels on top of the bars.
    s += element("path", {{"class", "axes"}, {"d", std::string("M") + coord(left) + " " + coord(top) + "V" + coord(base) + "H" + coord(left + plot_w)},
                          {"stroke", "#333"}, {"fill", "none"}}) + "\n";
    const report_detail::Ticks x_ticks = report_detail::nice_ticks(x_lo, x_hi, std::max(2, int(plot_w / 90)));
    for (const double x : x_ticks.values)
        s += element("line", {{"x1", coord(px(x))}, {"x2", coord(px(x))}, {"y1", coord(base)}, {"y2", coord(base + 4)}, {"stroke", "#333"}}) +
             element("text", {{"x", coord(px(x))}, {"y", coord(base + 16)}, {"text-anchor", "middle"}}, tick_label(x, x_ticks.step)) + "\n";
    for (const double y : y_ticks.values)
        s += element("text", {{"x", coord(left - 6)}, {"y", coord(py(y) + 4)}, {"text-anchor", "end"}}, tick_label(y, y_ticks.step)) + "\n";
    if (!chart.title.empty())
        s += element("text", {{"class", "title"}, {"x", coord(left + plot_w / 2)}, {"y", "18"}, {"text-anchor", "middle"},
                              {"font-size", "13"}, {"font-weight", "bold"}},
                     html_escape(chart.title)) + "\n";
    if (!chart.x_label.empty())
        s += element("text", {{"x", coord(left + plot_w / 2)}, {"y", coord(height - 8)}, {"text-anchor", "middle"}},
                     html_escape(chart.x_label)) + "\n";
    if (!chart.y_label.empty())
        s += element("text", {{"x", "14"}, {"y", coord(top + plot_h / 2)}, {"text-anchor", "middle"},
                              {"transform", "rotate(-90 14 " + coord(top + plot_h / 2) + ")"}},
                     html_escape(chart.y_label)) + "\n";
    return s + "</svg>";
}

}  // namespace voxray::report
