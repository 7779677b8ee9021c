#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "voxray/colour/cie_tables.h"
#include "voxray/colour/spectrum.h"
#include "voxray/core/error.h"

using namespace voxray;

namespace {

struct Xy {
    double x, y;
};

Xy chromaticity(const Vec3d& xyz) {
    double sum = xyz.x + xyz.y + xyz.z;
    return {xyz.x / sum, xyz.y / sum};
}

void expect_xy_near(const Xy& got, const Xy& want, double tolerance, const char* what) {
    EXPECT_NEAR(got.x, want.x, tolerance) << what << ": got xy (" << got.x << ", " << got.y << ")";
    EXPECT_NEAR(got.y, want.y, tolerance) << what << ": got xy (" << got.x << ", " << got.y << ")";
}

// CIE 015:2004 eq. 1, the definition of illuminant A, in its own units (c2 = 1.435e7 nm K, 2848 K).
double illuminant_a_closed_form(double nm) {
    return 100.0 * std::pow(560.0 / nm, 5) * std::expm1(1.435e7 / (2848.0 * 560.0)) /
           std::expm1(1.435e7 / (2848.0 * nm));
}

}  // namespace

// CIE 015:2004 Table T.3 (D65, D50, A) and T.8 (F2): xy of the 2-degree observer. Computing them
// from the tables checks the observer, the illuminants and the sums together. F2 is the loosest
// (y 0.37545, +1.6e-4): a line spectrum interpolated linearly between its 5 nm values; summed at
// 5 nm instead, colord's table gives y 0.37512, as far on the other side.
TEST(CieTables, IlluminantChromaticitiesMatchCie015) {
    struct Case {
        CieIlluminant which;
        Xy published;
        const char* name;
    };
    for (const Case& c : {Case{CieIlluminant::D65, {0.31271, 0.32902}, "D65"},
                          Case{CieIlluminant::D50, {0.34567, 0.35850}, "D50"},
                          Case{CieIlluminant::A, {0.44757, 0.40745}, "A"},
                          Case{CieIlluminant::F2, {0.37208, 0.37529}, "F2"}}) {
        Xy got = chromaticity(spectrum_to_xyz(cie_illuminant(c.which)));
        std::printf("  %-3s xy (%.5f, %.5f), CIE 15 (%.5f, %.5f)\n", c.name, got.x, got.y, c.published.x,
                    c.published.y);
        expect_xy_near(got, c.published, 2e-4, c.name);
    }
}

// The 5 nm table's y bar summed and multiplied by 5 is 106.857; the 1 nm sum of its linear
// interpolation differs only by half the (tiny) end values.
TEST(CieTables, ObserverYBarIntegral) {
    double integral = spectrum_to_xyz(Spectrum(1.0)).y;
    EXPECT_NEAR(integral, 106.857, 2e-3);
    EXPECT_NEAR(cie_1931_xyz_bar(555.0).y, 1.0, 0.0);  // the photopic peak, tabulated as 1
    EXPECT_EQ(cie_1931_xyz_bar(359.0), Vec3d(0.0));
    EXPECT_EQ(cie_1931_xyz_bar(831.0), Vec3d(0.0));
    EXPECT_NEAR(cie_1931_xyz_bar(557.5).y, 0.5 * (1.0 + 0.995), 1e-15);  // linear between knots
}

TEST(CieTables, IlluminantAMatchesItsClosedForm) {
    const Spectrum a = cie_illuminant(CieIlluminant::A);
    double worst = 0.0, worst_nm = 0.0;
    for (int nm = Spectrum::kFirstNm; nm <= Spectrum::kLastNm; ++nm) {
        double relative = std::abs(a(nm) / illuminant_a_closed_form(nm) - 1.0);
        if (relative > worst) worst = relative, worst_nm = nm;
    }
    EXPECT_LT(worst, 1e-3) << "worst at " << worst_nm << " nm";
    EXPECT_DOUBLE_EQ(a(560.0), 100.0);
}

TEST(CieTables, IlluminantsAreRelativeTo100At560) {
    for (const std::string& name : cie_illuminant_names()) {
        CieIlluminant which{};
        ASSERT_TRUE(parse_cie_illuminant(name, which)) << name;
        EXPECT_NEAR(cie_illuminant(which)(560.0), 100.0, 1e-12) << name;
    }
    CieIlluminant untouched = CieIlluminant::A;
    EXPECT_FALSE(parse_cie_illuminant("d65", untouched));
    EXPECT_EQ(untouched, CieIlluminant::A);
    // F2 as CIE 15 prints it, before scaling.
    EXPECT_DOUBLE_EQ(kCieIlluminantF2.values[(560 - kCieIlluminantF2.first_nm) / 5], 16.16);
}

// The Planckian locus, with c2 = hc/k = 1.438777e-2 m K (exact SI). Illuminant A is "a Planckian
// radiator at 2856 K": 2848 K with the c2 = 1.435e-2 of 1931, which is the same curve because only
// c2 / T enters (1.435e-2 / 2848 = 1.4388e-2 / 2855.5). So today's c2 at 2856 K must give A's xy.
TEST(SpectrumBlackbody, PlanckianChromaticities) {
    expect_xy_near(chromaticity(spectrum_to_xyz(blackbody(2856.0))), {0.44757, 0.40745}, 1e-3, "2856 K");
    // CIE 015:2004 notes D65's correlated colour temperature of 6504 K; the locus there is
    // (0.3135, 0.3237), below D65 (0.3127, 0.3290), which is a daylight, not a black body.
    Xy at_6504 = chromaticity(spectrum_to_xyz(blackbody(6504.0)));
    expect_xy_near(at_6504, {0.3135, 0.3237}, 1e-3, "6504 K");
    EXPECT_LT(std::hypot(at_6504.x - 0.3127, at_6504.y - 0.3290), 0.01) << "6504 K is far from D65";
}

TEST(SpectrumBlackbody, ClosedFormOfIlluminantAIsPlanck) {
    // c2 / T is what matters: blackbody at 2848 K * 1.438777 / 1.435 is the closed form's curve
    // (to 1e-9, c2 being typed here to 10 digits).
    const Spectrum planck = blackbody(2848.0 * 1.438776877e-2 / 1.435e-2);
    double worst = 0.0;
    for (int nm = Spectrum::kFirstNm; nm <= Spectrum::kLastNm; ++nm)
        worst = std::max(worst,
                         std::abs(100.0 * planck(nm) / planck(560.0) / illuminant_a_closed_form(nm) - 1.0));
    EXPECT_LT(worst, 1e-8);
}

// Wien: the peak per unit wavelength is at b / T, b = 2.897771955e-3 m K.
TEST(SpectrumBlackbody, WienDisplacement) {
    for (double kelvin : {3600.0, 4000.0, 5000.0, 6000.0, 7000.0, 8000.0}) {
        const Spectrum s = blackbody(kelvin);
        int peak = 0;
        for (int i = 1; i < Spectrum::kCount; ++i)
            if (s.samples()[i] > s.samples()[peak]) peak = i;
        EXPECT_NEAR(Spectrum::kFirstNm + peak, 2.8978e6 / kelvin, 1.0) << kelvin << " K";
    }
    EXPECT_THROW(blackbody(0.0), Error);
    EXPECT_THROW(blackbody(-5.0), Error);
    EXPECT_THROW(blackbody(NAN), Error);
    EXPECT_THROW(blackbody(INFINITY), Error);
    for (double kelvin : {1.0, 1e12}) {  // exp(c2 / λT) overflows, or c2 / λT is below 1e-6
        const Spectrum s = blackbody(kelvin);
        for (double v : s.samples()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0) << kelvin << " K";
        EXPECT_EQ(s.max_value(), 1.0) << kelvin << " K";
    }
}

TEST(Spectrum, FromTableInterpolatesAndHoldsEnds) {
    std::vector<std::pair<double, double>> table{{400.0, 1.0}, {500.0, 3.0}, {600.5, 0.0}};
    const Spectrum s = Spectrum::from_table(table);
    EXPECT_DOUBLE_EQ(s(360.0), 1.0);  // held below the first entry
    EXPECT_DOUBLE_EQ(s(400.0), 1.0);
    EXPECT_DOUBLE_EQ(s(450.0), 2.0);
    EXPECT_DOUBLE_EQ(s(450.5), 2.01);
    EXPECT_DOUBLE_EQ(s(500.0), 3.0);
    EXPECT_DOUBLE_EQ(s(550.0), 3.0 * (600.5 - 550.0) / 100.5);
    EXPECT_DOUBLE_EQ(s(700.0), 0.0);
    EXPECT_DOUBLE_EQ(s(830.0), 0.0);
    EXPECT_EQ(s(359.999), 0.0);  // zero outside the observer's range
    EXPECT_EQ(s(830.001), 0.0);
    EXPECT_EQ(s(NAN), 0.0);
    const std::pair<double, double> one{555.0, 7.0};
    EXPECT_EQ(Spectrum::from_table({&one, 1}).samples(), Spectrum(7.0).samples());
}

TEST(Spectrum, FromTableRejectsBadTables) {
    using Table = std::vector<std::pair<double, double>>;
    EXPECT_THROW(Spectrum::from_table(Table{}), Error);
    EXPECT_THROW(Spectrum::from_table(Table{{500.0, 1.0}, {400.0, 1.0}}), Error);
    EXPECT_THROW(Spectrum::from_table(Table{{500.0, 1.0}, {500.0, 2.0}}), Error);
    EXPECT_THROW(Spectrum::from_table(Table{{500.0, NAN}}), Error);
    EXPECT_THROW(Spectrum::from_table(Table{{INFINITY, 1.0}}), Error);
    try {
        Spectrum::from_table(Table{{500.0, 1.0}, {450.0, 2.0}});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("450"), std::string::npos) << e.what();
    }
}

// A triangle 0 at 400, 2 at 500, 0 at 600 (knots on samples, so the Spectrum is it exactly).
// Its integral from 360 to t is, piecewise, analytic; average() must equal it over any interval.
TEST(Spectrum, AverageIsTheExactMeanOfThePiecewiseLinearFunction) {
    const Spectrum tri = Spectrum::from_table(
        std::vector<std::pair<double, double>>{{400.0, 0.0}, {500.0, 2.0}, {600.0, 0.0}});
    auto integral_to = [](double t) {  // ∫ from -inf to t, zero outside [360, 830]
        t = std::clamp(t, 400.0, 600.0);
        if (t <= 500.0) return (t - 400.0) * (t - 400.0) / 100.0;
        return 200.0 - (600.0 - t) * (600.0 - t) / 100.0;
    };
    std::vector<std::pair<double, double>> intervals{{350.0, 900.0},   {400.0, 500.0}, {412.3, 412.7},
                                                     {455.25, 561.75}, {499.9, 500.1}, {590.0, 840.0},
                                                     {300.0, 350.0},   {700.0, 400.0}};
    for (auto [a, b] : intervals) {
        double want = (integral_to(std::max(a, b)) - integral_to(std::min(a, b))) / std::abs(b - a);
        EXPECT_NEAR(tri.average(a, b), want, 1e-12) << "[" << a << ", " << b << "]";
    }
    EXPECT_DOUBLE_EQ(tri.average(450.0, 450.0), 1.0);
    // The step at the range's ends counts: a constant 1 averaged over [350, 370] is 0.5.
    EXPECT_NEAR(Spectrum(1.0).average(350.0, 370.0), 0.5, 1e-15);
    EXPECT_NEAR(Spectrum(1.0).average(820.0, 840.0), 0.5, 1e-15);
}

TEST(Spectrum, ArithmeticAndMax) {
    Spectrum a(2.0);
    const Spectrum ramp =
        Spectrum::from_table(std::vector<std::pair<double, double>>{{360.0, 0.0}, {830.0, 4.7}});
    EXPECT_DOUBLE_EQ((a * ramp)(500.0), 2.0 * 1.4);
    EXPECT_DOUBLE_EQ((ramp * 3.0)(500.0), 4.2);
    EXPECT_DOUBLE_EQ((3.0 * ramp).max_value(), 3.0 * 4.7);
    a *= 0.5;
    EXPECT_EQ(a.samples(), Spectrum(1.0).samples());
    EXPECT_EQ(Spectrum().max_value(), 0.0);
}

TEST(Spectrum, EmissionAndReflectanceNormalisation) {
    const Spectrum d65 = cie_illuminant(CieIlluminant::D65);
    EXPECT_NEAR(emission_to_xyz(d65).y, 1.0, 1e-15);
    EXPECT_NEAR(d65_luminance_integral(), spectrum_to_xyz(d65).y, 0.0);
    const Spectrum a = cie_illuminant(CieIlluminant::A);
    EXPECT_NEAR(reflectance_to_xyz(Spectrum(1.0), a).y, 1.0, 1e-15);
    EXPECT_NEAR(reflectance_to_xyz(Spectrum(0.25), a).y, 0.25, 1e-15);
    EXPECT_NEAR(emission_to_xyz(normalised_to_unit_luminance(a * 37.0)).y, 1.0, 1e-14);
    EXPECT_THROW(normalised_to_unit_luminance(Spectrum()), Error);
}
