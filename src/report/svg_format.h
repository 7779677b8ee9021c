// Number formatting and axis ticks shared by the SVG charts; private to src/report.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace voxray::report_detail {

// <name a="v" ...>content</name>, or <name ... /> when content is empty. Attribute values are
// escaped here; content is markup (escape text with html_escape first).
using Attributes = std::initializer_list<std::pair<std::string_view, std::string>>;
std::string element(std::string_view name, Attributes attributes, std::string_view content = {});

// The opening <svg> of a chart: size, viewBox, role="img" with its label, default font.
std::string svg_open(const std::string& css_class, int width, int height, const std::string& label);

// An SVG coordinate: two decimals at most, trailing zeros dropped ("12.5", "40").
std::string coord(double v);

// About `target` evenly spaced "nice" values (1, 2 or 5 times a power of ten) inside [lo, hi].
struct Ticks {
    std::vector<double> values;
    double step = 1.0;
};
Ticks nice_ticks(double lo, double hi, int target = 5);

// Ticks of a log axis over [lo, hi] (both > 0): every power of ten inside, and 2 and 5 times
// them when the range spans fewer than three decades; at least the two ends' neighbouring
// round values are returned so a narrow range still gets labelled ticks.
std::vector<double> log_ticks(double lo, double hi);

// A log-axis tick label: "0.01", "20", "5e+04" (the shortest of %g).
std::string log_tick_label(double v);

// A tick label with as many decimals as the step needs: step 0.05 -> "0.15", step 10 -> "30".
std::string tick_label(double v, double step);

}  // namespace voxray::report_detail
