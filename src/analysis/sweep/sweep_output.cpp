// Sweep results on disk: CSV for spreadsheets, JSON for scripts, and a hand-written SVG chart
// of time against error with the Pareto front marked (no plotting dependency).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

std::ofstream open_out(const std::string& path) {
    std::ofstream f(path);
    if (!f) throw Error(path + ": cannot write");
    return f;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string xml_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

}  // namespace

void write_sweep_csv(const std::vector<SweepPoint>& points, const std::string& path) {
    std::ofstream f = open_out(path);
    f << "settings,seconds,rmse,max_abs,mean_de2000,pareto\n";
    for (const SweepPoint& p : points)
        f << csv_field(join(p.overrides, " ")) << ',' << p.seconds << ',' << p.error.rmse << ',' << p.error.max_abs
          << ',' << p.error.mean_de2000 << ',' << (p.pareto ? 1 : 0) << '\n';
}

void write_sweep_json(const std::vector<SweepPoint>& points, const std::string& reference, const std::string& path) {
    nlohmann::json j;
    j["reference"] = reference;
    j["points"] = nlohmann::json::array();
    for (const SweepPoint& p : points)
        j["points"].push_back({{"settings", p.overrides}, {"seconds", p.seconds}, {"rmse", p.error.rmse},
                               {"max_abs", p.error.max_abs}, {"mean_de2000", p.error.mean_de2000},
                               {"pareto", p.pareto}});
    open_out(path) << j.dump(2) << '\n';
}

void write_sweep_svg(const std::vector<SweepPoint>& points, const std::string& title, const std::string& path) {
    constexpr double W = 760, H = 480, L = 80, R = 200, T = 50, B = 60;  // right margin: labels
    double t_max = 0, e_max = 0;
    for (const SweepPoint& p : points) { t_max = std::max(t_max, p.seconds); e_max = std::max(e_max, p.error.mean_de2000); }
    t_max = t_max > 0 ? t_max * 1.1 : 1.0;
    e_max = e_max > 0 ? e_max * 1.1 : 1.0;
    auto X = [&](double t) { return L + (W - L - R) * t / t_max; };
    auto Y = [&](double e) { return H - B - (H - T - B) * e / e_max; };

    std::ofstream f = open_out(path);
    f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << L << "\" y=\"28\" font-size=\"15\">" << xml_escape(title) << "</text>\n";
    // Axes with five ticks each.
    f << "<line x1=\"" << L << "\" y1=\"" << H - B << "\" x2=\"" << W - R << "\" y2=\"" << H - B << "\" stroke=\"black\"/>\n"
      << "<line x1=\"" << L << "\" y1=\"" << T << "\" x2=\"" << L << "\" y2=\"" << H - B << "\" stroke=\"black\"/>\n";
    for (int i = 0; i <= 5; ++i) {
        const double t = t_max * i / 5, e = e_max * i / 5;
        f << "<line x1=\"" << X(t) << "\" y1=\"" << H - B << "\" x2=\"" << X(t) << "\" y2=\"" << H - B + 5 << "\" stroke=\"black\"/>"
          << "<text x=\"" << X(t) << "\" y=\"" << H - B + 18 << "\" text-anchor=\"middle\">" << num(t) << "</text>\n"
          << "<line x1=\"" << L - 5 << "\" y1=\"" << Y(e) << "\" x2=\"" << L << "\" y2=\"" << Y(e) << "\" stroke=\"black\"/>"
          << "<text x=\"" << L - 8 << "\" y=\"" << Y(e) + 4 << "\" text-anchor=\"end\">" << num(e) << "</text>\n";
    }
    f << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">render time (s, median)</text>\n"
      << "<text transform=\"translate(22," << (T + H - B) / 2 << ") rotate(-90)\" text-anchor=\"middle\">mean ΔE2000 vs reference</text>\n";
    // The front, joined in order of time.
    std::vector<const SweepPoint*> front;
    for (const SweepPoint& p : points) if (p.pareto) front.push_back(&p);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->seconds < b->seconds; });
    if (front.size() > 1) {
        f << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" points=\"";
        for (const SweepPoint* p : front) f << X(p->seconds) << ',' << Y(p->error.mean_de2000) << ' ';
        f << "\"/>\n";
    }
    for (const SweepPoint& p : points) {
        const double x = X(p.seconds), y = Y(p.error.mean_de2000);
        f << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"" << (p.pareto ? "#d62728" : "#1f77b4") << "\"/>";
        if (p.pareto) f << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"7\" fill=\"none\" stroke=\"#d62728\"/>";
        f << "<text x=\"" << x + 9 << "\" y=\"" << y - 6 << "\">" << xml_escape(join(p.overrides, " ")) << "</text>\n";
    }
    f << "<text x=\"" << W - R + 10 << "\" y=\"" << T + 10 << "\" fill=\"#d62728\">● Pareto front</text>\n"
      << "<text x=\"" << W - R + 10 << "\" y=\"" << T + 26 << "\" fill=\"#1f77b4\">● dominated</text>\n</svg>\n";
}

}  // namespace voxray
