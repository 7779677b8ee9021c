// Spectral distributions and what the renderer needs to turn them into colour: the CIE 1931
// observer, the CIE illuminants, Planck's law, and tristimulus integrals with the normalisations
// the renderer uses. The data are the CIE's tables (cie_tables.h).
#pragma once

#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

// A spectral distribution sampled every 1 nm from 360 to 830 nm (the CIE observer's range),
// linear between samples, zero outside. 1 nm is fine enough that linear interpolation of the
// 5 nm CIE tables is kept exactly (their knots fall on samples), and the tristimulus sums below
// are then plain dot products.
class Spectrum {
public:
    static constexpr int kFirstNm = 360, kLastNm = 830, kCount = kLastNm - kFirstNm + 1;

    Spectrum() = default;  // zero
    explicit Spectrum(double constant);

    // Tabulated (nm, value) pairs, strictly increasing nm: linear interpolation between them,
    // the end values held constant outside them (within 360..830). Throws voxray::Error on
    // fewer than 1 pair, unsorted/duplicate nm, non-finite values.
    static Spectrum from_table(std::span<const std::pair<double, double>> nm_value);

    // Linear interpolation between the samples; 0 outside [360, 830] (and for NaN).
    double operator()(double nm) const;
    // The exact mean of the piecewise-linear function over [nm0, nm1] (the zero outside
    // [360, 830] included); the order of the ends does not matter; nm0 == nm1 gives the value there.
    double average(double nm0, double nm1) const;

    const std::array<double, kCount>& samples() const { return m_samples; }
    double max_value() const;

    Spectrum& operator*=(double s);
    Spectrum& operator*=(const Spectrum& s);

private:
    std::array<double, kCount> m_samples{};
};

Spectrum operator*(Spectrum a, double s);
Spectrum operator*(double s, Spectrum a);
Spectrum operator*(Spectrum a, const Spectrum& b);

enum class CieIlluminant { D50, D65, A, F2 };

// "D50", "D65", "A", "F2" (exact spelling); false, leaving `out` alone, for anything else.
bool parse_cie_illuminant(const std::string& name, CieIlluminant& out);
const std::vector<std::string>& cie_illuminant_names();

// The CIE table, relative (100 at 560 nm), linear between its knots. D50 and F2 are tabulated only
// over 380..780 nm; their end values are held out to 360 and 830 (the observer is below 1e-4 of its
// peak there). F2, which CIE 15 prints unnormalised, is scaled to 100 at 560 nm like the others.
Spectrum cie_illuminant(CieIlluminant which);

// Planck's law: spectral radiance per nm (any scale: the largest sample is 1) of a black body at
// `kelvin`, with the second radiation constant c2 = hc/k = 1.438776877e-2 m K from the exact SI
// (2019) h, c and k. Throws voxray::Error for kelvin <= 0 or non-finite. (CIE illuminant A is this
// at 2856 K on today's temperature scale; its defining formula, with c2 = 1.435e-2 at 2848 K, is
// the same curve to within 1e-4.)
Spectrum blackbody(double kelvin);

// The CIE 1931 2-degree colour-matching functions (x bar, y bar, z bar), linear between the 5 nm
// table values, 0 outside [360, 830].
Vec3d cie_1931_xyz_bar(double nm);

// Tristimulus values: sums over the 471 samples 360..830 nm at 1 nm (times 1 nm).
Vec3d spectrum_to_xyz(const Spectrum& s);  // sum of s cmf, unnormalised

// Normalisation used by the renderer: XYZ of a spectrum divided by the sum of D65 y bar, so that
// the D65 table itself has Y = 1 ("relative to D65").
double d65_luminance_integral();  // sum of D65 y bar (about 10567 for the table's scale)
Vec3d emission_to_xyz(const Spectrum& s);  // spectrum_to_xyz(s) / d65_luminance_integral()
// Sum of r E cmf / sum of E y bar, so a perfect white (r = 1) has Y = 1 and the illuminant's xy.
Vec3d reflectance_to_xyz(const Spectrum& r, const Spectrum& illuminant);
// `emitter` scaled so that emission_to_xyz(result).y == 1; throws voxray::Error when its
// luminance is not positive and finite.
Spectrum normalised_to_unit_luminance(const Spectrum& emitter);

}  // namespace voxray
