// svg_colour_legend: a horizontal bar with the colour map as a gradient, ticks below, units right.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "svg_format.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"
#include "voxray/report/svg_charts.h"

namespace voxray::report {

using report_detail::coord;
using report_detail::element;

namespace {

// Gradient ids must be unique within a page that holds several legends, and the same legend
// should give the same text (reports diff cleanly): the id is a hash of the content.
std::string gradient_id(const ColourLegend& legend) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a
    auto mix = [&](const std::string& s) {
        for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    };
    for (const auto& [value, colour] : legend.stops) mix(std::to_string(value) + colour);
    return "vxlegend-" + std::to_string(h % 1000000007ull);
}

}  // namespace

std::string svg_colour_legend(const ColourLegend& legend, int width, int height) {
    if (legend.stops.size() < 2) throw Error("a colour legend needs at least 2 stops, got " + std::to_string(legend.stops.size()));
    for (size_t i = 0; i + 1 < legend.stops.size(); ++i)
        if (!std::isfinite(legend.stops[i].first) || !std::isfinite(legend.stops[i + 1].first) ||
            !(legend.stops[i + 1].first > legend.stops[i].first))
            throw Error("colour legend stop values must be finite and strictly increasing; stop " + std::to_string(i + 1) + " is not");

    const double left = 12, right = legend.units.empty() ? 12 : 12 + 7.0 * double(legend.units.size()) + 8;
    const double bar_y = 6, bar_h = std::max(10.0, height - 30.0), bar_w = width - left - right;
    if (bar_w < 20) throw Error("a colour legend " + std::to_string(width) + " pixels wide is too small");
    const double lo = legend.stops.front().first, hi = legend.stops.back().first;
    auto px = [&](double v) { return left + (v - lo) / (hi - lo) * bar_w; };

    const std::string id = gradient_id(legend);
    std::string stops;
    for (const auto& [value, colour] : legend.stops)
        stops += element("stop", {{"offset", coord((value - lo) / (hi - lo) * 100) + "%"}, {"stop-color", colour}});
    std::string s = report_detail::svg_open("chart legend", width, height, "colour scale" + (legend.units.empty() ? "" : " in " + legend.units));
    s += "<defs>" + element("linearGradient", {{"id", id}, {"x1", "0"}, {"x2", "1"}, {"y1", "0"}, {"y2", "0"}}, stops) + "</defs>\n";
    s += element("rect", {{"class", "scale"}, {"x", coord(left)}, {"y", coord(bar_y)}, {"width", coord(bar_w)}, {"height", coord(bar_h)},
                          {"fill", "url(#" + id + ")"}, {"stroke", "#333"}}) + "\n";
    if (legend.band) {
        const double b_lo = std::clamp(legend.band->first, lo, hi), b_hi = std::clamp(legend.band->second, lo, hi);
        if (b_hi > b_lo)
            s += element("rect", {{"class", "band"}, {"x", coord(px(b_lo))}, {"y", coord(bar_y - 3)}, {"width", coord(px(b_hi) - px(b_lo))},
                                  {"height", coord(bar_h + 6)}, {"fill", legend.band_colour}, {"stroke", "#000"}, {"stroke-dasharray", "3 2"}}) + "\n";
    }
    const report_detail::Ticks ticks = report_detail::nice_ticks(lo, hi, std::max(2, int(bar_w / 70)));
    const double base = bar_y + bar_h;
    for (const double v : ticks.values)
        s += element("line", {{"x1", coord(px(v))}, {"x2", coord(px(v))}, {"y1", coord(base)}, {"y2", coord(base + 4)}, {"stroke", "#333"}}) +
             element("text", {{"x", coord(px(v))}, {"y", coord(base + 16)}, {"text-anchor", "middle"}},
                     report_detail::tick_label(v, ticks.step)) + "\n";
    if (!legend.units.empty())
        s += element("text", {{"x", coord(left + bar_w + 8)}, {"y", coord(bar_y + bar_h / 2 + 4)}}, html_escape(legend.units)) + "\n";
    return s + "</svg>";
}

}  // namespace voxray::report
