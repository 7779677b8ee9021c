// Which wavelengths the spectral mode renders, and how each counts towards XYZ. A pass of the
// renderer carries three wavelengths in its three colour channels; this plans the passes.
//   bins  the visible range [lo, hi] cut into `wavelengths` equal bins, the same for every pixel
//         sample; each channel carries its bin's mean of every spectrum and weighs it by the
//         observer's integral over the bin (exact for spectra constant within a bin).
//   hero  per pixel sample, `wavelengths` wavelengths spaced (hi - lo) / wavelengths apart from
//         a hero wavelength that is stratified over the samples (Wilkie et al., "Hero
//         Wavelength Spectral Sampling", EGSR 2014); each is a point sample of the integral,
//         weighted by the observer there times the spacing. The hero position is shared by all
//         pixels of a sample index (one pass per sample and wavelength group), so the colour
//         noise is a frame-wide shimmer that averages out over samples rather than per-pixel
//         grain. Unbiased in the limit; with few samples bins are the better choice.
// Either way the renderer white-balances the result so that unit white light (D65) on a white
// reflector lands exactly on D65's XYZ (spectral_render.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

enum class WavelengthSampling { bins, hero };
const char* wavelength_sampling_name(WavelengthSampling m);
bool parse_wavelength_sampling(const std::string& name, WavelengthSampling& out);
const std::vector<std::string>& wavelength_sampling_names();

struct SpectralSamplingDesc {
    WavelengthSampling method = WavelengthSampling::bins;
    int wavelengths = 18;      // bins, or wavelengths per pixel sample (hero)
    double lo_nm = 380.0, hi_nm = 780.0;
    // Whether the scene named them: the path tracer defaults to hero paths of three wavelengths.
    bool method_given = false, wavelengths_given = false;
};

// One channel of a pass: the wavelength interval it stands for (bins: the bin; hero: nm0 ==
// nm1, a point) and what one unit of radiance there adds to the pixel's XYZ (relative to D65,
// whose Y is 1). Unused channels have zero weight.
struct SpectralChannel {
    double nm0 = 0.0, nm1 = 0.0;
    Vec3d xyz_weight{0.0};
};

struct SpectralPass {
    std::array<SpectralChannel, 3> channels;
    int sample_begin = 0, sample_end = 1;  // the pixel samples this pass renders
    double share = 1.0;                    // its samples' share of the pixel: (end - begin) / spp
};

// The passes of one frame: bins -> ceil(n / 3) passes over all samples; hero -> spp x
// ceil(n / 3) passes of one sample each. `seed` places the hero wavelengths (film.seed).
std::vector<SpectralPass> plan_spectral_passes(const SpectralSamplingDesc& desc, int spp, uint64_t seed);

// The path tracer's hero passes (render.mode = "path", sampling = "hero"; Wilkie et al. 2014):
// a path carries three wavelengths, its colour channels -- the hero h in channel 0 and two
// companions h + (hi - lo) / 3 and h + 2 (hi - lo) / 3, wrapped into [lo, hi) -- each weighted
// by the observer there times a third of the range. One pass per pixel sample s, its hero the
// base-2 radical inverse of s shifted by one frame-wide random number (mod the range): any
// first 2^j samples put one hero in each 2^j-th of the range. With rotated_sets (a scene whose
// rough dispersive glass makes the MIS over the heroes matter, integrator/path/spectral_mis.h),
// samples 3k, 3k + 1, 3k + 2 share one set of wavelengths instead, each member the hero once,
// the set's offset the radical inverse of k in a third of the range: that MIS is then unbiased
// for the frame's own wavelengths, not only on average over frames, at the price of a third as
// many distinct wavelengths. Either way sample s's wavelengths do not depend on film.spp.
std::vector<SpectralPass> plan_hero_path_passes(const SpectralSamplingDesc& desc, int spp, uint64_t seed,
                                                bool rotated_sets = false);
// Sample s's pass of that plan alone (share 1): what the progressive renderer takes one
// sample at a time, to any sample count (integrator/progressive/spectral_passes.h).
SpectralPass hero_path_pass(const SpectralSamplingDesc& desc, int sample, uint64_t seed, bool rotated_sets = false);
constexpr int kPathWavelengths = 3;

}  // namespace voxray
