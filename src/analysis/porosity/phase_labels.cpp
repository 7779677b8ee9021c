// label_phase: runs per row in parallel, union-find over runs, components in scan order.
#include "voxray/analysis/porosity/phase_labels.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "voxray/core/error.h"
#include "voxray/core/union_find.h"
#include "voxray/volume/volume.h"

namespace voxray {

namespace {

// Calls emit(x0, x1) for every run of row (j, k) in the phase.
template <class T, class Emit>
void row_runs(const T* row, int nx, float threshold, Phase phase, Emit&& emit) {
    int x = 0;
    while (x < nx) {
        while (x < nx && !in_phase(float(row[x]), threshold, phase)) ++x;
        if (x == nx) break;
        const int x0 = x;
        while (x < nx && in_phase(float(row[x]), threshold, phase)) ++x;
        emit(x0, x);
    }
}

// Unites the runs of two rows that share a face (overlapping x ranges).
void unite_rows(const PhaseLabels& l, size_t a, size_t b, UnionFind& sets) {
    size_t p = l.row_begin[a], pe = l.row_begin[a + 1], q = l.row_begin[b], qe = l.row_begin[b + 1];
    while (p < pe && q < qe) {
        const PhaseRun &u = l.runs[p], &v = l.runs[q];
        if (u.x0 < v.x1 && v.x0 < u.x1) sets.unite(uint32_t(p), uint32_t(q));
        if (u.x1 < v.x1) ++p;
        else ++q;
    }
}

}  // namespace

void PhaseLabels::fill_row(int j, int k, uint32_t* row) const {
    std::fill(row, row + dims.x, kNoComponent);
    const size_t r = size_t(j) + size_t(dims.y) * size_t(k);
    for (uint64_t n = row_begin[r]; n < row_begin[r + 1]; ++n)
        std::fill(row + runs[n].x0, row + runs[n].x1, runs[n].component);
}

PhaseLabels label_phase(const Volume& volume, float threshold, Phase phase) {
    PhaseLabels l;
    l.dims = volume.dims();
    l.phase = phase;
    l.threshold = threshold;
    const Vec3i d = l.dims;
    const size_t rows = size_t(d.y) * size_t(d.z);
    l.row_begin.assign(rows + 1, 0);
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* data = volume.data<T>();
        tbb::parallel_for(size_t(0), rows, [&](size_t r) {
            uint64_t n = 0;
            row_runs(data + r * size_t(d.x), d.x, threshold, phase, [&](int, int) { ++n; });
            l.row_begin[r + 1] = n;
        });
        for (size_t r = 0; r < rows; ++r) l.row_begin[r + 1] += l.row_begin[r];
        if (l.row_begin.back() >= kNoComponent) throw Error("porosity: more than 2^32 runs of one phase; crop the volume");
        l.runs.resize(l.row_begin.back());
        tbb::parallel_for(size_t(0), rows, [&](size_t r) {
            uint64_t n = l.row_begin[r];
            row_runs(data + r * size_t(d.x), d.x, threshold, phase, [&](int x0, int x1) { l.runs[n++] = {x0, x1, 0}; });
        });
    });

    UnionFind sets(l.runs.size());
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j) {
            const size_t r = size_t(j) + size_t(d.y) * size_t(k);
            if (j > 0) unite_rows(l, r, r - 1, sets);
            if (k > 0) unite_rows(l, r, r - size_t(d.y), sets);
        }
    // A set's root is its first run (UnionFind keeps the smallest member), so numbering the
    // roots in run order numbers the components in scan order.
    std::vector<uint32_t> id_of_root(l.runs.size(), kNoComponent);
    for (size_t n = 0; n < l.runs.size(); ++n) {
        const uint32_t root = sets.find(uint32_t(n));
        if (root == n) {
            id_of_root[n] = uint32_t(l.voxels.size());
            l.voxels.push_back(0);
            l.touches_boundary.push_back(0);
            l.lo.push_back(Vec3i(std::numeric_limits<int>::max()));
            l.hi.push_back(Vec3i(std::numeric_limits<int>::min()));
        }
        l.runs[n].component = id_of_root[root];
    }
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j) {
            const size_t r = size_t(j) + size_t(d.y) * size_t(k);
            for (uint64_t n = l.row_begin[r]; n < l.row_begin[r + 1]; ++n) {
                const PhaseRun& run = l.runs[n];
                const uint32_t c = run.component;
                l.voxels[c] += uint64_t(run.x1 - run.x0);
                l.lo[c] = glm::min(l.lo[c], Vec3i(run.x0, j, k));
                l.hi[c] = glm::max(l.hi[c], Vec3i(run.x1 - 1, j, k));
                if (run.x0 == 0 || run.x1 == d.x || j == 0 || j == d.y - 1 || k == 0 || k == d.z - 1) l.touches_boundary[c] = 1;
            }
        }
    return l;
}

}  // namespace voxray
