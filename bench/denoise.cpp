// bench/denoise: the feature-guided denoiser ([[post]] filter = "denoise", post/denoise_atrous.h)
// in ms per megapixel, as apply_post runs it on a film, for 3, 5 and 7 a-trous iterations, with
// the variance AOV given and without it (estimated from the neighbourhood), on 1 and 2 threads;
// best of REPEATS runs.
//   denoise [WIDTH HEIGHT [REPEATS]]     (default 1024 768 5)
// The film is noise with piecewise-constant features (64-pixel tiles of albedo and normal), so
// the edge-stopping weights see both flat areas and edges.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include <tbb/global_control.h>

#include "best_post_seconds.h"
#include "voxray/post/apply_post.h"

using namespace voxray;

namespace {

Film feature_film(int w, int h, bool variance) {
    AovSet aovs;
    aovs.albedo = aovs.feature_normal = true;
    aovs.variance = variance;
    Film f(w, h, aovs);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = f.pixel_index(x, y);
            const int tile = (x / 64 + y / 64) % 3;
            f.albedo[i] = Vec3f(0.2f + 0.3f * float(tile));
            f.feature_normal[i] = glm::normalize(Vec3f(0.3f * float(tile), 0.f, 1.f));
            f.rgba[i] = Vec4f(f.albedo[i] * (0.5f + u(rng)), 1.f);
            if (variance) f.variance[i] = Vec3f(1.f / 12.f / 16.f);
        }
    return f;
}

double best_seconds(const Film& source, const PostStep& step, int repeats) {
    return bench::best_post_seconds(source, step, repeats);
}

}  // namespace

int main(int argc, char** argv) {
    const int w = argc > 2 ? std::atoi(argv[1]) : 1024, h = argc > 2 ? std::atoi(argv[2]) : 768;
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    const double mpix = double(w) * double(h) * 1e-6;
    std::printf("bench/denoise: %dx%d film (%.3f Mpixel), best of %d runs, %u hardware threads\n", w, h, mpix, repeats,
                std::thread::hardware_concurrency());
    double load[1] = {0};
    if (getloadavg(load, 1) == 1) std::printf("  load average %.2f when started (figures are noisier above the core count)\n", load[0]);
    const Film with_variance = feature_film(w, h, true), without_variance = feature_film(w, h, false);
    for (int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
        for (int iterations : {3, 5, 7}) {
            PostStep s;
            s.kind = PostStep::Kind::denoise;
            s.space = PostStep::Space::linear;
            s.denoise.iterations = iterations;
            std::printf("  %d thread%s, %d iterations: %8.1f ms/Mpixel with the variance AOV, %8.1f without\n", threads,
                        threads == 1 ? " " : "s", iterations, best_seconds(with_variance, s, repeats) * 1e3 / mpix,
                        best_seconds(without_variance, s, repeats) * 1e3 / mpix);
        }
    }
    return 0;
}
