// bench/post: the cost of each post-render step (seed 002 §3) per megapixel, for every kernel
// size, as apply_post runs it on a film (ImageBufAlgo, all cores), best of REPEATS runs. Seed 002's Table 1 gives the
// same thing as GPU frame rates; this is the CPU figure.
//   post [WIDTH HEIGHT [REPEATS]]     (default 1024 768 9, the seed's middle resolution)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "best_post_seconds.h"
#include "voxray/post/apply_post.h"

using namespace voxray;

namespace {

// Uniform noise: no flat areas, so no filter meets an easy case.
Film noise_film(int w, int h) {
    Film f(w, h, AovSet{});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (Vec4f& p : f.rgba) p = Vec4f(u(rng), u(rng), u(rng), 1.f);
    return f;
}

double best_seconds(const Film& source, const PostStep& step, int repeats) {
    return bench::best_post_seconds(source, step, repeats);
}

struct Case {
    const char* name;
    PostStep step;
};

PostStep make(PostStep::Kind kind) {
    PostStep s;
    s.kind = kind;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    const int w = argc > 2 ? std::atoi(argv[1]) : 1024, h = argc > 2 ? std::atoi(argv[2]) : 768;
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 9;
    int oiio_threads = 0;
    OIIO::getattribute("threads", oiio_threads);
    std::printf("bench/post: %dx%d noise film (%.3f Mpixel), best of %d runs, display space unless said, "
                "OIIO %s with %d threads (%u hardware)\n",
                w, h, double(w) * h * 1e-6, repeats, OIIO_VERSION_STRING, oiio_threads, std::thread::hardware_concurrency());
    double load[1] = {0};
    if (getloadavg(load, 1) == 1) std::printf("  load average %.2f when started (figures are noisier above the core count)\n", load[0]);
    const Film source = noise_film(w, h);
    const double mpix = double(w) * double(h) * 1e-6;

    PostStep bc = make(PostStep::Kind::brightness_contrast);
    bc.brightness = 0.1;
    bc.contrast = 1.5;
    PostStep bc_linear = bc;
    bc_linear.space = PostStep::Space::linear;
    std::printf("  %-22s %9.2f ms/Mpixel\n", "brightness_contrast", best_seconds(source, bc, repeats) * 1e3 / mpix);
    std::printf("  %-22s %9.2f ms/Mpixel  (no sRGB encode/decode)\n", "brightness_contrast lin",
                best_seconds(source, bc_linear, repeats) * 1e3 / mpix);

    PostStep gauss = make(PostStep::Kind::smooth);
    gauss.smooth = PostStep::SmoothKernel::binomial;
    PostStep laplacian = make(PostStep::Kind::edges);
    laplacian.edges = PostStep::EdgeMethod::laplacian;
    const std::vector<Case> cases = {
        {"smooth box", make(PostStep::Kind::smooth)}, {"smooth gaussian", gauss},
        {"sharpen", make(PostStep::Kind::sharpen)},   {"edges sobel", make(PostStep::Kind::edges)},
        {"edges laplacian", laplacian},               {"emboss", make(PostStep::Kind::emboss)},
        {"median", make(PostStep::Kind::median)},
    };
    std::printf("  %-22s %12s %12s %12s   (ms/Mpixel)\n", "filter", "3x3", "5x5", "7x7");
    for (const Case& c : cases) {
        std::printf("  %-22s", c.name);
        for (int size : {3, 5, 7}) {
            PostStep s = c.step;
            s.size = size;
            std::printf(" %12.2f", best_seconds(source, s, repeats) * 1e3 / mpix);
        }
        std::printf("\n");
    }
    return 0;
}
