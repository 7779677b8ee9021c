#include "voxray/colour/spectral_sampling.h"

#include <cmath>

#include "voxray/colour/spectrum.h"
#include "voxray/core/error.h"
#include "voxray/core/rng.h"

namespace voxray {

const char* wavelength_sampling_name(WavelengthSampling m) { return m == WavelengthSampling::hero ? "hero" : "bins"; }

const std::vector<std::string>& wavelength_sampling_names() {
    static const std::vector<std::string> names = {"bins", "hero"};
    return names;
}

bool parse_wavelength_sampling(const std::string& name, WavelengthSampling& out) {
    if (name == "bins") return out = WavelengthSampling::bins, true;
    if (name == "hero") return out = WavelengthSampling::hero, true;
    return false;
}

namespace {

// The observer integrated over [a, b] (relative to D65's luminance). The CMFs are linear
// between their 5 nm table values, so a 0.05 nm midpoint sum is exact to ~1e-7.
Vec3d observer_integral(double a, double b) {
    const int n = std::max(1, int(std::ceil((b - a) / 0.05)));
    const double h = (b - a) / n;
    Vec3d sum(0.0);
    for (int i = 0; i < n; ++i) sum += cie_1931_xyz_bar(a + (i + 0.5) * h);
    return sum * h / d65_luminance_integral();
}

}  // namespace

std::vector<SpectralPass> plan_spectral_passes(const SpectralSamplingDesc& d, int spp, uint64_t seed) {
    if (d.wavelengths < 1) throw Error("spectral sampling needs at least one wavelength");
    if (!(d.hi_nm > d.lo_nm)) throw Error("spectral range must have hi > lo");
    const int n = d.wavelengths;
    const double range = d.hi_nm - d.lo_nm, spacing = range / n;
    std::vector<SpectralPass> passes;
    auto add_group = [&](auto&& channel_of, int sample_begin, int sample_end) {
        for (int first = 0; first < n; first += 3) {
            SpectralPass p;
            p.sample_begin = sample_begin;
            p.sample_end = sample_end;
            p.share = double(sample_end - sample_begin) / double(spp);
            for (int c = 0; c < 3 && first + c < n; ++c) p.channels[size_t(c)] = channel_of(first + c);
            passes.push_back(p);
        }
    };
    if (d.method == WavelengthSampling::bins) {
        add_group(
            [&](int i) {
                const double a = d.lo_nm + i * spacing, b = a + spacing;
                return SpectralChannel{a, b, observer_integral(a, b)};
            },
            0, spp);
        return passes;
    }
    // Hero: sample s puts its hero wavelength in stratum s of the first spacing, jittered by one
    // frame-wide random number; the others follow at multiples of the spacing.
    Rng rng(seed, 0x5bec7a1ull, 0);
    const double jitter = rng.uniform();
    for (int s = 0; s < spp; ++s) {
        const double hero = d.lo_nm + spacing * ((double(s) + jitter) / double(spp));
        add_group(
            [&](int i) {
                const double nm = hero + i * spacing;
                return SpectralChannel{nm, nm, cie_1931_xyz_bar(nm) * spacing / d65_luminance_integral()};
            },
            s, s + 1);
    }
    return passes;
}

HeroWavelengths hero_path_wavelengths(const SpectralSamplingDesc& d, int s, uint64_t seed, bool rotated_sets) {
    if (!(d.hi_nm > d.lo_nm)) throw Error("spectral range must have hi > lo");
    const double range = d.hi_nm - d.lo_nm, spacing = range / kPathWavelengths;
    // Blocks of kHeroBlock samples alternate between two sequences, each its own jitter; m is
    // the sample's index within its sequence.
    const int block = s / kHeroBlock, half = block & 1;
    const int m = (block >> 1) * kHeroBlock + s % kHeroBlock;
    Rng rng(seed, 0x5bec7a1ull, 1);
    double jitter[2];
    jitter[0] = rng.uniform();
    jitter[1] = rng.uniform();
    // The set's offset in the spacing: the radical inverse of m (each sample its own set), or
    // of m / 4 (rotated sets: four samples share one, each member the hero once).
    const int k = rotated_sets ? m / kPathWavelengths : m;
    double inverse = 0.0, digit = 0.5;  // base-2 radical inverse of k
    for (uint32_t i = uint32_t(k); i; i >>= 1, digit *= 0.5)
        if (i & 1u) inverse += digit;
    const double offset = std::fmod(inverse + jitter[half], 1.0) * spacing;
    const double hero = offset + (s % kPathWavelengths) * spacing;
    HeroWavelengths w;
    w.sample = s;
    for (int c = 0; c < kPathWavelengths; ++c) {
        const double nm = d.lo_nm + std::fmod(hero + c * spacing, range);
        w.channels[size_t(c)] = SpectralChannel{nm, nm, cie_1931_xyz_bar(nm) * spacing / d65_luminance_integral()};
    }
    return w;
}

std::vector<HeroWavelengths> plan_hero_path_passes(const SpectralSamplingDesc& d, int spp, uint64_t seed, bool rotated_sets) {
    std::vector<HeroWavelengths> plan;
    for (int s = 0; s < spp; ++s) {
        plan.push_back(hero_path_wavelengths(d, s, seed, rotated_sets));
        plan.back().share = 1.0 / double(spp);
    }
    return plan;
}

}  // namespace voxray
