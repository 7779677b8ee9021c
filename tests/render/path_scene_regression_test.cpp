// Noise-aware regression of the path-traced example scenes against converged references
// (reference/<scene>.exr, 1024 samples per pixel; reference/README.md).
//
// A path-traced render is an estimate, so it is compared with its noise in view (STYLE habit 11,
// Mitsuba's test_renders): the test traces 16 samples of every pixel, takes their mean m and
// sample variance s^2, and forms z = (m - ref) / sqrt(s^2/16 + s^2/1024) per pixel and channel.
// An unbiased renderer gives |z| of median 0.67 (a normal deviate); the test passes when the
// median |z| over the channels that have noise is at most 1 and the image means, every channel
// clamped at 4 x the reference's 99th percentile, agree within 1 % (3 % for path-head, below) -- robust to the rare bright
// paths (a sun glint) that make a per-pixel variance or an image mean from 16 samples unreliable. On failure it writes the
// render, and |z| as an image, beside the test binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "image_compare.h"
#include "voxray/camera/camera.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;
namespace fs = std::filesystem;

namespace {

struct PathSceneCase {
    const char* scene;
    bool needs_shared_data;
    // The image means' tolerance. path-head's light reaches the inside of its resin print only
    // through refraction, found by BSDF sampling: its image mean is heavy-tailed (two 256-sample
    // renders of different seeds differ by 1.5 %), so it gets 3 %.
    double mean_tolerance = 0.01;
};

const PathSceneCase kPathScenes[] = {{"path-head.toml", false, 0.03}, {"cranium-path.toml", true}, {"cranium-print.toml", true}};

constexpr int kSpp = 16;
constexpr double kReferenceSpp = 1024.0;

[[maybe_unused]] void PrintTo(const PathSceneCase& c, std::ostream* os) { *os << c.scene; }

class PathSceneRegression : public ::testing::TestWithParam<PathSceneCase> {};

}  // namespace

TEST_P(PathSceneRegression, MatchesConvergedReferenceWithinItsNoise) {
    const PathSceneCase& c = GetParam();
    const std::string source = VOXRAY_SOURCE_DIR;
    const std::string stem = fs::path(c.scene).stem().string();
    const std::string ref_path = source + "/reference/" + stem + ".exr";
    if (c.needs_shared_data && !fs::exists(source + "/../shared/data"))
        GTEST_SKIP() << c.scene << " needs ../shared/data, which is not here";
    ASSERT_TRUE(fs::exists(ref_path)) << "missing reference " << ref_path << " (scripts/make-references.sh)";
    const test_images::LinearImage ref = test_images::read_exr(ref_path);

    // Another seed than the reference's (1), so the samples are independent of it.
    const SceneDesc desc = load_scene_file(source + "/scenes/" + c.scene,
                                           {"film.width=" + std::to_string(ref.width), "film.height=" + std::to_string(ref.height),
                                            "film.seed=99"});
    const RenderScene scene = build_scene(desc);
    const Camera camera(scene.camera, ref.width, ref.height);
    const auto integrator = make_integrator(scene, camera);

    std::vector<double> abs_z;  // over the pixel channels that have noise
    int channels = 0;
    std::vector<float> got_values, ref_values;  // every channel, for the clamped means
    test_images::LinearImage got{ref.width, ref.height, std::vector<Vec4f>(ref.rgba.size())};
    test_images::LinearImage zimg = got;
    SampleCounters counters;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            glm::dvec3 sum(0.0), sum2(0.0);
            for (int s = 0; s < kSpp; ++s) {
                const glm::dvec3 v(Vec3f(render_pixel_sample(scene, camera, *integrator, x, y, s, counters).rgba));
                sum += v;
                sum2 += v * v;
            }
            const glm::dvec3 m = sum / double(kSpp);
            const glm::dvec3 var = glm::max(sum2 / double(kSpp) - m * m, glm::dvec3(0.0)) * (kSpp / (kSpp - 1.0));
            const size_t i = size_t(y) * size_t(ref.width) + size_t(x);
            const glm::dvec3 r(Vec3f(ref.rgba[i]));
            Vec3f z(0.f);
            for (int ch = 0; ch < 3; ++ch) {
                const double se = std::sqrt(var[ch] / kSpp + var[ch] / kReferenceSpp);
                // A channel without noise in 16 samples (the sky seen directly) says nothing of
                // the estimator: the reference there may still have caught an edge.
                if (se > 0.0) {
                    z[ch] = float(std::abs(m[ch] - r[ch]) / se);
                    abs_z.push_back(z[ch]);
                }
            }
            channels += 3;
            got.rgba[i] = Vec4f(Vec3f(m), 1.f);
            zimg.rgba[i] = Vec4f(z, 1.f);
            for (int ch = 0; ch < 3; ++ch) got_values.push_back(float(m[ch])), ref_values.push_back(float(r[ch]));
        }
    ASSERT_GT(abs_z.size(), size_t(channels / 10)) << "too few noisy pixels to judge";
    std::nth_element(abs_z.begin(), abs_z.begin() + abs_z.size() / 2, abs_z.end());
    const double median_z = abs_z[abs_z.size() / 2];
    // The image means with every channel clamped at 4 x the reference's 99th percentile: a sun
    // glint on glossy resin is a rare path of enormous value, which a 16-sample mean mostly
    // misses and a 1024-sample one may hold once; clamped, both means measure the rest.
    std::vector<float> sorted = ref_values;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 99 / 100, sorted.end());
    const double cap = 4.0 * sorted[sorted.size() * 99 / 100];
    double mean_got = 0.0, mean_ref = 0.0;
    for (size_t i = 0; i < got_values.size(); ++i) mean_got += std::min<double>(got_values[i], cap), mean_ref += std::min<double>(ref_values[i], cap);
    const double mean_ratio = mean_got / mean_ref;
    const bool ok = median_z <= 1.0 && std::abs(mean_ratio - 1.0) <= c.mean_tolerance;
    if (!ok) {
        test_images::write_exr(got, stem + ".rendered.exr");
        test_images::write_exr(zimg, stem + ".z.exr");
    }
    EXPECT_TRUE(ok) << c.scene << ": median |z| " << median_z << " (unbiased: 0.67; tolerance 1), image mean ratio "
                    << mean_ratio << " (tolerance 1 +- " << c.mean_tolerance << ", values clamped at " << cap << "); wrote " << stem << ".rendered.exr and " << stem
                    << ".z.exr in " << fs::current_path().string();
    std::printf("%s: median |z| %.3f over %zu noisy channels, clamped image mean ratio %.5f, %d spp against %g\n", c.scene,
                median_z, abs_z.size(), mean_ratio, kSpp, kReferenceSpp);
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, PathSceneRegression, ::testing::ValuesIn(kPathScenes), [](const auto& info) {
    std::string n = fs::path(info.param.scene).stem().string();
    for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
});
