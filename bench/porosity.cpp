// bench/porosity: the cost of `voxray porosity` on synthetic CTs of a cast part (issue
// "Porosity and inclusions", performance): a u16 volume of N^3 voxels (default 256 and 512)
// holding a block of material (30000) in air (1000) over 80 % of each axis, with N/2 spherical
// pores of radius 1.5-8 voxels and N/16 inclusions (50000) of radius 2-5 voxels at random
// sub-voxel centres (fixed seed), a 2-voxel linear ramp across every boundary and Gaussian
// noise of 4 % of the contrast. Prints the configuration, then per size the seconds of each
// step (labels, sub-voxel volumes, surfaces and distances, the report with its render) and the
// peak resident MiB of the process after it (VmHWM: it includes the volume itself).
//   usage: porosity [--sizes 256,512] [--reconstruction catmull-rom|trilinear] [--subsamples S] [--repeat N] [--no-report]
// The analysis runs --repeat times (default 3) and the fastest run's seconds are printed, so a
// busy machine disturbs the figures less; cpu_s is the CPU time (all threads) of the first run.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "voxray/analysis/porosity/porosity.h"
#include "voxray/analysis/porosity/porosity_report.h"
#include "voxray/core/progress.h"

using namespace voxray;

namespace {

struct Ball {
    Vec3d c;
    double r;
};

// Written straight into the u16 voxels (no float copy, so the peak memory is the analysis's):
// the block's ramp first, then each ball over its own box only -- a pore lowers the value to its
// ramp, an inclusion raises it (they lie apart, and inside the block's plateau) -- then noise.
Volume make_part(int n, std::vector<Ball>& pores, std::vector<Ball>& inclusions) {
    GridGeometry g;
    g.dims = Vec3i(n);
    g.spacing = Vec3d(0.1);
    Volume v(g, VoxelType::u16);
    const double air = 1000, mat = 30000, inc = 50000, w = 2.0;
    const double lo = 0.1 * n, hi = 0.9 * n;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto ramp = [&](double s) { return std::clamp(0.5 + s / (2 * w), 0.0, 1.0); };
    uint16_t* d = v.data<uint16_t>();
    auto to_u16 = [](double x) { return uint16_t(std::clamp(std::lround(x), 0l, 65535l)); };
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double sd = std::min({i - lo, hi - i, j - lo, hi - j, k - lo, hi - k});
                d[v.index(i, j, k)] = to_u16(air + (mat - air) * ramp(sd));
            }
    auto place = [&](std::vector<Ball>& out, int count, double rmin, double rmax) {
        while (int(out.size()) < count) {
            Ball b{{lo + 12 + u(rng) * (hi - lo - 24), lo + 12 + u(rng) * (hi - lo - 24), lo + 12 + u(rng) * (hi - lo - 24)},
                   rmin + (rmax - rmin) * u(rng)};
            bool apart = true;
            for (const Ball& o : pores) apart = apart && glm::length(o.c - b.c) > o.r + b.r + 5;
            for (const Ball& o : inclusions) apart = apart && glm::length(o.c - b.c) > o.r + b.r + 5;
            if (apart) out.push_back(b);
        }
    };
    place(pores, n / 2, 1.5, 8.0);
    place(inclusions, n / 16, 2.0, 5.0);
    auto stamp = [&](const Ball& b, bool pore) {
        const int e = int(std::ceil(b.r + w + 1));
        for (int k = int(b.c.z) - e; k <= int(b.c.z) + e; ++k)
            for (int j = int(b.c.y) - e; j <= int(b.c.y) + e; ++j)
                for (int i = int(b.c.x) - e; i <= int(b.c.x) + e; ++i) {
                    const double dist = glm::length(Vec3d(i, j, k) - b.c) - b.r;
                    uint16_t& x = d[v.index(i, j, k)];
                    x = pore ? std::min(x, to_u16(air + (mat - air) * ramp(dist))) : std::max(x, to_u16(mat + (inc - mat) * ramp(-dist)));
                }
    };
    for (const Ball& b : pores) stamp(b, true);
    for (const Ball& b : inclusions) stamp(b, false);
    std::normal_distribution<double> noise(0.0, 0.04 * (mat - air));
    for (size_t x = 0; x < size_t(v.voxel_count()); ++x) d[x] = to_u16(d[x] + noise(rng));
    v.update_range();
    return v;
}

// CPU seconds of this process so far (user + system): what the work costs, whatever else the
// machine is running.
double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes = {256, 512};
    std::string recon = "catmull-rom";
    bool report = true;
    int subsamples = 8;
    int repeat = 3;  // the fastest of these runs is printed: the machine is shared
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--sizes" && i + 1 < argc) {
            sizes.clear();
            std::stringstream in(argv[++i]);
            for (std::string t; std::getline(in, t, ',');) sizes.push_back(std::stoi(t));
        } else if (s == "--reconstruction" && i + 1 < argc) {
            recon = argv[++i];
        } else if (s == "--subsamples" && i + 1 < argc) {
            subsamples = std::stoi(argv[++i]);
        } else if (s == "--repeat" && i + 1 < argc) {
            repeat = std::max(1, std::stoi(argv[++i]));
        } else if (s == "--no-report") {
            report = false;
        } else {
            std::fprintf(stderr, "usage: porosity [--sizes 256,512] [--reconstruction catmull-rom|trilinear] [--subsamples S] [--repeat N] [--no-report]\n");
            return 2;
        }
    }
    std::printf("porosity bench: u16 block (80 %% of each axis) in air, N/2 pores r 1.5-8 voxels, N/16 inclusions r 2-5, "
                "2-voxel ramps, noise 4 %% of the contrast; iso 15500, inclusion threshold 40000, reconstruction %s, "
                "%d^3 points per boundary cell, min 8 voxels; fastest of %d runs\n", recon.c_str(), subsamples, repeat);
    std::printf("(each size runs in its own process, so peak_MiB is that size's own high-water mark; vol_MiB is the volume itself)\n");
    std::fflush(stdout);
    std::printf("%6s %9s %9s %7s %9s %9s %9s %9s %9s %9s %9s %8s %7s\n", "N", "make_s", "labels_s", "vol_s", "surf_s", "total_s",
                "report_s", "pores", "incl", "porosity", "peak_MiB", "vol_MiB", "cpu_s");
    std::fflush(stdout);  // before fork: the children must not inherit the buffered header
    for (int n : sizes) {
        const pid_t child = fork();
        if (child < 0) return 1;
        if (child > 0) {
            int status = 0;
            waitpid(child, &status, 0);
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
            continue;
        }
        auto t0 = std::chrono::steady_clock::now();
        std::vector<Ball> pores, inclusions;
        const Volume v = make_part(n, pores, inclusions);
        const double make_s = since(t0);
        PorosityOptions o;
        o.iso = 15500;
        o.inclusion_threshold = 40000;
        o.subsamples = subsamples;
        o.reconstruction = recon == "trilinear" ? Reconstruction::trilinear : Reconstruction::catmull_rom;
        // One result alive at a time, so the peak is one run's.
        const double cpu0 = cpu_seconds();
        PorosityResult r = run_porosity(v, o);
        const double cpu_s = cpu_seconds() - cpu0;
        for (int k = 1; k < repeat; ++k) {
            const PorosityResult::Seconds first = r.seconds;
            r = PorosityResult{};
            r = run_porosity(v, o);
            if (first.total < r.seconds.total) r.seconds = first;
        }
        double report_s = 0;
        if (report) {
            t0 = std::chrono::steady_clock::now();
            PorosityReportInputs in;
            in.volume_path = "<bench " + std::to_string(n) + ">";
            in.options = o;
            const std::string dir = (std::filesystem::temp_directory_path() / ("voxray-porosity-bench-" + std::to_string(n))).string();
            write_porosity_report(r, v, in, dir);
            std::filesystem::remove_all(dir);
            report_s = since(t0);
        }
        std::printf("%6d %9.2f %9.2f %7.2f %9.2f %9.2f %9.2f %5zu/%-3zu %5zu/%-3zu %9.5f %9.0f %8.0f %7.2f\n", n, make_s, r.seconds.labels,
                    r.seconds.measures, r.seconds.surfaces, r.seconds.total, report_s, r.pores.size(), pores.size(),
                    r.inclusions.size(), inclusions.size(), r.porosity, peak_memory_mib(), double(v.size_bytes()) / (1 << 20), cpu_s);
        std::fflush(stdout);
        _exit(0);
    }
    return 0;
}
