// Speed against accuracy over any set of stage choices (DESIGN.md "Analysis: sweep"): every
// combination of --vary values is rendered as `--set` overrides of one scene, timed (median of
// repeats), and compared with a reference image; results go to CSV, JSON and a Pareto chart.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "voxray/colour/cie_lab_luv.h"
#include "voxray/core/math.h"
#include "voxray/film/film.h"

namespace voxray {

class Ranks;  // distributed/ranks.h

// One varied key: "volume.step=0.25,0.5,1" -> {key "volume.step", values {...}}.
struct SweepAxis {
    std::string key;
    std::vector<std::string> values;
};
SweepAxis parse_sweep_axis(const std::string& spec);  // throws Error on a malformed spec

// All combinations, the first axis varying slowest; each is a list of "key=value" overrides.
std::vector<std::vector<std::string>> sweep_combinations(const std::vector<SweepAxis>& axes);

// --- error metrics ---------------------------------------------------------------------------

// Scene-linear Rec.709/sRGB (D65) -> CIE L*a*b* (D65 white); the CIEDE2000 difference of two is
// delta_e_2000 (colour/cie_lab_luv.h).
Lab lab_from_linear_srgb(const Vec3d& rgb);

struct ImageError {
    double rmse = 0;           // scene-linear RGB, over all pixels and channels
    double max_abs = 0;        // scene-linear RGB
    // Display-referred: the light an sRGB display emits for the image, i.e. the linear value
    // clamped to [0, 1] (encode then decode by the sRGB curve is the identity on [0, 1]), in Lab.
    double mean_de2000 = 0;
};
// Both films the same size; colour is compared as stored (composited over the background
// unless the scene keeps alpha).
ImageError compare_images(const Film& test, const Film& reference);

// --- results ---------------------------------------------------------------------------------

struct SweepPoint {
    std::vector<std::string> overrides;
    double seconds = 0;  // median render time
    ImageError error;
    bool pareto = false;
};

// Points not dominated in (time, error): no other point is at least as fast and at least as
// accurate and strictly better in one. Ties (equal time and error) are all on the front.
std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error);

void write_sweep_csv(const std::vector<SweepPoint>& points, const std::string& path);
void write_sweep_json(const std::vector<SweepPoint>& points, const std::string& reference, const std::string& path);
// Time (x) against mean ΔE2000 (y), Pareto front joined and ringed, each point labelled.
void write_sweep_svg(const std::vector<SweepPoint>& points, const std::string& title, const std::string& path);

// --- running ---------------------------------------------------------------------------------

struct SweepOptions {
    std::string scene;                      // scene file
    std::vector<std::string> base_overrides;  // --set applied to every render
    std::vector<SweepAxis> axes;
    std::string reference_exr;              // empty: render one (reference_overrides)
    int reference_spp = 4;
    int repeats = 3;
    int threads = 0;  // each render's (0: all cores)
    uint64_t memory_cap_bytes = uint64_t(16) << 30;  // refuse volumes larger than this
    bool quiet = false;
    // The ranks of an MPI job sharing the sweep (distributed/ranks.h; every rank calls
    // run_sweep with the same options). With at least as many combinations as ranks, rank 0
    // hands the combinations out one at a time and each is rendered and timed by one rank;
    // with fewer, each combination's frames are shared by tiles over all ranks. The reference
    // is always shared by tiles. Rank 0 ends with every point; the points are the ones one
    // process makes but for the seconds, which are the rendering rank's. Null: this process alone.
    const Ranks* ranks = nullptr;
};

// The self-made reference's film.seed, unlike any scene's default (1).
inline constexpr uint64_t kSweepReferenceSeed = 1000003;

// The overrides of the self-made reference: the smallest numeric value of each varied key whose
// name ends in "step", divided by 4, film.spp = reference_spp and film.seed =
// kSweepReferenceSeed (independent of the renders' samples); other varied keys keep the scene's
// own value.
std::vector<std::string> sweep_reference_overrides(const SweepOptions& options);

struct SweepRun {
    std::vector<SweepPoint> points;  // on the other ranks of an MPI job: none
    std::string reference;  // what the reference was: a file, or its overrides
};
SweepRun run_sweep(const SweepOptions& options);

// Reads a scene-linear EXR (R, G, B, A) into a film's rgba.
Film read_exr_film(const std::string& path);

}  // namespace voxray
