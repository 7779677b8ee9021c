// Free-flight sampling and transmittance through a heterogeneous medium by null-scattering
// (Woodcock/delta tracking for distances, ratio tracking for transmittance; Novák et al. 2014,
// 2018; Miller et al. 2019), over a majorant grid walked by DDA (PATHTRACER-ANCHORS §1-2).
//
// One primitive, walk_majorants, serves both: it cuts the ray's [t0, t1] into the pieces that
// lie in one macrocell each, with that cell's sigma_bar. Pieces with sigma_bar = 0 are stepped
// over in closed form (empty space costs one DDA step), elsewhere tentative collisions are drawn
// at rate sigma_bar: a collision at t is real with probability sigma_t(t) / sigma_bar. Both
// estimators are unbiased as long as sigma_t <= sigma_bar everywhere (the majorants' guarantee,
// tests/unit/medium/majorant_test.cpp); a sigma_t above its bound is counted, not hidden.
//
// `Medium` provides  float sigma_t(const Vec3f& p_index) const  and  const MajorantGrid&
// majorants() const. Rays are in the volume's index space with t in world millimetres
// (ray_march.h's IndexRay).
#pragma once

#include <algorithm>
#include <cmath>

#include "../ray_march.h"
#include "voxray/core/rng.h"
#include "voxray/integrator/medium_grids.h"

namespace voxray {

struct TrackingCounters {
    uint64_t tentative = 0;      // sigma_t evaluations at tentative collisions
    uint64_t bound_violations = 0;  // sigma_t > sigma_bar seen (must stay 0)
};

// Amanatides-Woo over a grid of `cells` cells of edge C voxels: calls visit(cell, t_a, t_b) for
// each cell the ray crosses in [t0, t1] (a sub-range of r.iv), front to back; visit returns false
// to stop (and dda then returns false).
template <class Visit>
inline bool dda(const Vec3i& cells, float C, const IndexRay& r, float t0, float t1, Visit&& visit) {
    // The cell of a point just inside the range, so a start exactly on a face picks the cell ahead.
    const Vec3f p0 = r.at(t0 + 1e-4f * std::min(1.f, t1 - t0));
    Vec3i cell, step;
    Vec3f t_max, t_delta;
    for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp(int(std::floor(p0[a] / C)), 0, cells[a] - 1);
        if (r.d[a] > 0.f) {
            step[a] = 1; t_max[a] = (float(cell[a] + 1) * C - r.o[a]) / r.d[a]; t_delta[a] = C / r.d[a];
        } else if (r.d[a] < 0.f) {
            step[a] = -1; t_max[a] = (float(cell[a]) * C - r.o[a]) / r.d[a]; t_delta[a] = -C / r.d[a];
        } else {
            step[a] = 0; t_max[a] = kInfinity; t_delta[a] = kInfinity;
        }
    }
    float t_enter = t0;
    for (;;) {
        const int axis = t_max.x < t_max.y ? (t_max.x < t_max.z ? 0 : 2) : (t_max.y < t_max.z ? 1 : 2);
        const float t_exit = std::min(t_max[axis], t1);
        if (t_exit > t_enter && !visit(cell, t_enter, t_exit)) return false;
        if (t_max[axis] >= t1) return true;
        cell[axis] += step[axis];
        if (cell[axis] < 0 || cell[axis] >= cells[axis]) return true;
        t_enter = t_exit;
        t_max[axis] += t_delta[axis];
    }
}

// Calls piece(t_a, t_b, sigma_bar) for each part of [t0, t1] inside one majorant cell with
// material, front to back; piece returns false to stop. Empty space is crossed by proximity
// jumps: from an empty cell whose nearest material is k cells away, the ray leaves the cube of
// (2k - 1)^3 empty cells around it in one step, and the cell walk starts again there. (A coarse
// level of 4^3-cell blocks was tried instead: on the cranium peer scene it cost 8 % more than
// it saved, the skull's bounding box holding material in most blocks.)
template <class Piece>
inline void walk_majorants(const MajorantGrid& grid, const IndexRay& r, float t0, float t1, Piece&& piece) {
    t0 = std::max(t0, r.iv.t0);
    t1 = std::min(t1, r.iv.t1);
    const float C = float(grid.cell_size());
    while (t0 < t1) {
        float resume = kInfinity;  // where a jump lands; kInfinity: the walk ended otherwise
        dda(grid.cells(), C, r, t0, t1, [&](const Vec3i& cell, float ta, float tb) {
            const size_t c = grid.cell_index(cell.x, cell.y, cell.z);
            const float sigma_bar = grid[c];
            if (sigma_bar > 0.f) {
                if (piece(ta, tb, sigma_bar)) return true;
                resume = kInfinity;
                t0 = t1;  // stopped by the caller
                return false;
            }
            const int k = grid.empty_run(c);
            if (k < 3) return true;  // a jump would not beat two more cell steps
            float leave = kInfinity;
            for (int a = 0; a < 3; ++a) {
                if (r.d[a] == 0.f) continue;
                const float face = r.d[a] > 0.f ? float(cell[a] + k) * C : float(cell[a] - (k - 1)) * C;
                leave = std::min(leave, (face - r.o[a]) / r.d[a]);
            }
            if (!(leave > tb)) return true;
            resume = leave;
            return false;
        });
        if (!(resume < t1)) return;
        t0 = resume;
    }
}

// The tentative collisions along [t0, t1]: exponential steps at each piece's sigma_bar, a step
// that leaves the piece restarting at its end (the exponential is memoryless). At each one
// collision(t, sigma_t, sigma_bar) decides what it is; it returns false to stop the walk.
// `first_u` in [0, 1), when given, draws the first step (a stratified number: the path tracer
// stratifies a segment's first free flight over the pixel's samples); the rest come from rng.
template <class Medium, class Collision>
inline void for_each_tentative_collision(const Medium& medium, const IndexRay& r, float t0, float t1, Rng& rng,
                                         TrackingCounters& c, Collision&& collision, float first_u = -1.f) {
    walk_majorants(medium.majorants(), r, t0, t1, [&](float ta, float tb, float sigma_bar) {
        if (!(sigma_bar > 0.f)) return true;
        const float mean_free_path = 1.f / sigma_bar;
        float t = ta;
        for (;;) {
            // 1 - u is exact in float for the 24-bit u of both sources, and never 0.
            const float u = first_u >= 0.f ? first_u : rng.uniform();
            first_u = -1.f;
            t -= std::log(1.f - u) * mean_free_path;
            if (t >= tb) return true;
            ++c.tentative;
            const float sigma = medium.sigma_t(r.at(t));
            if (sigma > sigma_bar) ++c.bound_violations;
            if (!collision(t, sigma, sigma_bar)) return false;
        }
    });
}

// Delta tracking: the distance to the first real collision in [t0, t1], or +inf when the ray
// passes (probability exp(-int sigma_t)). A tentative collision is real with probability
// sigma_t / sigma_bar.
template <class Medium>
inline float sample_collision(const Medium& medium, const IndexRay& r, float t0, float t1, Rng& rng, TrackingCounters& c,
                              float first_u = -1.f) {
    float hit = kInfinity;
    for_each_tentative_collision(
        medium, r, t0, t1, rng, c,
        [&](float t, float sigma, float sigma_bar) {
            if (rng.uniform() * sigma_bar >= sigma) return true;  // a null collision: go on
            hit = t;
            return false;
        },
        first_u);
    return hit;
}

// Ratio tracking: an unbiased estimate of the transmittance exp(-int_{t0}^{t1} sigma_t): the
// product of (1 - sigma_t / sigma_bar) over tentative collisions. Once it falls below 0.1 it is
// rouletted (kept with probability 1/2 at twice the weight), so dense material ends the walk
// without bias.
template <class Medium>
inline float ratio_transmittance(const Medium& medium, const IndexRay& r, float t0, float t1, Rng& rng, TrackingCounters& c) {
    float tr = 1.f;
    for_each_tentative_collision(medium, r, t0, t1, rng, c, [&](float, float sigma, float sigma_bar) {
        tr *= std::max(0.f, 1.f - sigma / sigma_bar);
        if (tr >= 0.1f) return true;
        if (rng.uniform() < 0.5f) {
            tr = 0.f;
            return false;
        }
        tr *= 2.f;
        return true;
    });
    return tr;
}

}  // namespace voxray
