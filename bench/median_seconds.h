// What the render benchmarks share: the median wall time of rendering one scene `frames` times.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "voxray/integrator/render.h"

namespace voxray::bench {

// threads: 0 = all cores.
inline double median_render_seconds(const RenderScene& scene, Film& film, int frames, int threads = 0) {
    std::vector<double> t;
    for (int i = 0; i < frames; ++i) {
        RenderOptions o;
        o.quiet = true;
        o.threads = threads;
        const auto t0 = std::chrono::steady_clock::now();
        render(scene, film, o);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace voxray::bench
