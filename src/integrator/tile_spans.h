// The stretches of a ray's t where the rays of a camera tile may meet an occupied cell of the DVR
// scan grid, found by one scan along one of the tile's rays (the probe) for the whole tile, and
// extended only as far as its rays ask: they are traced one after another and most stop early.
//
// The tile's rays stay within `margin` C - 1 voxels of the probe's points (DvrMarcher::tile_spans
// computes the margin from their spread), so a probe point whose cell is more than `margin` cells
// from every occupied one certifies every tile ray's samples around it as transparent
// (OccupiedSamples::first_near_occupied). A span starts one probe step before the first near
// point and ends at the first far point after it; gaps shorter than kMinGap points are kept in
// the span, since a ray resuming its scan costs more than scanning through them.
#pragma once

#include <cmath>

#include "voxray/core/math.h"
#include "voxray/volume/occupied_samples.h"

namespace voxray {

class TileSpans {
public:
    static constexpr int kMinGap = 2 * OccupiedSamples::kBatch;
    static constexpr int kMaxSpans = 16;  // the last one then runs to the end

    TileSpans() = default;  // inactive: rays scan alone
    // `probe` with jitter 0 and t1 the tile's last t; `k0` its first point (at or before the
    // tile's first t).
    TileSpans(const OccupiedSamples& scan, const OccupiedSamples::Ray& probe, long long k0, int margin)
        : m_scan(&scan), m_probe(probe), m_margin(margin), m_k(k0), m_k0(k0), m_end(OccupiedSamples::last_index(probe) + 1) {}

    bool active() const { return m_scan != nullptr; }

    // The first span that ends after t, Interval{} when none does: no tile ray sees anything
    // after t.
    Interval next_after(float t) {
        for (int i = 0;; ++i) {
            if (i == m_count && !extend()) return Interval{};
            if (m_spans[i].t1 > t) return m_spans[i];
        }
    }

private:
    float t_of(long long k) const { return float(k) * m_probe.dt; }

    // Finds the next span. False when the probe has no more.
    bool extend() {
        if (m_k >= m_end || m_count == kMaxSpans) return false;
        long long near = m_scan->first_near_occupied(m_probe, m_k, m_margin);
        if (near >= m_end) {
            m_k = m_end;
            return false;
        }
        Interval span{near == m_k0 ? -kInfinity : t_of(near - 1), kInfinity};
        for (;;) {
            const long long far = m_scan->first_far_from_occupied(m_probe, near, m_margin);
            if (far >= m_end) {
                m_k = m_end;
                break;
            }
            const long long next = m_scan->first_near_occupied(m_probe, far, m_margin);
            if (next >= m_end || next - far >= kMinGap || m_count + 1 == kMaxSpans) {
                // A ray sample between probe points far - 1 and far may be near: the span keeps it.
                if (m_count + 1 < kMaxSpans) span.t1 = t_of(far);
                m_k = next;
                break;
            }
            near = next;
        }
        m_spans[m_count++] = span;
        return true;
    }

    const OccupiedSamples* m_scan = nullptr;
    OccupiedSamples::Ray m_probe;
    int m_margin = 0;
    long long m_k = 0, m_k0 = 0, m_end = 0;
    Interval m_spans[kMaxSpans];
    int m_count = 0;
};

}  // namespace voxray
