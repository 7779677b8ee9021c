#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/rgb_uplift.h"
#include "voxray/core/error.h"

using namespace voxray;

namespace {

// The renderer's view of a reflectance: under the D65 table, through the observer, into Rec.709.
Vec3d reflectance_rgb(const Spectrum& r) {
    return xyz_to_rgb(ColourSpace::linear_rec709) * reflectance_to_xyz(r, cie_illuminant(CieIlluminant::D65));
}

Vec3d emission_rgb(const Spectrum& e) { return xyz_to_rgb(ColourSpace::linear_rec709) * emission_to_xyz(e); }

double max_abs_difference(const Vec3d& a, const Vec3d& b) {
    Vec3d d = glm::abs(a - b);
    return std::max({d.r, d.g, d.b});
}

std::string str(const Vec3d& v) {
    std::ostringstream out;
    out << "(" << v.r << ", " << v.g << ", " << v.b << ")";
    return out.str();
}

// How far `rgb` lies beyond a perfect white in any component. A fit cannot beat the perfect
// reflector there (the D65 table's white is b = 0.9996: rgb_uplift.h), so near white the round
// trip may miss by up to this much; everywhere else it is exact to the solver's 1e-6.
double excess_over_white(const Vec3d& rgb) {
    static const Vec3d w = reflectance_rgb(Spectrum(1.0));
    return std::max({0.0, rgb.r - w.r, rgb.g - w.g, rgb.b - w.b});
}

std::vector<Vec3d> grid_and_random_colours() {
    std::vector<Vec3d> colours;
    for (int r = 0; r <= 8; ++r)
        for (int g = 0; g <= 8; ++g)
            for (int b = 0; b <= 8; ++b) colours.emplace_back(r / 8.0, g / 8.0, b / 8.0);
    std::mt19937 rng(20190501);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 200; ++i) colours.emplace_back(unit(rng), unit(rng), unit(rng));
    return colours;
}

}  // namespace

// Every colour of the 0.125 grid over [0, 1]^3 (corners included) and 200 random ones, to 1e-3.
// Greys come back as g * w (see rgb_uplift.h); everything else as rgb to 1e-6, except within the
// excess over white (excess_over_white), which only colours within ~1/64 of white reach.
TEST(RgbUplift, ReflectanceRoundTrip) {
    double worst = 0.0, worst_non_grey = 0.0;
    Vec3d worst_rgb(0.0), worst_non_grey_rgb(0.0);
    for (const Vec3d& rgb : grid_and_random_colours()) {
        double error = max_abs_difference(reflectance_rgb(uplift_reflectance(rgb)), rgb);
        EXPECT_LT(error, 1e-3) << "rgb " << str(rgb);
        if (error > worst) worst = error, worst_rgb = rgb;
        bool grey = rgb.r == rgb.g && rgb.g == rgb.b;
        if (!grey && error > worst_non_grey) worst_non_grey = error, worst_non_grey_rgb = rgb;
    }
    std::printf("  worst round trip %.3g at %s%s; non-greys %.3g at %s\n", worst, str(worst_rgb).c_str(),
                worst_rgb.r == worst_rgb.g && worst_rgb.g == worst_rgb.b ? " (a grey: g * w)" : "",
                worst_non_grey, str(worst_non_grey_rgb).c_str());
    for (const Vec3d& rgb : grid_and_random_colours())
        if (rgb.r != rgb.g || rgb.g != rgb.b) {
            double error = max_abs_difference(reflectance_rgb(uplift_reflectance(rgb)), rgb);
            EXPECT_LE(error, excess_over_white(rgb) + 1e-6) << "rgb " << str(rgb);
        }
}

// The pure primaries and secondaries are the hardest: the reflectance must be near 0 or 1 over
// most of the range. They converge too (to the same 1e-6); this pins them by name.
TEST(RgbUplift, GamutCornersConverge) {
    for (const Vec3d& rgb : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1), Vec3d(1, 1, 0), Vec3d(0, 1, 1),
                             Vec3d(1, 0, 1), Vec3d(0.125, 0, 0), Vec3d(0, 0, 0.125)}) {
        double reported = -1.0;
        SigmoidPolynomial fit = fit_sigmoid_polynomial(rgb, &reported);
        double measured = max_abs_difference(reflectance_rgb(fit.sampled()), rgb);
        std::printf("  %-18s error %.2g, c = (%.4g, %.4g, %.4g)\n", str(rgb).c_str(), measured, fit.c0,
                    fit.c1, fit.c2);
        EXPECT_LT(measured, 1e-6) << str(rgb);
        EXPECT_DOUBLE_EQ(reported, measured) << str(rgb);
    }
}

// The hardest colours have a component at 0 or 1: the faces of the cube, swept finer than the grid.
TEST(RgbUplift, CubeFacesRoundTrip) {
    constexpr int kN = 16;
    double worst = 0.0;
    Vec3d worst_rgb(0.0);
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i <= kN; ++i)
            for (int j = 0; j <= kN; ++j) {
                Vec3d rgb;
                rgb[face % 3] = face < 3 ? 0.0 : 1.0;
                rgb[(face + 1) % 3] = double(i) / kN;
                rgb[(face + 2) % 3] = double(j) / kN;
                if (rgb.r == rgb.g && rgb.g == rgb.b) continue;
                double error = max_abs_difference(reflectance_rgb(uplift_reflectance(rgb)), rgb);
                EXPECT_LE(error, excess_over_white(rgb) + 1e-6) << "rgb " << str(rgb);
                if (error > worst) worst = error, worst_rgb = rgb;
            }
    std::printf("  cube faces at step 1/%d: worst %.3g at %s\n", kN, worst, str(worst_rgb).c_str());
}

// Approaching white along the cube's top faces and edges. Measured: exact (1e-11) down to 1/32
// from white; at (0.984, 1, 1) 9.7e-5, at (0.992, 1, 1) 2.3e-4, within 1e-6 of white 3.6e-4, all
// below the excess over white (4.0e-4 where b = 1: the table white's blue, 0.99960, is the most a
// reflectance near 1 everywhere can give). Held to that excess, and to 1e-3.
TEST(RgbUplift, NearWhiteMissesByNoMoreThanTheExcessOverWhite) {
    double worst = 0.0;
    Vec3d worst_rgb(0.0);
    for (double d : {1.0 / 8, 1.0 / 32, 1.0 / 64, 1.0 / 128, 1e-3, 1e-4, 1e-6})
        for (const Vec3d& rgb :
             {Vec3d(1 - d, 1, 1), Vec3d(1, 1 - d, 1), Vec3d(1, 1, 1 - d), Vec3d(1 - d, 1 - d, 1),
              Vec3d(1, 1 - d, 1 - d), Vec3d(1 - d, 1, 1 - d), Vec3d(1 - d, 1 - d, 1 - 2 * d)}) {
            double error = max_abs_difference(reflectance_rgb(uplift_reflectance(rgb)), rgb);
            EXPECT_LE(error, excess_over_white(rgb) + 1e-6) << "rgb " << str(rgb) << " (1 - " << d << ")";
            EXPECT_LT(error, 1e-3) << "rgb " << str(rgb);
            if (error > worst) worst = error, worst_rgb = rgb;
        }
    std::printf("  near white: worst %.3g at %s (excess over white %.3g)\n", worst, str(worst_rgb).c_str(),
                excess_over_white(worst_rgb));
}

TEST(RgbUplift, GreysAreExactConstants) {
    for (double g : {0.0, 0.18, 0.5, 1.0, 3.5}) {
        const Spectrum r = uplift_reflectance(Vec3d(g));
        for (double v : r.samples()) ASSERT_NEAR(v, g, 1e-12) << "grey " << g;
    }
    Vec3d w = reflectance_rgb(Spectrum(1.0));
    std::printf("  a perfect white under the D65 table comes back as %s\n", str(w).c_str());
    EXPECT_LT(max_abs_difference(w, Vec3d(1.0)), 1e-3);  // the table white vs the rounded xy
}

// Energy conservation and the shape: a sigmoid of a quadratic rises and falls at most once.
TEST(RgbUplift, ReflectancesAreBoundedAndSmooth) {
    for (const Vec3d& rgb : grid_and_random_colours()) {
        const Spectrum r = uplift_reflectance(rgb);
        int turns = 0, last_sign = 0;
        for (int i = 0; i < Spectrum::kCount; ++i) {
            double v = r.samples()[i];
            ASSERT_TRUE(v >= 0.0 && v <= 1.0) << str(rgb) << " at " << Spectrum::kFirstNm + i << " nm: " << v;
            if (i == 0) continue;
            double step = v - r.samples()[i - 1];
            int sign = step > 1e-12 ? 1 : step < -1e-12 ? -1 : 0;
            if (sign != 0 && last_sign != 0 && sign != last_sign) ++turns;
            if (sign != 0) last_sign = sign;
        }
        EXPECT_LE(turns, 1) << str(rgb);
    }
}

TEST(RgbUplift, BrightColoursAreScaled) {
    const Vec3d rgb(2.0, 0.5, 0.25);
    const Spectrum r = uplift_reflectance(rgb);
    EXPECT_GT(r.max_value(), 1.0);  // not energy conserving, as documented
    EXPECT_LT(max_abs_difference(reflectance_rgb(r), rgb), 2e-6);
    EXPECT_EQ(r.samples(), (fit_sigmoid_polynomial(rgb / 2.0).sampled() * 2.0).samples());
}

TEST(RgbUplift, EmissionOfWhiteIsUnitD65) {
    const Spectrum unit_d65 = normalised_to_unit_luminance(cie_illuminant(CieIlluminant::D65));
    const Spectrum white = uplift_emission(Vec3d(1.0));
    for (int i = 0; i < Spectrum::kCount; ++i) ASSERT_NEAR(white.samples()[i], unit_d65.samples()[i], 1e-9);
    EXPECT_NEAR(emission_to_xyz(white).y, 1.0, 1e-12);
    const Spectrum grey = uplift_emission(Vec3d(4.0));
    for (int i = 0; i < Spectrum::kCount; ++i)
        ASSERT_NEAR(grey.samples()[i], 4.0 * unit_d65.samples()[i], 1e-9);
}

TEST(RgbUplift, EmissionRoundTrip) {
    std::vector<Vec3d> colours = grid_and_random_colours();
    for (const Vec3d& rgb : {Vec3d(10, 2, 0.5), Vec3d(0, 0, 3), Vec3d(5, 5, 4.9)}) colours.push_back(rgb);
    double worst = 0.0;
    Vec3d worst_rgb(0.0);
    for (const Vec3d& rgb : colours) {
        double m = std::max({1.0, rgb.r, rgb.g, rgb.b});
        double error = max_abs_difference(emission_rgb(uplift_emission(rgb)), rgb) / m;
        EXPECT_LT(error, 1e-3) << str(rgb) << " (error relative to its max component)";
        if (error > worst) worst = error, worst_rgb = rgb;
    }
    std::printf("  worst emission round trip %.3g (relative to max(1, max component)) at %s\n", worst,
                str(worst_rgb).c_str());
}

TEST(RgbUplift, RejectsBadInput) {
    EXPECT_THROW(uplift_reflectance(Vec3d(-0.1, 0.5, 0.5)), Error);
    EXPECT_THROW(uplift_reflectance(Vec3d(NAN, 0.5, 0.5)), Error);
    EXPECT_THROW(uplift_emission(Vec3d(INFINITY, 0.5, 0.5)), Error);
    EXPECT_THROW(fit_sigmoid_polynomial(Vec3d(1.5, 0.5, 0.5)), Error);
    EXPECT_THROW(fit_sigmoid_polynomial(Vec3d(-1e-9, 0.5, 0.5)), Error);
}

TEST(RgbUplift, SigmoidPolynomialFormula) {
    const SigmoidPolynomial p{2.0, -3.0, 0.5};
    double x = (600.0 - 360.0) / 470.0, z = 2.0 * x * x - 3.0 * x + 0.5;
    EXPECT_DOUBLE_EQ(p(600.0), 0.5 + z / (2.0 * std::sqrt(1.0 + z * z)));
    EXPECT_DOUBLE_EQ(p.sampled()(600.0), p(600.0));
    EXPECT_EQ(SigmoidPolynomial{}.sampled().samples(), Spectrum(0.5).samples());
    EXPECT_EQ((SigmoidPolynomial{0, 0, 1e300})(500.0), 1.0);  // z * z would overflow
    EXPECT_EQ((SigmoidPolynomial{0, 0, -1e300})(500.0), 0.0);
}

TEST(RgbUplift, FitSpeed) {
    std::vector<Vec3d> colours = grid_and_random_colours();
    auto start = std::chrono::steady_clock::now();
    double sink = 0.0;
    for (const Vec3d& rgb : colours) sink += fit_sigmoid_polynomial(rgb).c2;
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double per_fit_ms = 1e3 * seconds / colours.size();
    std::printf("  %.3f ms per fit (%zu fits, %.0f ms; checksum %g)\n", per_fit_ms, colours.size(),
                1e3 * seconds, sink);
    EXPECT_LT(per_fit_ms, 5.0);  // loose: a shared, loaded machine; the figure is what matters
}
