// Sweep results on disk: CSV for spreadsheets, JSON for scripts, and an SVG chart of time
// against error with the Pareto front marked (report/svg_charts.h's scatter chart).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "voxray/analysis/sweep.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/report/svg_charts.h"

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
    report::ScatterChart chart;
    chart.title = title;
    chart.x.label = "render time (s, median of the runs)";
    chart.y.label = "mean ΔE2000 against the reference";
    report::ScatterSeries front, dominated;
    front.name = "Pareto front";
    front.colour = "#d62728";
    front.joined = front.ringed = true;
    dominated.name = "dominated";
    dominated.colour = "#1f77b4";
    // Labels of values alone when every point varies the same keys (the keys go in the title):
    // short labels fit beside more points.
    const auto keys_of = [](const SweepPoint& p) {
        std::vector<std::string> k;
        for (const std::string& o : p.overrides) k.push_back(o.substr(0, o.find('=')));
        return k;
    };
    const std::vector<std::string> keys = points.empty() ? std::vector<std::string>{} : keys_of(points.front());
    bool same_keys = !keys.empty();
    for (const SweepPoint& p : points) same_keys = same_keys && keys_of(p) == keys;
    if (same_keys) chart.title += "  (points: " + join(keys, ", ") + ")";
    for (const SweepPoint& p : points) {
        std::vector<std::string> values;
        for (const std::string& o : p.overrides) values.push_back(o.substr(o.find('=') + 1));
        (p.pareto ? front : dominated).points.push_back({p.seconds, p.error.mean_de2000, same_keys ? join(values, ", ") : join(p.overrides, " ")});
    }
    chart.series = {front, dominated};
    write_text_atomically(path, report::svg_scatter(chart) + "\n");
}

}  // namespace voxray
