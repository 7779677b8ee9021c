// The visible samples of a value batch, appended to the DVR's queue of samples waiting for their
// shading (DvrMarcher::VisibleQueue) with SIMD compress-stores, where appending them one by one
// took a store per array and sample. Kernel: integrator/simd/visible_samples.cpp.
#pragma once

#include <cstdint>

namespace voxray {

// A value batch: its points, ray parameters, values and step-corrected opacities.
struct BatchLanes {
    const float *x, *y, *z, *t, *f, *a;
};

// Where the visible samples go: one array per quantity, and each one's place in the batch.
struct QueueLanes {
    float *x, *y, *z, *t, *f, *a;
    int32_t* index;
};

// Appends the samples i < n of `in` with a[i] > 0 to `out` from position `at` on, in order, and
// returns the position after the last one. `in` holds whole vectors (n rounded up to the SIMD
// width, at most 16 lanes); `out` has room for at + 16 entries: the stores are whole vectors.
int append_visible(const BatchLanes& in, int n, const QueueLanes& out, int at);

}  // namespace voxray
