// svg_scatter: points on linear or log axes with round ticks, labels placed where they collide
// with nothing (svg_charts.h).
#include <algorithm>
#include <cmath>
#include <string>

#include "label_placement.h"
#include "svg_format.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"
#include "voxray/report/svg_charts.h"

namespace voxray::report {

using report_detail::coord;
using report_detail::element;

namespace {

// One axis: its scale, its range and its ticks with their labels.
struct AxisMap {
    bool log = false;
    double lo = 0, hi = 1;  // the axis' ends, in data units
    std::vector<double> ticks;
    std::vector<std::string> labels;
    // 0 at lo, 1 at hi.
    double unit(double v) const {
        return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    }
};

AxisMap make_axis(const ChartAxis& axis, double vmin, double vmax, int target_ticks, const char* which) {
    AxisMap a;
    a.log = axis.scale == AxisScale::log ||
            (axis.scale == AxisScale::automatic && vmin > 0 && vmax / vmin > std::pow(10.0, 1.5));
    if (a.log) {
        if (!(vmin > 0)) throw Error(std::string("a log ") + which + " axis needs values > 0, got " + std::to_string(vmin));
        // Whole decades: the ends are labelled round values.
        a.lo = std::pow(10.0, std::floor(std::log10(vmin) + 1e-9));
        a.hi = std::pow(10.0, std::ceil(std::log10(vmax) - 1e-9));
        if (!(a.hi > a.lo)) a.hi = a.lo * 10;
        a.ticks = report_detail::log_ticks(a.lo, a.hi);
        for (double t : a.ticks) a.labels.push_back(report_detail::log_tick_label(t));
        return a;
    }
    // Linear: from 0 when the values lie between 0 and twice their minimum or more (a time, an
    // error: the zero is the scale), else from the data (values clustered far from 0); the ends
    // on ticks at or beyond the extreme values.
    double lo = vmin >= 0 && vmin <= 0.5 * vmax ? 0.0 : vmin, hi = vmax;
    if (!(hi > lo)) hi = lo + (lo == 0 ? 1.0 : std::abs(lo));
    report_detail::Ticks t = report_detail::nice_ticks(lo, hi, target_ticks);
    if (t.values.front() > lo + 1e-12 * t.step) t.values.insert(t.values.begin(), t.values.front() - t.step);
    if (t.values.back() < hi - 1e-12 * t.step) t.values.push_back(t.values.back() + t.step);
    a.lo = t.values.front();
    a.hi = t.values.back();
    a.ticks = t.values;
    for (double v : a.ticks) a.labels.push_back(report_detail::tick_label(v, t.step));
    return a;
}

}  // namespace

std::string svg_scatter(const ScatterChart& chart, int width, int height, ScatterLayout* layout_out) {
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    size_t n = 0;
    for (const ScatterSeries& s : chart.series)
        for (const ScatterPoint& p : s.points) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error("scatter chart: point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") is not finite");
            xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
            ++n;
        }
    if (n == 0) throw Error("scatter chart: no points");

    const double left = 70, right = 16, top = chart.title.empty() ? 30 : 48, bottom = 46;
    const double plot_w = width - left - right, plot_h = height - top - bottom;
    if (plot_w < 60 || plot_h < 60)
        throw Error("a scatter chart of " + std::to_string(width) + "x" + std::to_string(height) + " pixels is too small");
    const AxisMap ax = make_axis(chart.x, xmin, xmax, std::max(3, int(plot_w / 120)), "x");
    const AxisMap ay = make_axis(chart.y, ymin, ymax, std::max(3, int(plot_h / 70)), "y");
    auto px = [&](double x) { return left + ax.unit(x) * plot_w; };
    auto py = [&](double y) { return top + plot_h - ay.unit(y) * plot_h; };

    std::string s = report_detail::svg_open("chart scatter", width, height, chart.title.empty() ? "scatter chart" : chart.title);
    s += element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}}) + "\n";
    // Grid and ticks.
    for (size_t i = 0; i < ax.ticks.size(); ++i) {
        const std::string x = coord(px(ax.ticks[i]));
        s += element("line", {{"class", "grid"}, {"x1", x}, {"x2", x}, {"y1", coord(top)}, {"y2", coord(top + plot_h)}, {"stroke", "#ececec"}}) +
             element("text", {{"class", "tick x"}, {"x", x}, {"y", coord(top + plot_h + 15)}, {"text-anchor", "middle"}}, ax.labels[i]) + "\n";
    }
    for (size_t i = 0; i < ay.ticks.size(); ++i) {
        const std::string y = coord(py(ay.ticks[i]));
        s += element("line", {{"class", "grid"}, {"x1", coord(left)}, {"x2", coord(left + plot_w)}, {"y1", y}, {"y2", y}, {"stroke", "#ececec"}}) +
             element("text", {{"class", "tick y"}, {"x", coord(left - 6)}, {"y", coord(py(ay.ticks[i]) + 4)}, {"text-anchor", "end"}}, ay.labels[i]) + "\n";
    }
    s += element("path", {{"class", "axes"}, {"d", "M" + coord(left) + " " + coord(top) + "V" + coord(top + plot_h) + "H" + coord(left + plot_w)},
                          {"stroke", "#333"}, {"fill", "none"}}) + "\n";
    if (!chart.title.empty())
        s += element("text", {{"class", "title"}, {"x", coord(left)}, {"y", "20"}, {"font-size", "14"}}, html_escape(chart.title)) + "\n";
    const std::string x_label = chart.x.label + (ax.log ? " (log scale)" : "");
    const std::string y_label = chart.y.label + (ay.log ? " (log scale)" : "");
    s += element("text", {{"class", "axis-label"}, {"x", coord(left + plot_w / 2)}, {"y", coord(height - 10)}, {"text-anchor", "middle"}},
                 html_escape(x_label)) + "\n";
    s += element("text", {{"class", "axis-label"}, {"x", "16"}, {"y", coord(top + plot_h / 2)}, {"text-anchor", "middle"},
                          {"transform", "rotate(-90 16 " + coord(top + plot_h / 2) + ")"}},
                 html_escape(y_label)) + "\n";
    // The legend: one line in the top margin, right-aligned, series names in their colours.
    {
        double x = left + plot_w;
        for (auto it = chart.series.rbegin(); it != chart.series.rend(); ++it) {
            if (it->name.empty()) continue;
            const std::string text = "● " + it->name;
            s += element("text", {{"class", "legend"}, {"x", coord(x)}, {"y", coord(top - 10)}, {"text-anchor", "end"}, {"fill", it->colour}},
                         html_escape(text)) + "\n";
            x -= report_detail::text_width(text) + 14;
        }
    }

    // Lines, then points, then labels over everything.
    std::vector<ChartRect> obstacles;
    for (const ScatterSeries& ser : chart.series) {
        if (!ser.joined || ser.points.size() < 2) continue;
        std::vector<ScatterPoint> sorted = ser.points;
        std::sort(sorted.begin(), sorted.end(), [](const ScatterPoint& a, const ScatterPoint& b) { return a.x < b.x; });
        std::string pts;
        for (const ScatterPoint& p : sorted) pts += coord(px(p.x)) + "," + coord(py(p.y)) + " ";
        s += element("polyline", {{"class", "series-line"}, {"fill", "none"}, {"stroke", ser.colour}, {"stroke-width", "1.5"}, {"points", pts}}) + "\n";
    }
    struct Pending {
        double x, y;
        const std::string* label;
    };
    std::vector<Pending> labelled;
    for (const ScatterSeries& ser : chart.series)
        for (const ScatterPoint& p : ser.points) {
            const double x = px(p.x), y = py(p.y);
            const double r = ser.ringed ? 7 : 4;
            obstacles.push_back(ChartRect{x - r, y - r, x + r, y + r});
            const std::string tip = (p.label.empty() ? "" : p.label + ": ") + "(" + report_detail::log_tick_label(p.x) + ", " +
                                    report_detail::log_tick_label(p.y) + ")";
            s += element("circle", {{"class", "point"}, {"cx", coord(x)}, {"cy", coord(y)}, {"r", "4"}, {"fill", ser.colour}},
                         "<title>" + html_escape(tip) + "</title>");
            if (ser.ringed) s += element("circle", {{"cx", coord(x)}, {"cy", coord(y)}, {"r", "7"}, {"fill", "none"}, {"stroke", ser.colour}});
            s += "\n";
            if (!p.label.empty()) labelled.push_back({x, y, &p.label});
        }
    ScatterLayout layout;
    layout.x_log = ax.log;
    layout.y_log = ay.log;
    layout.plot = ChartRect{left, top, left + plot_w, top + plot_h};
    layout.markers = obstacles;
    for (const Pending& l : labelled) {
        const std::optional<report_detail::PlacedLabel> at = report_detail::place_label(*l.label, l.x, l.y, layout.plot, obstacles, layout.labels);
        if (!at) {
            ++layout.hidden_labels;
            continue;
        }
        layout.labels.push_back(at->box);
        s += element("text", {{"class", "label"}, {"x", coord(at->x)}, {"y", coord(at->baseline)}},
                     html_escape(*l.label)) + "\n";
    }
    if (layout_out) *layout_out = layout;
    return s + "</svg>";
}

}  // namespace voxray::report
