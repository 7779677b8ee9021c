// PNG/TIFF/JPEG output: the OCIO display transform gives the sRGB (or Rec.1886) encoding of
// the film's linear values. The closed-form curves live here, in the test, as the truth the
// OCIO transform is checked against; the code itself has no hand-written curve.
#include <cmath>

#include <gtest/gtest.h>

#include "film_test_util.h"
#include "voxray/core/error.h"
#include "voxray/film/image_output.h"

using namespace voxray;

namespace {

// IEC 61966-2-1 sRGB encoding (inverse EOTF), the closed form.
double srgb_oetf(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// ITU-R BT.1886 inverse EOTF with black 0 and white 1: a pure 2.4 power.
double bt1886_inverse(double v) { return std::pow(std::clamp(v, 0.0, 1.0), 1.0 / 2.4); }

const std::vector<float> kLinear = {0.f, 0.001f, 0.0031308f, 0.01f, 0.05f, 0.18f, 0.5f, 0.9f, 1.f, 2.f, -0.5f};

Film grey_ramp() {
    Film film(int(kLinear.size()), 1, AovSet{});
    for (size_t i = 0; i < kLinear.size(); ++i) film.rgba[i] = Vec4f(kLinear[i], kLinear[i], kLinear[i], 1.f);
    return film;
}

}  // namespace

TEST(DisplayOutput, Png8MatchesClosedFormSrgb) {
    test::ScratchDir dir;
    const std::string path = dir.file("ramp.png");
    write_image(grey_ramp(), path, OutputOptions{});
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
    ASSERT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
    for (size_t i = 0; i < kLinear.size(); ++i) {
        const double want = srgb_oetf(kLinear[i]) * 255.0;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[4 * i + c], want, 1.0) << "linear " << kLinear[i];
        EXPECT_EQ(px[4 * i + 3], 255);
    }
}

TEST(DisplayOutput, Png16MatchesClosedFormSrgb) {
    test::ScratchDir dir;
    const std::string path = dir.file("ramp16.png");
    OutputOptions options;
    options.png_bits = 16;
    write_image(grey_ramp(), path, options);
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint16_t>(path, OIIO::TypeDesc::UINT16, spec);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16);
    for (size_t i = 0; i < kLinear.size(); ++i) {
        // OCIO evaluates the curve in float: allow a few 16-bit codes.
        EXPECT_NEAR(px[4 * i], srgb_oetf(kLinear[i]) * 65535.0, 4.0) << "linear " << kLinear[i];
        EXPECT_EQ(px[4 * i + 3], 65535);
    }
}

TEST(DisplayOutput, PngAlphaIsStraight) {
    test::ScratchDir dir;
    Film film(3, 1, AovSet{});
    film.rgba[0] = Vec4f(0.09f, 0.25f, 0.0f, 0.5f);  // premultiplied: straight (0.18, 0.5, 0)
    film.rgba[1] = Vec4f(0.f);                       // empty: transparent black
    film.rgba[2] = Vec4f(0.18f, 0.18f, 0.18f, 1.f);
    const std::string path = dir.file("alpha.png");
    write_image(film, path, OutputOptions{});
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
    EXPECT_NEAR(px[0], srgb_oetf(0.18) * 255, 1.0);
    EXPECT_NEAR(px[1], srgb_oetf(0.5) * 255, 1.0);
    EXPECT_EQ(px[2], 0);
    EXPECT_NEAR(px[3], 127.5, 0.5);
    for (int c = 4; c < 8; ++c) EXPECT_EQ(px[c], 0);
    EXPECT_EQ(px[0], px[8]) << "half coverage must not darken the colour";
}

TEST(DisplayOutput, Rec709DisplayUsesBt1886) {
    test::ScratchDir dir;
    OutputOptions options;
    options.display = "Rec.709";
    const std::string path = dir.file("ramp709.png");
    write_image(grey_ramp(), path, options);
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
    for (size_t i = 0; i < kLinear.size(); ++i)
        EXPECT_NEAR(px[4 * i], bt1886_inverse(kLinear[i]) * 255.0, 1.0) << "linear " << kLinear[i];
}

TEST(DisplayOutput, AcesViewRollsOffHighlights) {
    test::ScratchDir dir;
    OutputOptions options;
    options.view = "ACES 1.0 - SDR Video";
    const std::string path = dir.file("aces.png");
    write_image(grey_ramp(), path, options);
    OIIO::ImageSpec spec;
    auto px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
    for (size_t i = 1; i + 1 < kLinear.size() - 1; ++i) EXPECT_LE(px[4 * i], px[4 * (i + 1)]) << "monotonic";
    EXPECT_LT(px[4 * 8], 250) << "linear 1.0 is not display white under a filmic view";
    EXPECT_LT(px[4 * 9], 255) << "linear 2.0 does not clip";
    EXPECT_GT(px[4 * 9], px[4 * 8]);
}

TEST(DisplayOutput, TiffAndJpeg) {
    test::ScratchDir dir;
    OutputOptions options;
    options.png_bits = 16;
    write_image(grey_ramp(), dir.file("ramp.tif"), options);
    OIIO::ImageSpec spec;
    auto tif = test::read_pixels<uint16_t>(dir.file("ramp.tif"), OIIO::TypeDesc::UINT16, spec);
    EXPECT_EQ(spec.nchannels, 4);
    EXPECT_NEAR(tif[4 * 5], srgb_oetf(0.18) * 65535.0, 4.0);

    Film flat(16, 16, AovSet{});
    for (auto& p : flat.rgba) p = Vec4f(0.18f, 0.18f, 0.18f, 1.f);
    write_image(flat, dir.file("flat.jpg"), OutputOptions{});
    auto jpg = test::read_pixels<uint8_t>(dir.file("flat.jpg"), OIIO::TypeDesc::UINT8, spec);
    EXPECT_EQ(spec.nchannels, 3);
    EXPECT_NEAR(jpg[3 * 100], srgb_oetf(0.18) * 255.0, 2.0) << "JPEG is lossy but a flat field is not";
}

TEST(DisplayOutput, UnknownExtensionListsSupportedOnes) {
    test::ScratchDir dir;
    try {
        write_image(grey_ramp(), dir.file("out.bmp"), OutputOptions{});
        FAIL() << "no error";
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("out.bmp"), std::string::npos) << m;
        EXPECT_NE(m.find(".png"), std::string::npos) << m;
        EXPECT_NE(m.find(".exr"), std::string::npos) << m;
    }
    EXPECT_TRUE(is_supported_image_path("a/b.PNG"));
    EXPECT_FALSE(is_supported_image_path("a/b"));
    EXPECT_TRUE(dir.entries().empty());
}

TEST(DisplayOutput, UnknownViewFailsBeforeCreatingAnything) {
    test::ScratchDir dir;
    OutputOptions options;
    options.view = "Filmic";
    try {
        write_image(grey_ramp(), dir.file("out.png"), options);
        FAIL() << "no error";
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("unknown OCIO view 'Filmic'"), std::string::npos) << m;
        EXPECT_NE(m.find("'Standard'"), std::string::npos) << m;
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(DisplayOutput, PartialPath) {
    EXPECT_EQ(partial_path("a/out.png"), "a/out.partial.png");
    EXPECT_EQ(partial_path("out.exr"), "out.partial.exr");
    EXPECT_EQ(partial_path("/x/y.z/out"), "/x/y.z/out.partial");
}
