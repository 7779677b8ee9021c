// The film's working space (Film::space) in its outputs: an EXR's chromaticities name it, and the
// display transform starts from it, so one colour given in Rec.709 or in ACEScg gives one display
// pixel. The published primaries are typed here, as the truth the writer is checked against.
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "film_test_util.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/core/error.h"
#include "voxray/film/image_output.h"

using namespace voxray;

namespace {

// xy of red, green, blue, white, in OpenEXR's order.
using Chromaticities = std::array<double, 8>;
// ITU-R BT.709-6 items 1.3, 1.4.
constexpr Chromaticities kRec709Published = {0.640, 0.330, 0.300, 0.600, 0.150, 0.060, 0.3127, 0.3290};
// Academy S-2014-004 (ACEScg, AP1) with the ACES white of SMPTE ST 2065-1.
constexpr Chromaticities kAp1Published = {0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767};
// ITU-R BT.2020-2 table 3.
constexpr Chromaticities kRec2020Published = {0.708, 0.292, 0.170, 0.797, 0.131, 0.046, 0.3127, 0.3290};
// OpenEXR's convention for XYZ data, D65 white.
constexpr Chromaticities kXyzOpenExr = {1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.3127, 0.3290};

// IEC 61966-2-1 sRGB encoding, the closed form.
double srgb_oetf(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// The built-in config with every occurrence of `from` renamed, written to `path`.
void write_renamed_config(const std::string& path, const std::string& from, const std::string& to) {
    std::string text(builtin_ocio_config());
    size_t renamed = 0;
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()), ++renamed)
        text.replace(at, from.size(), to);
    ASSERT_GT(renamed, 0u) << from;
    std::ofstream(path) << text;
}

Chromaticities exr_chromaticities(const std::string& path) {
    OIIO::ImageSpec spec;
    test::read_pixels<float>(path, OIIO::TypeDesc::FLOAT, spec);
    const OIIO::ParamValue* p = spec.find_attribute("chromaticities");
    EXPECT_TRUE(p) << "no chromaticities attribute in " << path;
    Chromaticities c{};
    if (!p || p->type() != OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8)) return c;
    const float* f = static_cast<const float*>(p->data());
    for (int i = 0; i < 8; ++i) c[size_t(i)] = f[i];
    return c;
}

// A 6x6 patch chart of Rec.709 colours inside [0,1]: greys, primaries, secondaries, skin-ish
// and dark tones -- every one inside both gamuts, so neither space clips it.
std::vector<Vec3f> rec709_chart() {
    std::vector<Vec3f> out;
    const float levels[6] = {0.0f, 0.02f, 0.1f, 0.18f, 0.5f, 0.9f};
    for (int i = 0; i < 36; ++i) out.emplace_back(levels[i % 6], levels[(i / 6) % 6], levels[(i * 5 + 2) % 6]);
    return out;
}

Film film_of(const std::vector<Vec3f>& colours, ColourSpace space) {
    Film film(int(colours.size()), 1, AovSet{});
    film.space = space;
    for (size_t i = 0; i < colours.size(); ++i) film.rgba[i] = Vec4f(colours[i], 1.f);
    return film;
}

std::vector<Vec3f> from_rec709(const std::vector<Vec3f>& rec709, ColourSpace to) {
    const Mat3d m = conversion_matrix(ColourSpace::linear_rec709, to);
    std::vector<Vec3f> out;
    for (const Vec3f& c : rec709) out.emplace_back(Vec3f(m * Vec3d(c)));
    return out;
}

// Largest |a - b| over the colour channels of two RGBA images of the same size.
template <class T> int max_code_difference(const std::vector<T>& a, const std::vector<T>& b) {
    EXPECT_EQ(a.size(), b.size());
    int worst = 0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (i % 4 != 3) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
}

}  // namespace

TEST(WorkingSpaceOutput, ExrChromaticitiesFollowTheFilmSpace) {
    test::ScratchDir dir;
    const struct {
        ColourSpace space;
        const char* name;
        Chromaticities published;
    } cases[] = {{ColourSpace::linear_rec709, "rec709", kRec709Published},
                 {ColourSpace::acescg, "acescg", kAp1Published},
                 {ColourSpace::rec2020, "rec2020", kRec2020Published},
                 {ColourSpace::cie_xyz_d65, "xyz", kXyzOpenExr}};
    for (const auto& c : cases) {
        Film film(2, 2, AovSet{});
        film.space = c.space;
        for (auto& p : film.rgba) p = Vec4f(0.18f, 0.18f, 0.18f, 1.f);
        const std::string path = dir.file(std::string(c.name) + ".exr");
        write_image(film, path, OutputOptions{});
        const Chromaticities got = exr_chromaticities(path);
        std::printf("  %-8s chromaticities R(%.5f, %.5f) G(%.5f, %.5f) B(%.5f, %.5f) W(%.5f, %.5f)\n", c.name,
                    got[0], got[1], got[2], got[3], got[4], got[5], got[6], got[7]);
        // Stored as 32-bit floats: equal to the published values to float precision.
        for (size_t i = 0; i < 8; ++i) EXPECT_NEAR(got[i], c.published[i], 1e-7) << c.name << " entry " << i;
    }
}

TEST(WorkingSpaceOutput, SameColourInRec709OrAcescgGivesSamePngPixels) {
    const std::vector<Vec3f> rec709 = rec709_chart();
    const Film a = film_of(rec709, ColourSpace::linear_rec709);
    const Film b = film_of(from_rec709(rec709, ColourSpace::acescg), ColourSpace::acescg);
    test::ScratchDir dir;
    for (const char* view : {"Standard", "ACES 1.0 - SDR Video"}) {
        OutputOptions options;
        options.view = view;
        options.png_bits = 8;
        write_image(a, dir.file("a8.png"), options);
        write_image(b, dir.file("b8.png"), options);
        options.png_bits = 16;
        write_image(a, dir.file("a16.png"), options);
        write_image(b, dir.file("b16.png"), options);
        OIIO::ImageSpec spec;
        const int d8 = max_code_difference(test::read_pixels<uint8_t>(dir.file("a8.png"), OIIO::TypeDesc::UINT8, spec),
                                           test::read_pixels<uint8_t>(dir.file("b8.png"), OIIO::TypeDesc::UINT8, spec));
        const int d16 =
            max_code_difference(test::read_pixels<uint16_t>(dir.file("a16.png"), OIIO::TypeDesc::UINT16, spec),
                                test::read_pixels<uint16_t>(dir.file("b16.png"), OIIO::TypeDesc::UINT16, spec));
        std::printf("  sRGB/%s: Rec.709 film vs ACEScg film, %zu patches: max |diff| %d of 255, %d of 65535\n",
                    view, rec709.size(), d8, d16);
        EXPECT_LE(d8, 1) << view;
        EXPECT_LE(d16, 64) << view << " (1/4 of an 8-bit code)";
    }
    // The built-in config's other spaces, through the default view.
    for (ColourSpace space : {ColourSpace::rec2020, ColourSpace::cie_xyz_d65}) {
        write_image(a, dir.file("a8.png"), OutputOptions{});
        write_image(film_of(from_rec709(rec709, space), space), dir.file("o8.png"), OutputOptions{});
        OIIO::ImageSpec spec;
        const int d8 = max_code_difference(test::read_pixels<uint8_t>(dir.file("a8.png"), OIIO::TypeDesc::UINT8, spec),
                                           test::read_pixels<uint8_t>(dir.file("o8.png"), OIIO::TypeDesc::UINT8, spec));
        std::printf("  sRGB/Standard: Rec.709 film vs %s film: max |diff| %d of 255\n",
                    space == ColourSpace::rec2020 ? "Rec.2020" : "XYZ-D65", d8);
        EXPECT_LE(d8, 1);
    }
    // The check can see a film whose space is ignored: the ACEScg values taken as Rec.709.
    Film mislabelled = b;
    mislabelled.space = ColourSpace::linear_rec709;
    write_image(a, dir.file("a8.png"), OutputOptions{});
    write_image(mislabelled, dir.file("m8.png"), OutputOptions{});
    OIIO::ImageSpec spec;
    const int wrong = max_code_difference(test::read_pixels<uint8_t>(dir.file("a8.png"), OIIO::TypeDesc::UINT8, spec),
                                          test::read_pixels<uint8_t>(dir.file("m8.png"), OIIO::TypeDesc::UINT8, spec));
    std::printf("  ACEScg values mislabelled as Rec.709: max |diff| %d of 255\n", wrong);
    EXPECT_GT(wrong, 10);
}

TEST(WorkingSpaceOutput, MidGreyIsTheSameDisplayValueInEitherSpace) {
    test::ScratchDir dir;
    const double want = srgb_oetf(0.18) * 255.0;
    int code[2] = {0, 0};
    for (ColourSpace space : {ColourSpace::linear_rec709, ColourSpace::acescg}) {
        const Film film = film_of({Vec3f(0.18f)}, space);
        const std::string path = dir.file("grey.png");
        write_image(film, path, OutputOptions{});
        OIIO::ImageSpec spec;
        auto px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
        ASSERT_EQ(px.size(), 4u);
        const int i = space == ColourSpace::acescg;
        code[i] = px[0];
        std::printf("  0.18 grey in %s -> sRGB code (%d, %d, %d), closed form %.2f\n",
                    i ? "ACEScg" : "Rec.709", px[0], px[1], px[2], want);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[size_t(c)], want, 1.0) << (i ? "ACEScg" : "Rec.709") << " channel " << c;
        EXPECT_EQ(px[0], px[1]);
        EXPECT_EQ(px[1], px[2]) << "the ACES white must map onto D65 white: grey stays neutral";
    }
    EXPECT_EQ(code[0], code[1]);
}

TEST(WorkingSpaceOutput, RawViewShowsTheFilmValuesUnconverted) {
    test::ScratchDir dir;
    OutputOptions options;
    options.view = "Raw";
    const Film film = film_of({Vec3f(0.5f, 0.25f, 0.75f)}, ColourSpace::acescg);
    write_image(film, dir.file("raw.png"), options);
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(dir.file("raw.png"), OIIO::TypeDesc::UINT8, spec);
    ASSERT_EQ(px.size(), 4u);
    EXPECT_EQ(px[0], 128);
    EXPECT_EQ(px[1], 64);
    EXPECT_EQ(px[2], 191);
    EXPECT_NE(spec.get_string_attribute("ImageDescription").find("ACEScg unconverted"), std::string::npos)
        << spec.get_string_attribute("ImageDescription");
}

TEST(WorkingSpaceOutput, OcioConfigWithoutAcescgFailsClearlyAndWritesNothing) {
    test::ScratchDir dir;
    const std::string config = dir.file("studio.ocio");
    write_renamed_config(config, "name: ACEScg\n", "name: Studio AP1\n");
    test::ScratchDir out;
    {
        test::ScopedOcioEnv env(config);
        const Film film = film_of({Vec3f(0.18f)}, ColourSpace::acescg);
        for (const char* name : {"out.png", "out.tif"}) {
            try {
                write_image(film, out.file(name), OutputOptions{});
                FAIL() << "no error for " << name;
            } catch (const Error& e) {
                const std::string m = e.what();
                std::printf("  %s\n", m.c_str());
                EXPECT_NE(m.find(out.file(name)), std::string::npos) << m;
                EXPECT_NE(m.find("'ACEScg'"), std::string::npos) << m;
                EXPECT_NE(m.find("$OCIO=" + config), std::string::npos) << m;
                EXPECT_EQ(m.find("did you mean"), std::string::npos) << "no hint towards another space: " << m;
            }
        }
        EXPECT_TRUE(out.entries().empty()) << out.entries().size() << " files left behind";
        // A Rec.709 film still writes with that config, and so does an EXR of the ACEScg film
        // (the EXR needs no OCIO).
        EXPECT_NO_THROW(write_image(film_of({Vec3f(0.18f)}, ColourSpace::linear_rec709), out.file("ok.png"),
                                    OutputOptions{}));
        EXPECT_NO_THROW(write_image(film, out.file("ok.exr"), OutputOptions{}));
    }
    EXPECT_EQ(out.entries().size(), 2u);
}

TEST(WorkingSpaceOutput, Rec709FilmFallsBackToSceneLinearRoleOfAStudioConfig) {
    test::ScratchDir dir;
    const std::string config = dir.file("studio.ocio");
    write_renamed_config(config, "Linear Rec.709 (sRGB)", "Studio Linear");
    test::ScopedOcioEnv env(config);
    const Film film = film_of({Vec3f(0.18f)}, ColourSpace::linear_rec709);
    ASSERT_NO_THROW(write_image(film, dir.file("grey.png"), OutputOptions{}));
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(dir.file("grey.png"), OIIO::TypeDesc::UINT8, spec);
    ASSERT_EQ(px.size(), 4u);
    EXPECT_NEAR(px[0], srgb_oetf(0.18) * 255.0, 1.0);
}
