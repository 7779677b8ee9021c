// EXR output: scene-linear colour and every AOV channel read back exactly, with the
// chromaticities attribute that says what the RGB means.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "film_test_util.h"
#include "voxray/film/image_output.h"

using namespace voxray;

namespace {

Film film_with_all_aovs() {
    Film film(3, 2, AovSet{true, true, true});
    for (int i = 0; i < 6; ++i) {
        // Colour values that are exact in half, so the half file round-trips bit-exactly too.
        film.rgba[i] = Vec4f(0.125f * float(i), 0.5f + 0.25f * float(i), 3.0f, i == 5 ? 0.f : 0.75f);
        film.depth[i] = 10.f + 0.1f * float(i);  // not exact in half: depth must be float
        film.normal[i] = glm::normalize(Vec3f(0.3f * float(i) - 0.7f, 0.2f, 0.9f));
        film.object_id[i] = i == 0 ? 0u : 4000000000u + uint32_t(i);  // beyond float's 2^24
    }
    film.depth[5] = kInfinity;  // no hit
    return film;
}

struct ExrRead {
    OIIO::ImageSpec spec;
    std::vector<float> floats;     // every channel as float
    std::vector<uint32_t> ids;     // the objectId channel as uint
};

ExrRead read_exr(const std::string& path) {
    ExrRead r;
    r.floats = test::read_pixels<float>(path, OIIO::TypeDesc::FLOAT, r.spec);
    int id = r.spec.channelindex("objectId");
    if (id >= 0) {
        auto in = OIIO::ImageInput::open(path);
        r.ids.resize(size_t(r.spec.width) * size_t(r.spec.height));
        EXPECT_TRUE(in->read_image(0, 0, id, id + 1, OIIO::TypeDesc::UINT32, r.ids.data())) << in->geterror();
    }
    return r;
}

void expect_round_trip(const Film& film, const ExrRead& r) {
    const OIIO::ImageSpec& s = r.spec;
    const int R = s.channelindex("R"), A = s.channelindex("A"), Z = s.channelindex("Z");
    const int NX = s.channelindex("N.X");
    ASSERT_TRUE(R >= 0 && A >= 0 && Z >= 0 && NX >= 0);
    for (int i = 0; i < 6; ++i) {
        const float* p = &r.floats[size_t(i) * size_t(s.nchannels)];
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p[s.channelindex(std::string(1, "RGB"[c]))], film.rgba[i][c]);
        EXPECT_EQ(p[A], film.rgba[i].a);
        EXPECT_EQ(p[Z], film.depth[i]);  // bit-exact, inf included
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p[s.channelindex(std::string("N.") + "XYZ"[c])], film.normal[i][c]);
        EXPECT_EQ(r.ids[i], film.object_id[i]);
    }
}

}  // namespace

TEST(ExrOutput, HalfColourAndAllAovsRoundTripExactly) {
    test::ScratchDir dir;
    const Film film = film_with_all_aovs();
    write_image(film, dir.file("all.exr"), OutputOptions{});
    const ExrRead r = read_exr(dir.file("all.exr"));
    EXPECT_EQ(r.spec.nchannels, 9);
    EXPECT_EQ(r.spec.channelformat(0), OIIO::TypeDesc::HALF);
    EXPECT_EQ(r.spec.channelformat(r.spec.channelindex("Z")), OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(r.spec.channelformat(r.spec.channelindex("objectId")), OIIO::TypeDesc::UINT32);
    expect_round_trip(film, r);
}

TEST(ExrOutput, FloatColourRoundTripsArbitraryValues) {
    test::ScratchDir dir;
    Film film = film_with_all_aovs();
    film.rgba[1] = Vec4f(0.1f, 1e-7f, 12345.678f, 0.3f);  // not representable in half
    OutputOptions options;
    options.exr_half = false;
    write_image(film, dir.file("float.exr"), options);
    const ExrRead r = read_exr(dir.file("float.exr"));
    EXPECT_EQ(r.spec.channelformat(0), OIIO::TypeDesc::FLOAT);
    expect_round_trip(film, r);
}

TEST(ExrOutput, OnlyTheFilmsChannels) {
    test::ScratchDir dir;
    Film film(2, 2, AovSet{false, true, false});
    write_image(film, dir.file("n.exr"), OutputOptions{});
    OIIO::ImageSpec spec;
    test::read_pixels<float>(dir.file("n.exr"), OIIO::TypeDesc::FLOAT, spec);
    EXPECT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A", "N.X", "N.Y", "N.Z"}));
}

TEST(ExrOutput, ChromaticitiesAreRec709D65) {
    test::ScratchDir dir;
    write_image(Film(2, 2, AovSet{}), dir.file("c.exr"), OutputOptions{});
    OIIO::ImageSpec spec;
    test::read_pixels<float>(dir.file("c.exr"), OIIO::TypeDesc::FLOAT, spec);
    const OIIO::ParamValue* p = spec.find_attribute("chromaticities");
    ASSERT_TRUE(p) << "no chromaticities attribute";
    ASSERT_EQ(p->type(), OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8));
    const float* c = static_cast<const float*>(p->data());
    const float want[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(c[i], want[i]) << i;
}
