// What the scene's [render] table chooses: the ray-processing stage (seed 003 §4.5-4.9) and
// depth cueing (§4.6). docs/scene-format.md (## [render]) documents every key.
#pragma once

#include <optional>
#include <string>

#include <toml++/toml.h>

#include "voxray/core/error.h"
#include "voxray/integrator/relevance.h"

namespace voxray {

// The ray-processing modes, one file each in src/integrator/.
// `path` is the volumetric path tracer (src/integrator/path/), the others ray cast.
enum class RayMode { dvr, mip, minip, sum, average, isosurface, absorption, adaptive_dvr, adaptive_additive, two_level, path };

// How the projection modes (mip, minip, average) turn their value into a colour: a grey ramp
// over `window`, or the volume's classification of the value.
enum class ProjectionColour { window, classified };

// Sum projection: the integral of f along the ray (value x mm), optionally divided by the path
// length through the volume or by the longest possible path (the grid's diagonal).
enum class SumNormalisation { none, length, max };

// Isosurface root refinement between the two samples that bracket the crossing (Hadwiger et al.).
enum class Refinement { none, bisection, secant };

// Two-level rendering (seed 001 §III): how the per-object representatives along a ray are
// combined -- DVR compositing front to back, or the largest of them ("MIP of MIP").
enum class TwoLevelGlobal { dvr, mip };

enum class DepthCueMode { none, exponential, linear };

struct DepthCueDesc {
    DepthCueMode mode = DepthCueMode::none;
    float density = 0.01f;  // exponential: per mm beyond `start`
    float start = 0.f;      // mm from the camera where the fog begins
    float end = 1000.f;     // linear: mm where only the background is left
};

// How the path tracer gathers light at a scattering event: both strategies combined by
// multiple importance sampling (the default), or one alone -- light sampling (next-event
// estimation) only, or BSDF/phase sampling only (lights found by hitting them; delta lights
// then contribute nothing). All three converge to the same image; the tests compare them.
enum class LightStrategy { mis, light, bsdf };

// [render.path]: the path tracer's settings (docs/path-tracing.md).
struct PathDesc {
    LightStrategy strategy = LightStrategy::mis;
    int max_depth = 16;   // scattering events (volume or surface) per path; light is gathered at each
    int rr_depth = 3;     // Russian roulette from this many events on (unbiased: survivors are reweighted)
    // Stochastic pass-throughs of surfaces with opacity < 1 that a path may make without
    // counting them as events (Cycles' transparent bounces).
    int max_transparent = 32;
};

struct RenderDesc {
    RayMode mode = RayMode::dvr;
    SourceLoc mode_loc;  // where the scene chose it (for messages about what the mode cannot do)
    float aov_threshold = 0.5f;  // depth/normal AOVs are taken where opacity first reaches this
    ProjectionColour colour = ProjectionColour::window;
    // Grey ramp [lo, hi] -> [0, 1]; absent: the volume's value range (for sum with
    // normalisation "none": that range times the grid diagonal in mm).
    std::optional<float> window_lo, window_hi;
    SumNormalisation normalisation = SumNormalisation::length;
    float iso = 0.f;
    bool iso_set = false;  // absent: the middle of the volume's value range
    Refinement refinement = Refinement::secant;
    int refine_steps = 4;
    DepthCueDesc depth_cue;
    // Surfaces shadow the volume and each other, and the volume attenuates light to surfaces
    // (scenes with surfaces only; directional and point lights).
    bool shadows = true;
    // absorption: the material colour is the transmittance of a layer this thick (mm).
    float absorption_length = 1.f;
    // adaptive_dvr, adaptive_additive: the relevance function and its map (seed 000).
    RelevanceDesc relevance;
    // two_level: [render.two_level] global = "dvr" | "mip".
    TwoLevelGlobal two_level_global = TwoLevelGlobal::dvr;
    PathDesc path;
};

// [render] -> RenderDesc; errors cite file:line:col (src/integrator/parse_render.cpp).
RenderDesc parse_render_desc(const toml::table& table, const std::string& file);

}  // namespace voxray
