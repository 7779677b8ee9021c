// Loading lat-long maps with OpenImageIO: float EXR and Radiance HDR read linear, 8-bit PNG is
// linearised from sRGB, grey becomes RGB; and every way a file can be wrong is an Error at the
// [[light]] table that names the file and says what is wrong and what is accepted. The bad files
// are written to a scratch directory.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "lights_test_util.h"
#include "voxray/shading/lights/make_path_lights.h"

using namespace voxray;
using namespace voxray::lights_test;

namespace {

const SourceLoc kLoc{"scene.toml", 12, 3};

// A w x h RGB image of `value` everywhere but texel (bx, by), channel bc, which gets `bad`.
std::vector<float> image(int w, int h, float value, int bx = -1, int by = -1, int bc = 0, float bad = 0.f) {
    std::vector<float> px(size_t(w * h * 3), value);
    if (bx >= 0) px[size_t((by * w + bx) * 3 + bc)] = bad;
    return px;
}

// The message of the Error that loading `path` throws, or "" (a test failure) if none.
std::string load_error(const std::string& path) {
    try {
        load_environment_map(path, kLoc);
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 12);
        std::printf("[ message ] %s\n", e.what());
        return e.what();
    }
    ADD_FAILURE() << path << " loaded without an error";
    return "";
}

void expect_contains(const std::string& message, const std::vector<std::string>& parts) {
    for (const std::string& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

}  // namespace

TEST(EnvironmentLoad, FloatExrIsReadLinearRowZeroOnTop) {
    ScratchDir dir;
    const std::string path = dir.file("sky.exr");
    std::vector<float> px = image(8, 4, 0.5f);
    px[0] = 7.25f;                     // texel (0, 0): the top-left
    px[size_t((3 * 8 + 5) * 3 + 2)] = 1e4f;  // texel (5, 3), blue: bright HDR values survive
    write_float_image(path, 8, 4, px);
    const auto map = load_environment_map(path, kLoc);
    ASSERT_EQ(map->width(), 8);
    ASSERT_EQ(map->height(), 4);
    EXPECT_EQ(map->texel(0, 0).x, 7.25f);
    EXPECT_EQ(map->texel(5, 3).z, 1e4f);
    EXPECT_EQ(map->texel(1, 1), Vec3f(0.5f));
    // Top-left texel: u in [0, 1/8), the top row: looking up, towards -x (u = 0 is the seam).
    EXPECT_EQ(map->radiance(glm::normalize(Vec3f(-1, 0.05f, 3))).x, 7.25f);
}

TEST(EnvironmentLoad, EightBitIsSrgbDecodedAndGreyBecomesRgb) {
    ScratchDir dir;
    const std::string png = dir.file("sky.png");
    write_float_image(png, 8, 4, image(8, 4, 128.f / 255.f), 3, OIIO::TypeDesc::UINT8);
    const auto map = load_environment_map(png, kLoc);
    EXPECT_NEAR(map->texel(2, 2).y, 0.2158605f, 1e-5);  // sRGB 128 -> linear
    const std::string grey = dir.file("grey.exr");
    write_float_image(grey, 8, 4, std::vector<float>(32, 0.75f), 1);
    EXPECT_EQ(load_environment_map(grey, kLoc)->texel(3, 1), Vec3f(0.75f));
    const std::string hdr = dir.file("sky.hdr");
    write_float_image(hdr, 8, 4, image(8, 4, 3.f));
    EXPECT_NEAR(load_environment_map(hdr, kLoc)->texel(4, 2).x, 3.f, 0.03f);  // RGBE: ~1 % steps
}

TEST(EnvironmentLoad, EveryBadFileIsAnErrorAtTheLight) {
    ScratchDir dir;
    const std::string loc = "scene.toml:12:3: ";

    const std::string wide = dir.file("wide.exr");
    write_float_image(wide, 30, 20, image(30, 20, 1.f));
    expect_contains(load_error(wide), {loc, wide, "is 30x20", "twice as wide as it is tall"});

    const std::string nan = dir.file("nan.exr");
    write_float_image(nan, 8, 4, image(8, 4, 1.f, 3, 1, 1, std::nanf("")));
    expect_contains(load_error(nan), {loc, nan, "NaN", "channel G", "texel (3, 1)", "finite and >= 0"});

    const std::string inf = dir.file("inf.exr");
    write_float_image(inf, 8, 4, image(8, 4, 1.f, 0, 3, 2, kInfinity));
    expect_contains(load_error(inf), {loc, "+Inf", "channel B", "texel (0, 3)"});

    const std::string negative = dir.file("negative.exr");
    write_float_image(negative, 8, 4, image(8, 4, 1.f, 5, 2, 0, -0.5f));
    expect_contains(load_error(negative), {loc, negative, "-0.5", "channel R", "texel (5, 2)"});

    const std::string black = dir.file("black.exr");
    write_float_image(black, 8, 4, image(8, 4, 0.f));
    expect_contains(load_error(black), {loc, black, "black everywhere"});

    const std::string text = dir.file("notes.exr");
    std::ofstream(text) << "this is not an image\n";
    expect_contains(load_error(text), {loc, text, "not an image OpenImageIO can read", "EXR or HDR"});

    const std::string missing = dir.file("nowhere.exr");
    expect_contains(load_error(missing), {loc, missing, "does not exist", "EXR or HDR"});

    expect_contains(load_error(dir.file("")), {loc, "is a directory"});

    // A header asking for more texels than a render needs is refused before anything is
    // allocated from it (a 400000 x 200000 RGBE header with no pixels behind it).
    const std::string huge = dir.file("huge.hdr");
    std::ofstream(huge, std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 200000 +X 400000\n" << std::string(16, '\0');
    expect_contains(load_error(huge), {loc, huge, "is 400000x200000", "up to 8192x4096"});
}

TEST(EnvironmentLoad, MakePathLightsLoadsEachMapOnce) {
    ScratchDir dir;
    const std::string path = dir.file("sky.exr");
    write_float_image(path, 8, 4, image(8, 4, 0.5f));
    Light env;
    env.type = LightType::environment;
    env.file = path;
    env.intensity = 2.f;
    env.loc = kLoc;
    EnvironmentMapCache cache;
    const auto a = make_path_lights({env}, Vec3f(0, 0, -1), &cache);
    const auto b = make_path_lights({env}, Vec3f(0, 0, -1), &cache);
    EXPECT_EQ(cache.size(), 1u);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].get<EnvironmentLight>()->map(), b[0].get<EnvironmentLight>()->map());
    EXPECT_NEAR(a[0].emitted(Vec3f(0.f), Vec3f(0, 0, 1)).x, 1.f, 1e-6);  // 2 x 0.5
    // The ray caster's ambient reading of the same light: 2 x the map's mean, from the cache.
    EXPECT_NEAR(ambient_radiance(env, cache).x, 1.f, 1e-6);
    EXPECT_EQ(cache.size(), 1u);
    Light ambient;
    ambient.type = LightType::ambient;
    ambient.intensity = 0.3f;
    EXPECT_EQ(ambient_radiance(ambient, cache), Vec3f(0.3f));
    EXPECT_EQ(ambient_radiance(Light{}, cache), Vec3f(0.f));
    // A bad map fails at its light's table.
    Light bad = env;
    bad.file = dir.file("missing.hdr");
    bad.loc = SourceLoc{"scene.toml", 30, 1};
    try {
        make_path_lights({bad}, Vec3f(0, 0, -1));
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        expect_contains(e.what(), {"scene.toml:30:1", "missing.hdr", "does not exist"});
    }
}
