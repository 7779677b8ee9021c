// Interrupt and resume (integrator/progressive.h, resume_file.h): a render continued from its
// state -- in memory and through the EXR's resume part -- equals, bit for bit, one run to the
// same samples, uniform and adaptive, AOVs included; a file from another scene is refused
// naming what differs; a foreign, display-only or truncated file is refused; checkpoints come
// after whole passes with the state so far.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "path_test_util.h"
#include "voxray/film/image_output.h"
#include "voxray/integrator/progressive.h"
#include "voxray/integrator/resume_file.h"
#include "voxray/scene/scene_fingerprint.h"

using namespace voxray;
using namespace voxray::test_path;

namespace {

std::string source(const std::string& rel) { return std::string(VOXRAY_SOURCE_DIR) + "/" + rel; }

std::string temp_file(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return (std::filesystem::temp_directory_path() /
            ("voxray_resume_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

AovSet all_aovs() {
    AovSet a;
    a.depth = a.normal = a.object_id = true;
    a.albedo = a.feature_normal = a.variance = true;  // the denoiser's features: sums kept in the state too
    return a;
}
const AovSet kAovs = all_aovs();

struct Rendered {
    Film film{32, 32, kAovs};
    RenderStats stats;
};

const char* kScene = "tests/data/path/heterogeneous.toml";

// The heterogeneous test scene (32^2) to `spp` samples, continuing `state` when it has passes.
Rendered render_to(int spp, ProgressiveState& state, RenderBudget budget = {}) {
    const PathRig rig(load_scene_file(source(kScene), {"film.spp=" + std::to_string(spp)}));
    Rendered r;
    RenderOptions o;
    o.quiet = true;
    o.budget = budget;
    o.progressive_state = &state;
    r.stats = render(rig.scene, r.film, o);
    return r;
}

void expect_bit_equal(const Film& a, const Film& b) {
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) differ += std::memcmp(&a.rgba[i], &b.rgba[i], sizeof(Vec4f)) != 0;
    EXPECT_EQ(differ, 0u) << "pixels whose colour differs in some bit";
    EXPECT_EQ(a.pack_aovs(), b.pack_aovs()) << "the AOVs differ";
    auto same_bits = [](const std::vector<Vec3f>& x, const std::vector<Vec3f>& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(Vec3f)) == 0;
    };
    EXPECT_FALSE(a.albedo.empty());
    EXPECT_TRUE(same_bits(a.albedo, b.albedo)) << "the albedo feature differs";
    EXPECT_TRUE(same_bits(a.feature_normal, b.feature_normal)) << "the normal feature differs";
    EXPECT_TRUE(same_bits(a.variance, b.variance)) << "the variance AOV differs";
}

}  // namespace

TEST(Resume, ContinuedRenderEqualsOneRunBitForBit) {
    ProgressiveState one_run, split;
    const Rendered full = render_to(24, one_run);
    render_to(8, split);
    EXPECT_EQ(split.passes, 2);
    const Rendered rest = render_to(24, split);
    EXPECT_EQ(split.passes, 6);
    EXPECT_EQ(rest.stats.passes.front().pass, 3) << "the continued run starts at the third pass";
    expect_bit_equal(full.film, rest.film);
    EXPECT_EQ(full.stats.error_estimate, rest.stats.error_estimate);
}

TEST(Resume, AShortLastPassContinuesFromItsOwnSampleCount) {
    // 10 spp in passes of 4 ends with a pass of 2; continued to 16, every pixel takes samples
    // 10..15 next (not 12..15: the state keeps its sample count, not passes x 4). Bit equality
    // with one run holds only for whole passes (the halves group the samples differently);
    // the colour agrees to float rounding.
    ProgressiveState one_run, split;
    const Rendered full = render_to(16, one_run);
    render_to(10, split);
    EXPECT_EQ(split.passes, 3);
    EXPECT_EQ(split.spp, 10);
    const Rendered rest = render_to(16, split);
    EXPECT_EQ(split.spp, 16);
    for (size_t i = 0; i < split.halves.pixels(); ++i) ASSERT_EQ(split.halves.samples(i), 16) << "pixel " << i;
    float worst = 0.f;
    for (size_t i = 0; i < full.film.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(full.film.rgba[i][c] - rest.film.rgba[i][c]) / std::max(1e-3f, full.film.rgba[i][c]));
    std::printf("continued from a short pass: largest relative difference from one run %.2e\n", worst);
    EXPECT_LT(worst, 1e-5f);
}

TEST(Resume, ThroughTheExrFileBitForBit) {
    const PathRig rig(load_scene_file(source(kScene)));
    const SceneFingerprint fp = scene_fingerprint(rig.scene);
    ProgressiveState one_run, split;
    const Rendered full = render_to(20, one_run);
    const Rendered first = render_to(12, split);
    const std::string path = temp_file("state.exr");
    const ExrDataPart part = resume_part(split, fp);
    OutputOptions o;
    o.exr_half = false;
    o.exr_data_part = &part;
    o.exr_attributes = resume_summary(split, first.stats.error_estimate, false);
    write_image(first.film, path, o);
    ProgressiveState read = read_resume_state(path, fp, 32, 32, first.film.aov_words(), true);
    EXPECT_EQ(read.passes, 3);
    EXPECT_EQ(read.spp, 12);
    EXPECT_EQ(read.seconds, split.seconds);
    const Rendered rest = render_to(20, read);
    expect_bit_equal(full.film, rest.film);
    std::filesystem::remove(path);
}

TEST(Resume, AdaptiveContinuesBitForBit) {
    // Adaptive to a target, capped at 48 spp in one run, or at 16 then continued to 48: the same
    // pixels stop after the same passes, so the images agree in every bit.
    RenderBudget b;
    b.noise = 0.05;
    b.adaptive = true;
    b.min_spp = 8;
    ProgressiveState one_run, split;
    const Rendered full = render_to(48, one_run, b);
    render_to(16, split, b);
    const size_t active_at_16 = size_t(std::count(split.active.begin(), split.active.end(), uint8_t(1)));
    EXPECT_GT(active_at_16, 0u) << "the test needs pixels still active at the split";
    EXPECT_LT(active_at_16, split.active.size()) << "and some stopped";
    const Rendered rest = render_to(48, split, b);
    expect_bit_equal(full.film, rest.film);
    EXPECT_EQ(one_run.next_sample, split.next_sample);
}

TEST(Resume, AnotherSceneIsRefusedNamingWhatDiffers) {
    const PathRig rig(load_scene_file(source(kScene)));
    const PathRig moved(load_scene_file(source(kScene), {"camera.fov=31", "film.spp=999"}));
    ProgressiveState st;
    const Rendered r = render_to(8, st);
    const std::string path = temp_file("state.exr");
    const ExrDataPart part = resume_part(st, scene_fingerprint(rig.scene));
    OutputOptions o;
    o.exr_half = false;
    o.exr_data_part = &part;
    write_image(r.film, path, o);
    try {
        read_resume_state(path, scene_fingerprint(moved.scene), 32, 32, r.film.aov_words(), true);
        FAIL() << "a state from another scene was read";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("another scene: [camera] differs"), std::string::npos) << m;
        EXPECT_EQ(m.find("[film]"), std::string::npos) << "film.spp is a budget, not the scene: " << m;
    }
    // Changing the data the scene holds is named as such.
    PathRig edited(load_scene_file(source(kScene)));
    ASSERT_FALSE(edited.scene.volumes.empty());
    edited.scene.volumes[0].volume.bytes()[0] ^= std::byte{1};
    EXPECT_EQ(fingerprint_differences(scene_fingerprint(rig.scene), scene_fingerprint(edited.scene)),
              "data of [[volume]] #1 differs");
    std::filesystem::remove(path);
}

TEST(Resume, ForeignTruncatedAndMissingFilesAreRefused) {
    const PathRig rig(load_scene_file(source(kScene)));
    const SceneFingerprint fp = scene_fingerprint(rig.scene);
    ProgressiveState st;
    const Rendered r = render_to(8, st);
    auto message = [&](const std::string& path) {
        try {
            read_resume_state(path, fp, 32, 32, r.film.aov_words(), true);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string plain = temp_file("plain.exr"), cut = temp_file("cut.exr"), good = temp_file("good.exr");
    write_image(r.film, plain, OutputOptions{});
    EXPECT_NE(message(plain).find("has no voxray resume state"), std::string::npos) << message(plain);
    const ExrDataPart part = resume_part(st, fp);
    OutputOptions o;
    o.exr_half = false;
    o.exr_data_part = &part;
    write_image(r.film, good, o);
    {
        std::ifstream in(good, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() * 2 / 3));
    }
    const std::string m = message(cut);
    EXPECT_NE(m.find(cut), std::string::npos) << m;
    EXPECT_EQ(m.find("(no error)"), std::string::npos) << m;
    EXPECT_NE(message(temp_file("missing.exr")).find("cannot read it"), std::string::npos);
    // Another size, and a render with other AOVs.
    EXPECT_NE([&] {
        try {
            read_resume_state(good, fp, 16, 32, r.film.aov_words(), true);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    }().find("32x32, the render 16x32"),
              std::string::npos);
    for (const std::string& p : {plain, cut, good}) std::filesystem::remove(p);
}

TEST(Resume, CheckpointsComeAfterWholePassesWithTheStateSoFar) {
    ProgressiveState st;
    std::vector<int> saved;
    Film film(32, 32, kAovs);
    RenderOptions o;
    o.quiet = true;
    o.progressive_state = &st;
    o.checkpoint_seconds = 1e-9;  // after every pass
    o.checkpoint = [&](const ProgressiveState& s) {
        saved.push_back(s.passes);
        EXPECT_EQ(s.halves.samples(0), s.spp);
    };
    const PathRig rig(load_scene_file(source(kScene), {"film.spp=16"}));
    render(rig.scene, film, o);
    // Not after the last pass: the finished render is written instead.
    EXPECT_EQ(saved, (std::vector<int>{1, 2, 3}));
}
