// What the post benchmarks share: the fastest of `repeats` runs of one post step on a copy of a
// film (load from other processes only ever adds time).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "voxray/post/apply_post.h"

namespace voxray::bench {

inline double best_post_seconds(const Film& source, const PostStep& step, int repeats) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        Film f = source;  // copied outside the timed part
        const auto t0 = std::chrono::steady_clock::now();
        apply_post({step}, f);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return *std::min_element(t.begin(), t.end());
}

}  // namespace voxray::bench
