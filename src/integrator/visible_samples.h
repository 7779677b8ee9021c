// The visible samples of a value batch, appended to the DVR's queue of samples waiting for their
// shading (DvrMarcher::VisibleQueue) with SIMD compress-stores, where appending them one by one
// took a store per array and sample. With trilinear reconstruction and an opacity table, one
// fused kernel goes from the batch's points to the queue: the values and opacities stay in
// registers, where three kernel calls stored and reloaded them. Kernels:
// integrator/simd/visible_samples.cpp.
#pragma once

#include <cstdint>

#include "voxray/classify/opacity_table.h"
#include "voxray/volume/trilinear_batch.h"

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

// Appends the samples i in [first, n) of `in` with a[i] > 0 to `out` from position `at` on, in
// order, and returns the position after the last one. `first` is a multiple of the SIMD width;
// `in` holds whole vectors (n rounded up to it, at most 16 lanes); `out` has room for at + 16
// entries: the stores are whole vectors.
int append_visible(const BatchLanes& in, int first, int n, const QueueLanes& out, int at);

// The points of a value batch.
struct PointLanes {
    const float *x, *y, *z, *t;
};

// What classify_and_append did.
struct ClassifiedLanes {
    int end;             // the queue position after the last sample appended
    int first_left;      // lanes [first_left, n) were not appended (n: none)
    uint32_t uncovered;  // bit i: the table does not cover lane i; only lanes from first_left on
};

// The trilinear values f of the points p[0..n) (TrilinearBatch), their step-corrected opacities
// a from `table` (OpacityTable::lookup), and the visible samples appended to `out` from `at` as
// append_visible does, vector by vector, until a vector holds a lane the table does not cover:
// from that vector on the caller asks the classifier for those lanes (f and a are written for
// every lane, 0 in a where uncovered) and appends the rest with append_visible from first_left.
// p, f and a hold whole vectors, as for append_visible.
ClassifiedLanes classify_and_append(const TrilinearBatch::Grid& grid, const OpacityTable::View& table, const PointLanes& p,
                                    int n, float* f, float* a, const QueueLanes& out, int at);

}  // namespace voxray
