// Escaping, base64 (RFC 4648 test vectors) and the in-memory PNG of a film.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "../film/film_test_util.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"

using namespace voxray;
using namespace voxray::report;

namespace {

std::vector<uint8_t> bytes_of(std::string_view s) { return {s.begin(), s.end()}; }

std::vector<uint8_t> slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Film gradient_film(int w, int h) {
    Film film(w, h, AovSet{});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) film.rgba[film.pixel_index(x, y)] = Vec4f(float(x) / float(w), float(y) / float(h), 0.25f, 1.f);
    return film;
}

}  // namespace

TEST(ReportEmbed, Base64MatchesRfc4648TestVectors) {
    // RFC 4648 section 10.
    EXPECT_EQ(base64_encode(bytes_of("")), "");
    EXPECT_EQ(base64_encode(bytes_of("f")), "Zg==");
    EXPECT_EQ(base64_encode(bytes_of("fo")), "Zm8=");
    EXPECT_EQ(base64_encode(bytes_of("foo")), "Zm9v");
    EXPECT_EQ(base64_encode(bytes_of("foob")), "Zm9vYg==");
    EXPECT_EQ(base64_encode(bytes_of("fooba")), "Zm9vYmE=");
    EXPECT_EQ(base64_encode(bytes_of("foobar")), "Zm9vYmFy");
}

TEST(ReportEmbed, Base64UsesTheLastTwoSymbolsOfTheAlphabet) {
    // 0xfb 0xff 0xfe = 111110 111111 111111 111110: the symbols 62 ('+') and 63 ('/').
    EXPECT_EQ(base64_encode({0xfb, 0xff, 0xfe}), "+//+");
    EXPECT_EQ(base64_encode({0x00, 0x00, 0x00, 0x00}), "AAAAAA==");
}

TEST(ReportEmbed, HtmlEscapeCoversTextAndAttributes) {
    EXPECT_EQ(html_escape("<a href=\"x\">Tom & Jerry's</a>"), "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
    EXPECT_EQ(html_escape("plain 1.5 mm \u00b1 0.1"), "plain 1.5 mm \u00b1 0.1");  // UTF-8 passes through
    EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");                                // no double-decoding
}

TEST(ReportEmbed, EncodePngIsExactlyWhatWriteImageWrites) {
    const Film film = gradient_film(7, 5);
    const std::vector<uint8_t> png = encode_png(film);
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(std::vector<uint8_t>(png.begin(), png.begin() + 8), (std::vector<uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
    EXPECT_EQ(png_dimensions(png), std::make_pair(7, 5));

    test::ScratchDir dir;
    const std::string path = dir.file("film.png");
    write_image(film, path, OutputOptions{});
    EXPECT_EQ(png, slurp(path));
}

TEST(ReportEmbed, EncodedPngDecodesToTheFilmsSize) {
    const std::vector<uint8_t> png = encode_png(gradient_film(9, 4));
    test::ScratchDir dir;
    const std::string path = dir.file("decoded.png");
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    OIIO::ImageSpec spec;
    const std::vector<uint8_t> px = test::read_pixels<uint8_t>(path, OIIO::TypeDesc::UINT8, spec);
    EXPECT_EQ(spec.width, 9);
    EXPECT_EQ(spec.height, 4);
    EXPECT_EQ(spec.nchannels, 4);
    EXPECT_EQ(px.size(), 9u * 4u * 4u);
}

TEST(ReportEmbed, EncodePngHonoursTheView) {
    OutputOptions raw;
    raw.view = "Raw";
    const Film film = gradient_film(4, 4);
    EXPECT_NE(encode_png(film, raw), encode_png(film));
    raw.view = "No such view";
    EXPECT_THROW(encode_png(film, raw), Error);
}

TEST(ReportEmbed, PngDataUri) {
    EXPECT_EQ(png_data_uri(bytes_of("foo")), "data:image/png;base64,Zm9v");
}

TEST(ReportEmbed, PngDimensionsRefusesWhatIsNotAPng) {
    EXPECT_THROW(png_dimensions(bytes_of("GIF89a and more bytes than a header")), Error);
    EXPECT_THROW(png_dimensions({}), Error);
}
