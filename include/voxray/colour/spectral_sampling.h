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
    // Whether the scene named them: the path tracer defaults to hero paths of four wavelengths.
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

// The path tracer's hero wavelengths (render.mode = "path", sampling = "hero"; Wilkie et al.
// 2014): a path carries four wavelengths, its colour lanes -- the hero h in lane 0 and three
// companions h + k (hi - lo) / 4, k = 1..3, wrapped into [lo, hi) -- each weighted by the
// observer there times a quarter of the range. So every path's four wavelengths are already
// one per quarter of the range; what varies from sample to sample is the set's offset within
// a quarter, and which member is the hero (sample s: member s mod 4, so the hero visits every
// quarter in turn).
//
// Offsets: samples come in blocks of kHeroBlock (the progressive renderer's pass, whose
// alternate passes are the error estimate's two halves, integrator/progressive.h HalfBuffers).
// Even and odd blocks take two sequences of offsets, each the base-2 radical inverse of the
// sample's index within it shifted by its own frame-wide random number: each half is
// stratified (any first 2^j samples of it put one offset in each 2^j-th of the quarter) and the
// two are independent, as the estimate assumes. (One sequence split into the blocks would give
// the two halves different parts of the quarter, and the estimate would never fall.)
//
// With rotated_sets (a scene whose rough dispersive glass makes the MIS over the heroes
// matter, integrator/path/spectral_mis.h), the four samples of a block share one set, each
// member the hero once: that MIS is then unbiased for the frame's own wavelengths, not only on
// average over frames, at the price of a quarter as many distinct sets. Either way sample s's
// wavelengths do not depend on film.spp.
constexpr int kPathWavelengths = 4;
constexpr int kHeroBlock = 4;  // == RenderBudget::pass_spp's default (integrator/render.h)
struct HeroWavelengths {
    std::array<SpectralChannel, kPathWavelengths> channels;  // [0] the hero
    int sample = 0;
    double share = 1.0;  // in a plan of n samples, 1 / n
    // The first three lanes as one pass's channels, and the fourth in every channel: what
    // SpectralPalette::at evaluates the scene's colours at.
    std::array<SpectralChannel, 3> first_three() const { return {channels[0], channels[1], channels[2]}; }
    std::array<SpectralChannel, 3> fourth() const { return {channels[3], channels[3], channels[3]}; }
};
// Sample s's wavelengths (integrator/progressive/spectral_passes.h takes one at a time, to any
// sample count); `seed` places the heroes (film.seed).
HeroWavelengths hero_path_wavelengths(const SpectralSamplingDesc& desc, int sample, uint64_t seed, bool rotated_sets = false);
// Samples 0 .. spp - 1, each of share 1 / spp.
std::vector<HeroWavelengths> plan_hero_path_passes(const SpectralSamplingDesc& desc, int spp, uint64_t seed,
                                                   bool rotated_sets = false);

}  // namespace voxray
