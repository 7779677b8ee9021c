// What a sweep renders: the varied keys, their combinations, the reference's settings, and
// which results are worth having (the Pareto front).
#include <algorithm>
#include <cstdlib>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"

namespace voxray {

SweepAxis parse_sweep_axis(const std::string& spec) {
    const size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
        throw Error("--vary " + spec + ": expected KEY=v1,v2,... (e.g. volume.step=0.25,0.5)");
    SweepAxis axis;
    axis.key = spec.substr(0, eq);
    // Commas split values, except inside [...] so array values such as [0, 1] stay whole.
    std::string cur;
    int depth = 0;
    for (char c : spec.substr(eq + 1)) {
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (c == ',' && depth == 0) { axis.values.push_back(cur); cur.clear(); continue; }
        cur += c;
    }
    axis.values.push_back(cur);
    for (const std::string& v : axis.values)
        if (v.empty()) throw Error("--vary " + spec + ": empty value");
    return axis;
}

std::vector<std::vector<std::string>> sweep_combinations(const std::vector<SweepAxis>& axes) {
    std::vector<std::vector<std::string>> out{{}};
    for (const SweepAxis& axis : axes) {
        std::vector<std::vector<std::string>> next;
        for (const auto& prefix : out)
            for (const std::string& v : axis.values) {
                auto combo = prefix;
                combo.push_back(axis.key + "=" + v);
                next.push_back(std::move(combo));
            }
        out = std::move(next);
    }
    if (axes.empty()) return {};
    return out;
}

std::vector<std::string> sweep_reference_overrides(const SweepOptions& options) {
    std::vector<std::string> out;
    for (const SweepAxis& axis : options.axes) {
        const std::string& k = axis.key;
        if (k.size() < 4 || k.compare(k.size() - 4, 4, "step") != 0) continue;
        double finest = 0.0;
        bool any = false;
        for (const std::string& v : axis.values) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end != '\0' || !(x > 0.0)) continue;
            finest = any ? std::min(finest, x) : x;
            any = true;
        }
        if (any) out.push_back(k + "=" + std::to_string(finest / 4.0));
    }
    out.push_back("film.spp=" + std::to_string(options.reference_spp));
    // Its own seed: sample N of a pixel is the same in any render of one seed, so a reference
    // drawn with the renders' seed would share their first samples and understate their error
    // (a render at the reference's spp would match it exactly).
    out.push_back("film.seed=" + std::to_string(kSweepReferenceSeed));
    return out;
}

std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error) {
    const size_t n = time.size();
    std::vector<bool> front(n, true);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n && front[i]; ++j) {
            if (i == j) continue;
            const bool no_worse = time[j] <= time[i] && error[j] <= error[i];
            const bool better = time[j] < time[i] || error[j] < error[i];
            if (no_worse && better) front[i] = false;
        }
    return front;
}

}  // namespace voxray
