// RGB -> smooth spectrum ("spectral uplifting"), so that RGB scene colours can be rendered
// spectrally: Jakob & Hanika, "A Low-Dimensional Function Space for Efficient Spectral
// Upsampling", Computer Graphics Forum 38(2), 2019 (Eurographics). A reflectance is
//     r(λ) = S(c0 x² + c1 x + c2),  S(z) = 1/2 + z / (2 sqrt(1 + z²)),  x = (λ - 360) / (830 - 360),
// a sigmoid of a quadratic: smooth, with at most one peak or trough, and within (0, 1) for any
// coefficients, so a fitted reflectance always conserves energy.
//
// What "reproduces rgb" means here is exactly what the renderer computes: the spectrum sampled at
// 1 nm, seen under the D65 table through the CIE 1931 observer (reflectance_to_xyz with
// cie_illuminant(D65)), then xyz_to_rgb(ColourSpace::linear_rec709). The fit targets that chain.
//
// Greys and white. Rec.709's matrices take D65 as the rounded xy (0.3127, 0.3290); the D65 table
// seen through the observer has xy (0.31272, 0.32903). A constant reflectance g therefore comes
// back not as (g, g, g) but as g * w, w = xyz_to_rgb(709) * reflectance_to_xyz(1, D65)
// = (1.00024, 0.99997, 0.99960) (measured; rgb_uplift_test.cpp prints it). Nothing here hides
// that: uplift_reflectance returns a grey as the exact constant g (what a grey surface physically
// is, and what keeps a spectral white exactly the illuminant), so a grey's round trip is exactly
// g * w, off by at most 4.0e-4 at white. Every other colour is fitted to hit rgb itself, and does
// to 1e-6 (in practice 1e-11), except within about 1/64 of white with a component at 1: a
// reflectance cannot exceed the perfect reflector, whose blue is 0.99960, so there the fit misses
// by at most that excess over w (at most 4.0e-4; measured 3.6e-4). A renderer wanting white to
// come out as exactly (1, 1, 1) would white-balance its XYZ -> RGB by 1 / w; this fit does not.
#pragma once

#include "voxray/colour/spectrum.h"
#include "voxray/core/math.h"

namespace voxray {

struct SigmoidPolynomial {
    double c0 = 0, c1 = 0, c2 = 0;  // all zero: the constant 0.5

    // The formula at any nm (it does not stop at 360..830; sampled() does).
    double operator()(double nm) const;
    // The formula at the Spectrum's 1 nm samples.
    Spectrum sampled() const;
};

// Fits the coefficients so that sampled(), under D65 through the CIE 1931 observer
// (reflectance_to_xyz with the D65 table) and converted to linear Rec.709 (xyz_to_rgb), reproduces
// `rgb` (components in [0,1]; throws voxray::Error otherwise). Solved in CIELAB of the D65 table's
// white, as the paper does, by Levenberg-Marquardt with continuation from mid grey (c = 0) towards
// the target, so that saturated colours converge. `rgb_error` (optional out) = max abs difference
// of the round trip in linear RGB. The primaries and secondaries converge (to 1e-11); the colours
// just below white described above cannot, and the fit then returns the closest it found and
// says so through rgb_error. About 0.15 ms a fit.
SigmoidPolynomial fit_sigmoid_polynomial(const Vec3d& rgb, double* rgb_error = nullptr);

// What the renderer calls: a reflectance for any non-negative, finite linear Rec.709 colour
// (throws voxray::Error otherwise). Greys (r == g == b) are returned as exact constants; colours
// with max component m > 1 are scaled: m * fit(rgb / m) (not energy conserving then; the caller
// may warn).
Spectrum uplift_reflectance(const Vec3d& rgb);

// An emitter (light, background) whose colour is `rgb` (non-negative, finite): m * fit(rgb / m)(λ)
// times the unit-luminance D65 spectrum, m = max(1, max component), so that rgb (1, 1, 1) gives
// exactly normalised_to_unit_luminance(cie_illuminant(D65)) and any grey g exactly g times it.
// emission_to_xyz(uplift_emission(rgb)) converted to Rec.709 gives rgb back, greys up to the w
// above.
Spectrum uplift_emission(const Vec3d& rgb);

}  // namespace voxray
