// Film::pack_pixel / unpack_pixel: what the ranks of a distributed render send each other must
// carry every channel a pass writes, bit for bit (NaN payloads and -0 included), and nothing the
// film does not have.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "voxray/film/film.h"

namespace voxray {
namespace {

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

TEST(FilmPixelWords, CountsTheChannelsTheFilmHas) {
    EXPECT_EQ(Film(4, 3, AovSet{}).pixel_words(), 5);  // rgba + done
    EXPECT_EQ(Film(4, 3, AovSet{true, true, true}).pixel_words(), 10);
    EXPECT_EQ(Film(4, 3, AovSet{true, true, true, true, true, true}).pixel_words(), 16);  // variance is not sent
}

TEST(FilmPixelWords, RoundTripsEveryChannelBitForBit) {
    const AovSet all{true, true, true, true, true, true};
    Film a(5, 4, all), b(5, 4, all);
    const float nan_payload = std::bit_cast<float>(0x7fc01234u);
    const size_t i = a.pixel_index(3, 2);
    a.rgba[i] = Vec4f(0.25f, -0.f, nan_payload, 1e-42f);  // a denormal too
    a.depth[i] = std::numeric_limits<float>::infinity();
    a.normal[i] = Vec3f(0.f, -1.f, 0.5f);
    a.object_id[i] = 0xdeadbeefu;
    a.albedo[i] = Vec3f(0.1f, 0.2f, 0.3f);
    a.feature_normal[i] = Vec3f(-0.3f, 0.7f, 0.1f);
    a.done[i] = 1;
    std::vector<uint32_t> words(size_t(a.pixel_words()));
    a.pack_pixel(i, words.data());
    b.unpack_pixel(i, words.data());
    for (int c = 0; c < 4; ++c) EXPECT_EQ(bits(b.rgba[i][c]), bits(a.rgba[i][c])) << "rgba channel " << c;
    EXPECT_EQ(bits(b.depth[i]), bits(a.depth[i]));
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(bits(b.normal[i][c]), bits(a.normal[i][c]));
        EXPECT_EQ(bits(b.albedo[i][c]), bits(a.albedo[i][c]));
        EXPECT_EQ(bits(b.feature_normal[i][c]), bits(a.feature_normal[i][c]));
    }
    EXPECT_EQ(b.object_id[i], a.object_id[i]);
    EXPECT_EQ(b.done[i], 1);
    // The other pixels are untouched.
    EXPECT_EQ(b.done[b.pixel_index(0, 0)], 0);
    EXPECT_EQ(b.rgba[b.pixel_index(4, 3)], Vec4f(0.f));
}

}  // namespace
}  // namespace voxray
