#include "svg_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "voxray/report/embed.h"

namespace voxray::report_detail {

std::string element(std::string_view name, Attributes attributes, std::string_view content) {
    // Appends rather than operator+ chains: GCC 12 warns falsely (-Wrestrict) on "<" + string.
    std::string s(1, '<');
    s.append(name);
    for (const auto& [key, value] : attributes) s.append(" ").append(key).append("=\"").append(report::html_escape(value)).append("\"");
    if (content.empty()) return s.append("/>");
    return s.append(">").append(content).append("</").append(name).append(">");
}

std::string svg_open(const std::string& css_class, int width, int height, const std::string& label) {
    const std::string w = std::to_string(width), h = std::to_string(height);
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"" + report::html_escape(css_class) + "\" width=\"" + w +
           "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\" role=\"img\" aria-label=\"" +
           report::html_escape(label) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
}

std::string coord(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
    std::string s = buf;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
}

Ticks nice_ticks(double lo, double hi, int target) {
    Ticks t;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
        t.values = {lo};
        return t;
    }
    const double raw = (hi - lo) / std::max(target, 1);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    t.step = (fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0) * magnitude;
    // Index-based, so accumulated rounding cannot add or drop the last tick.
    const double first = std::ceil(lo / t.step - 1e-9);
    for (double i = first; i * t.step <= hi + t.step * 1e-9; i += 1.0) t.values.push_back(i * t.step);
    return t;
}

std::vector<double> log_ticks(double lo, double hi) {
    std::vector<double> t;
    if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi)) return t;
    const int d0 = int(std::floor(std::log10(lo) + 1e-9)), d1 = int(std::ceil(std::log10(hi) - 1e-9));
    const int mantissas = d1 - d0 < 3 ? 3 : 1;  // 1, 2, 5 -- or the decades alone
    const double mantissa[3] = {1, 2, 5};
    for (int d = d0; d <= d1; ++d)
        for (int m = 0; m < mantissas; ++m) {
            const double v = mantissa[m] * std::pow(10.0, d);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
        }
    return t;
}

std::string log_tick_label(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string tick_label(double v, double step) {
    if (std::abs(v) < step * 1e-6) v = 0.0;  // no "-0"
    const double decimals = std::max(0.0, -std::floor(std::log10(step) + 1e-9));
    char buf[48];
    if (decimals > 6 || std::abs(v) >= 1e7)
        std::snprintf(buf, sizeof buf, "%.3g", v);
    else
        std::snprintf(buf, sizeof buf, "%.*f", int(decimals), v);
    return buf;
}

}  // namespace voxray::report_detail
