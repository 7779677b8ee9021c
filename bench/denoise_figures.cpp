// bench/denoise_figures: the figures of docs/denoising.md from the renders that
// scripts/make-denoise-figures.sh makes. Reads RUNS.csv (scene,kind,spp,seconds,exr; kind is
// "reference", "raw" or "denoised"), computes each image's RMSE against its scene's reference
// (scene-linear RGB over all pixels and channels, also relative to the reference's mean), prints
// a Markdown table and the reference's own noise (the square root of its variance AOV's mean),
// and writes the chart: relative RMSE against samples per pixel, log-log, one series per scene
// and kind, each point labelled with its time (report::svg_scatter) -- a denoised point below
// the next raw point to its right (4x the samples) is a denoised N spp that beats raw 4N.
//   denoise_figures RUNS.csv CHART.svg
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "voxray/core/error.h"
#include "voxray/report/svg_charts.h"

using namespace voxray;

namespace {

struct Run {
    std::string scene, kind, exr;
    int spp = 0;
    double seconds = 0, rmse = 0, relative = 0;
};

// Three channels of an EXR, by name (R, G, B unless said).
std::vector<float> read_rgb(const std::string& path, int& w, int& h, const char* names[3] = nullptr) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    w = spec.width, h = spec.height;
    std::vector<float> all(size_t(w) * size_t(h) * size_t(spec.nchannels)), rgb(size_t(w) * size_t(h) * 3);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) throw Error(path + ": " + in->geterror());
    static const char* rgb_names[3] = {"R", "G", "B"};
    if (!names) names = rgb_names;
    const int idx[3] = {spec.channelindex(names[0]), spec.channelindex(names[1]), spec.channelindex(names[2])};
    for (int c : idx)
        if (c < 0) throw Error(path + ": no " + names[0] + ", " + names[1] + ", " + names[2] + " channels");
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + size_t(c)] = all[i * size_t(spec.nchannels) + size_t(idx[c])];
    return rgb;
}

std::vector<Run> read_runs(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw Error("cannot read " + path);
    std::vector<Run> runs;
    std::string line;
    std::getline(f, line);  // header
    while (std::getline(f, line)) {
        if (line.empty()) continue;
        std::stringstream s(line);
        Run r;
        std::string spp, seconds;
        std::getline(s, r.scene, ','), std::getline(s, r.kind, ','), std::getline(s, spp, ','), std::getline(s, seconds, ',');
        std::getline(s, r.exr);
        r.spp = std::stoi(spp);
        r.seconds = std::stod(seconds);
        runs.push_back(r);
    }
    return runs;
}

}  // namespace

int main(int argc, char** argv) try {
    if (argc != 3) {
        std::fprintf(stderr, "usage: denoise_figures RUNS.csv CHART.svg\n");
        return 2;
    }
    std::vector<Run> runs = read_runs(argv[1]);
    std::map<std::string, std::vector<float>> reference;
    std::map<std::string, double> reference_mean;
    for (const Run& r : runs)
        if (r.kind == "reference") {
            int w, h;
            reference[r.scene] = read_rgb(r.exr, w, h);
            double m = 0;
            for (float v : reference[r.scene]) m += v;
            reference_mean[r.scene] = m / double(reference[r.scene].size());
            const char* var_names[3] = {"variance.R", "variance.G", "variance.B"};
            const std::vector<float> var = read_rgb(r.exr, w, h, var_names);
            double v = 0;
            for (float x : var) v += x;
            std::printf("%s reference (%d spp): mean %.5f, its own noise sqrt(mean variance) %.5f (%.4f relative)\n\n",
                        r.scene.c_str(), r.spp, reference_mean[r.scene], std::sqrt(v / double(var.size())),
                        std::sqrt(v / double(var.size())) / reference_mean[r.scene]);
        }
    std::printf("| scene | spp | raw RMSE | raw rel. | raw s | denoised RMSE | denoised rel. | denoised s |\n"
                "|---|---|---|---|---|---|---|---|\n");
    std::map<std::string, report::ScatterSeries> series;
    std::map<std::pair<std::string, int>, std::map<std::string, Run>> table;
    for (Run& r : runs) {
        if (r.kind == "reference") continue;
        if (!reference.count(r.scene)) throw Error("no reference for scene " + r.scene);
        int w, h;
        const std::vector<float> img = read_rgb(r.exr, w, h), &ref = reference[r.scene];
        if (img.size() != ref.size()) throw Error(r.exr + ": not the reference's size");
        double s = 0;
        for (size_t i = 0; i < img.size(); ++i) s += double(img[i] - ref[i]) * double(img[i] - ref[i]);
        r.rmse = std::sqrt(s / double(img.size()));
        r.relative = r.rmse / reference_mean[r.scene];
        table[{r.scene, r.spp}][r.kind] = r;
        report::ScatterSeries& ser = series[r.scene + " " + r.kind];
        ser.name = r.scene + ", " + r.kind;
        ser.joined = true;
        char label[32];
        std::snprintf(label, sizeof label, "%.1f s", r.seconds);
        ser.points.push_back({double(r.spp), r.relative, label});
    }
    for (const auto& [key, kinds] : table) {
        const auto raw = kinds.find("raw"), dn = kinds.find("denoised");
        if (raw == kinds.end() || dn == kinds.end()) continue;
        std::printf("| %s | %d | %.5f | %.4f | %.2f | %.5f | %.4f | %.2f |\n", key.first.c_str(), key.second, raw->second.rmse,
                    raw->second.relative, raw->second.seconds, dn->second.rmse, dn->second.relative, dn->second.seconds);
    }
    report::ScatterChart chart;
    chart.title = "Path-traced RMSE against a converged reference: raw and denoised";
    chart.x = {"samples per pixel (labels: render + denoise time, s)", report::AxisScale::log};
    chart.y = {"RMSE / mean of the reference", report::AxisScale::log};
    const char* colours[] = {"#1f77b4", "#aec7e8", "#d62728", "#ff9896", "#2ca02c", "#98df8a"};
    int k = 0;
    for (auto& [name, s] : series) {
        s.colour = colours[k++ % 6];
        chart.series.push_back(s);
    }
    std::ofstream(argv[2]) << report::svg_scatter(chart);
    std::fprintf(stderr, "denoise_figures: wrote %s\n", argv[2]);
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "denoise_figures: %s\n", e.what());
    return 1;
}
