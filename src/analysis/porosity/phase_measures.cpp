// measure_components: one pass over the lattice cells, z slabs in fixed chunks (see the header).
#include "voxray/analysis/porosity/phase_measures.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/volume/volume.h"

namespace voxray {

namespace {

constexpr int kMaxSub = 16;

// The 4 taps (samples i-1 .. i+2) of sub-sample s of a cell along one axis, at t = (s + shift) / S.
struct AxisWeights {
    float w[kMaxSub][4];
    double t[kMaxSub];
};

void axis_weights(Reconstruction r, int S, double shift, AxisWeights& a) {
    for (int s = 0; s < S; ++s) {
        const double t = (s + shift) / S;
        a.t[s] = t;
        float* w = a.w[s];
        if (r == Reconstruction::trilinear) {
            w[0] = 0.f, w[1] = float(1 - t), w[2] = float(t), w[3] = 0.f;
        } else {  // Catmull-Rom, as reconstruction_filters.h
            const double t2 = t * t, t3 = t2 * t;
            w[0] = float(0.5 * (-t3 + 2 * t2 - t));
            w[1] = float(0.5 * (3 * t3 - 5 * t2 + 2));
            w[2] = float(0.5 * (-3 * t3 + 4 * t2 + t));
            w[3] = float(0.5 * (t3 - t2));
        }
    }
}

// The sub-sample lattice of each cell is shifted by its own pseudo-random offset (a
// Cranley-Patterson rotation, from a hash of the cell, so runs repeat exactly): the count is
// then an unbiased estimate of the cell's volume in the phase. A fixed lattice would quantize a
// face parallel to the grid to 1/S of a voxel in every cell alike -- a bias that does not
// average out (0.05 voxel per face at S = 8).
Vec3d cell_shift(int i, int j, int k) {
    uint64_t z = (uint64_t(uint32_t(i)) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(uint32_t(j)) * 0xC2B2AE3D27D4EB4Full) ^
                 (uint64_t(uint32_t(k)) * 0x165667B19E3779F9ull);
    z ^= z >> 30, z *= 0xBF58476D1CE4E5B9ull, z ^= z >> 27, z *= 0x94D049BB133111EBull, z ^= z >> 31;
    const double scale = 1.0 / double(1u << 21);
    return Vec3d(double(z & 0x1FFFFF), double((z >> 21) & 0x1FFFFF), double((z >> 42) & 0x1FFFFF)) * scale;
}

using Moments = std::unordered_map<uint32_t, ComponentMoments>;

template <class T>
class CellWalker {
public:
    CellWalker(const Volume& v, const PhaseLabels& l, Reconstruction r, int S)
        : m_data(v.data<T>()), m_d(v.dims()), m_l(l), m_r(r), m_S(S) {}

    void slab(int k, Moments& out) const {
        const int nx = m_d.x;
        std::vector<uint32_t> rows[4];  // (j, k), (j+1, k), (j, k+1), (j+1, k+1)
        for (auto& r : rows) r.resize(size_t(nx));
        bool filled = false;
        std::vector<std::pair<int, int>> spans;  // cell ranges [b, e) of this row of cells
        ComponentMoments* last = nullptr;
        uint32_t last_id = kNoComponent;
        auto acc = [&](uint32_t id) -> ComponentMoments& {
            if (id != last_id) last = &out[id], last_id = id;
            return *last;
        };
        for (int j = 0; j + 1 < m_d.y; ++j) {
            const bool empty = m_l.row_empty(j, k) && m_l.row_empty(j + 1, k) && m_l.row_empty(j, k + 1) &&
                               m_l.row_empty(j + 1, k + 1);
            if (empty) {
                filled = false;
                continue;
            }
            if (filled) {
                std::swap(rows[0], rows[1]), std::swap(rows[2], rows[3]);
            } else {
                m_l.fill_row(j, k, rows[0].data());
                m_l.fill_row(j, k + 1, rows[2].data());
            }
            m_l.fill_row(j + 1, k, rows[1].data());
            m_l.fill_row(j + 1, k + 1, rows[3].data());
            filled = true;
            // Only the cells with a corner in the phase: those next to a run of the four rows.
            spans.clear();
            for (int r = 0; r < 4; ++r) {
                const size_t row = size_t(j + (r & 1)) + size_t(m_d.y) * size_t(k + (r >> 1));
                for (uint64_t n = m_l.row_begin[row]; n < m_l.row_begin[row + 1]; ++n)
                    spans.emplace_back(std::max(0, m_l.runs[n].x0 - 1), std::min(nx - 1, m_l.runs[n].x1));
            }
            std::sort(spans.begin(), spans.end());
            // One cell: whole, supersampled, or nothing.
            auto cell = [&](int i) {
                uint32_t c[8];
                int in = 0;
                for (int n = 0; n < 8; ++n) {
                    c[n] = rows[((n >> 1) & 1) + 2 * (n >> 2)][size_t(i + (n & 1))];
                    in += c[n] != kNoComponent;
                }
                if (in == 0) return;
                uint32_t first = kNoComponent;
                bool one = true;
                for (int n = 0; n < 8; ++n)
                    if (c[n] != kNoComponent) {
                        if (first == kNoComponent) first = c[n];
                        else if (c[n] != first) one = false;
                    }
                if (in == 8 && one) {
                    ComponentMoments& m = acc(first);
                    m.volume += 1.0;
                    m.moment += Vec3d(i + 0.5, j + 0.5, k + 0.5);
                    return;
                }
                const uint32_t only = one ? first : kNoComponent;
                // The common lattice sizes as constants, so the compiler unrolls and vectorizes.
                if (m_S == 8) mixed_cell<8>(i, j, k, c, only, acc);
                else if (m_S == 4) mixed_cell<4>(i, j, k, c, only, acc);
                else mixed_cell<0>(i, j, k, c, only, acc);
            };
            int next = 0;  // the cells below this one are done
            for (const auto& [b, e] : spans) {
                for (int i = std::max(b, next); i < e; ++i) cell(i);
                next = std::max(next, e);
            }
        }
    }

private:
    // FixedS: the lattice size when known at compile time, 0 for m_S.
    template <int FixedS, class Acc>
    void mixed_cell(int i, int j, int k, const uint32_t c[8], uint32_t only, Acc&& acc) const {
        const int S = FixedS ? FixedS : m_S;
        float v[4][4][4];  // [z][y][x] samples i-1 .. i+2, clamped to the grid
        int xs[4], ys[4], zs[4];
        for (int a = 0; a < 4; ++a) {
            xs[a] = std::clamp(i - 1 + a, 0, m_d.x - 1);
            ys[a] = std::clamp(j - 1 + a, 0, m_d.y - 1);
            zs[a] = std::clamp(k - 1 + a, 0, m_d.z - 1);
        }
        for (int z = 0; z < 4; ++z)
            for (int y = 0; y < 4; ++y) {
                const T* row = m_data + (size_t(zs[z]) * size_t(m_d.y) + size_t(ys[y])) * size_t(m_d.x);
                for (int x = 0; x < 4; ++x) v[z][y][x] = float(row[xs[x]]);
            }
        const Vec3d shift = cell_shift(i, j, k);
        AxisWeights wx, wy, wz;
        axis_weights(m_r, S, shift.x, wx);
        axis_weights(m_r, S, shift.y, wy);
        axis_weights(m_r, S, shift.z, wz);
        // Separable: along x, then y, then z.
        float vx[4][4][kMaxSub], vy[4][kMaxSub][kMaxSub];
        for (int z = 0; z < 4; ++z)
            for (int y = 0; y < 4; ++y)
                for (int s = 0; s < S; ++s) {
                    const float* w = wx.w[s];
                    vx[z][y][s] = w[0] * v[z][y][0] + w[1] * v[z][y][1] + w[2] * v[z][y][2] + w[3] * v[z][y][3];
                }
        for (int z = 0; z < 4; ++z)
            for (int t = 0; t < S; ++t) {
                const float* w = wy.w[t];
                for (int s = 0; s < S; ++s)
                    vy[z][t][s] = w[0] * vx[z][0][s] + w[1] * vx[z][1][s] + w[2] * vx[z][2][s] + w[3] * vx[z][3][s];
            }
        const float th = m_l.threshold;
        const Phase ph = m_l.phase;
        const double cell = 1.0 / (double(S) * S * S);
        // Sums per corner, then per component: at most 8 accumulators.
        double count[8] = {0}, mx[8] = {0}, my[8] = {0}, mz[8] = {0};
        const bool below = ph == Phase::below;  // in the phase: (value > th) != below, NaN as in_phase
        if (only != kNoComponent) {
            // One component: every point in the phase is its own; branch-free rows.
            for (int u = 0; u < S; ++u) {
                const float* w = wz.w[u];
                for (int t = 0; t < S; ++t) {
                    float n = 0, sx = 0;
                    for (int s = 0; s < S; ++s) {
                        const float value = w[0] * vy[0][t][s] + w[1] * vy[1][t][s] + w[2] * vy[2][t][s] + w[3] * vy[3][t][s];
                        const float in = (value > th) != below ? 1.f : 0.f;
                        n += in;
                        sx += in * float(wx.t[s]);
                    }
                    count[0] += n, mx[0] += sx, my[0] += n * wy.t[t], mz[0] += n * wz.t[u];
                }
            }
        } else {
            for (int u = 0; u < S; ++u) {
                const float* w = wz.w[u];
                const double pz = wz.t[u];
                for (int t = 0; t < S; ++t) {
                    const double py = wy.t[t];
                    for (int s = 0; s < S; ++s) {
                        const float value = w[0] * vy[0][t][s] + w[1] * vy[1][t][s] + w[2] * vy[2][t][s] + w[3] * vy[3][t][s];
                        if ((value > th) == below) continue;
                        const double px = wx.t[s];
                        int best = 0;
                        double bd = 1e9;
                        for (int n = 0; n < 8; ++n) {
                            if (c[n] == kNoComponent) continue;
                            const double dx = px - (n & 1), dy = py - ((n >> 1) & 1), dz = pz - (n >> 2);
                            const double dd = dx * dx + dy * dy + dz * dz;
                            if (dd < bd) bd = dd, best = n;
                        }
                        count[best] += 1, mx[best] += px, my[best] += py, mz[best] += pz;
                    }
                }
            }
        }
        for (int n = 0; n < 8; ++n) {
            if (count[n] == 0) continue;
            const uint32_t id = only != kNoComponent ? only : c[n];
            ComponentMoments& m = acc(id);
            m.volume += count[n] * cell;
            m.moment += Vec3d(i * count[n] + mx[n], j * count[n] + my[n], k * count[n] + mz[n]) * cell;
        }
    }

    const T* m_data;
    Vec3i m_d;
    const PhaseLabels& m_l;
    Reconstruction m_r;
    int m_S;
};

}  // namespace

std::vector<ComponentMoments> measure_components(const Volume& volume, const PhaseLabels& labels, const PhaseMeasureOptions& o) {
    if (o.reconstruction != Reconstruction::trilinear && o.reconstruction != Reconstruction::catmull_rom)
        throw Error(std::string("porosity: reconstruction must be trilinear or catmull-rom, got ") + name_of(o.reconstruction));
    if (o.subsamples < 1 || o.subsamples > kMaxSub) throw Error("porosity: subsamples must be in [1, 16]");
    std::vector<ComponentMoments> result(labels.components());
    const Vec3i d = volume.dims();
    if (d.x < 2 || d.y < 2 || d.z < 2 || result.empty()) return result;
    const int slabs = d.z - 1;
    // Chunks fixed by the grid, not the thread count, so the sums are reproducible.
    const int per_chunk = std::max(1, (slabs + 127) / 128);
    const int chunks = (slabs + per_chunk - 1) / per_chunk;
    std::vector<Moments> parts(static_cast<size_t>(chunks));
    Progress progress("porosity: volumes", uint64_t(slabs), "slabs", o.quiet);
    visit_voxel_type(volume.type(), [&](auto tag) {
        const CellWalker<decltype(tag)> walker(volume, labels, o.reconstruction, o.subsamples);
        tbb::parallel_for(0, chunks, [&](int c) {
            for (int k = c * per_chunk; k < std::min(slabs, (c + 1) * per_chunk); ++k) {
                walker.slab(k, parts[size_t(c)]);
                progress.advance();
            }
        });
    });
    progress.finish();
    for (Moments& part : parts) {
        for (const auto& [id, m] : part) {
            result[id].volume += m.volume;
            result[id].moment += m.moment;
        }
        Moments().swap(part);
    }
    return result;
}

}  // namespace voxray
