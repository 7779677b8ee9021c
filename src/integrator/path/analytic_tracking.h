// Free flights and transmittance by exact optical depth, for a pre-classified sigma_t grid
// reconstructed trilinearly ([volume.medium] tracking = "analytic", the default where it
// applies).
//
// Along a ray, trilinear interpolation inside one lattice cell [i, i+1] x [j, j+1] x [k, k+1]
// is a cubic polynomial in the ray parameter, so the optical depth across the cell is its
// quartic integral, exact. A free flight inverts the optical depth: the collision is where it
// reaches -ln(1 - u), found inside its cell by safeguarded Newton iteration on the quartic.
// Shadow rays get T = exp(-tau) with no estimator noise at all.
//
// Why it exists: null-collision tracking decides each tentative collision with a fresh random
// number, so the stratified number of a segment's first flight no longer orders the collision
// depths. Over a pixel's samples the depths are then as random as independent draws. By
// inversion, one stratified u maps monotonically to one depth, which stratifies the depths
// (Cycles' ray marching does this too, with its step's bias).
//
// On the cranium peer scene, single scattering has 5.5x less variance in Cycles than with
// delta + ratio tracking. The majorant grid still skips empty space: cells of bound 0 are
// jumped over, and only cells with material are walked voxel by voxel.
#pragma once

#include <algorithm>
#include <cmath>

#include "tracking.h"
#include "volume_medium.h"

namespace voxray {

// sigma_t along [ta, ta + len] of a ray through one lattice cell, as a polynomial in
// s = t - ta: p(s) = c0 + c1 s + c2 s^2 + c3 s^3, and its integral from 0.
struct CellPolynomial {
    float c0, c1, c2, c3;

    float value(float s) const { return c0 + s * (c1 + s * (c2 + s * c3)); }
    float integral(float s) const { return s * (c0 + s * (c1 * 0.5f + s * (c2 * (1.f / 3.f) + s * c3 * 0.25f))); }

    // The corners v[z][y][x] of the cell at lattice index (i, j, k), the ray entering at index
    // point p (local coordinates p - (i, j, k), in [0, 1]) with index-space direction d per mm.
    static CellPolynomial of(const float v[2][2][2], const Vec3f& local, const Vec3f& d) {
        // f = k0 + k1 X + k2 Y + k3 Z + k4 XY + k5 XZ + k6 YZ + k7 XYZ on local coordinates.
        const float k0 = v[0][0][0];
        const float k1 = v[0][0][1] - v[0][0][0];
        const float k2 = v[0][1][0] - v[0][0][0];
        const float k3 = v[1][0][0] - v[0][0][0];
        const float k4 = v[0][1][1] - v[0][0][1] - v[0][1][0] + v[0][0][0];
        const float k5 = v[1][0][1] - v[0][0][1] - v[1][0][0] + v[0][0][0];
        const float k6 = v[1][1][0] - v[0][1][0] - v[1][0][0] + v[0][0][0];
        const float k7 = v[1][1][1] - v[0][1][1] - v[1][0][1] - v[1][1][0] + v[0][0][1] + v[0][1][0] + v[1][0][0] - v[0][0][0];
        const float ax = local.x, ay = local.y, az = local.z, bx = d.x, by = d.y, bz = d.z;
        // XY, XZ, YZ as quadratics in s and XYZ as a cubic.
        const float xy0 = ax * ay, xy1 = ax * by + bx * ay, xy2 = bx * by;
        const float xz0 = ax * az, xz1 = ax * bz + bx * az, xz2 = bx * bz;
        const float yz0 = ay * az, yz1 = ay * bz + by * az, yz2 = by * bz;
        CellPolynomial p;
        p.c0 = k0 + k1 * ax + k2 * ay + k3 * az + k4 * xy0 + k5 * xz0 + k6 * yz0 + k7 * xy0 * az;
        p.c1 = k1 * bx + k2 * by + k3 * bz + k4 * xy1 + k5 * xz1 + k6 * yz1 + k7 * (xy0 * bz + xy1 * az);
        p.c2 = k4 * xy2 + k5 * xz2 + k6 * yz2 + k7 * (xy1 * bz + xy2 * az);
        p.c3 = k7 * xy2 * bz;
        return p;
    }

    // The s in [0, len] where integral(s) = target, for 0 <= target <= integral(len): the
    // integral is non-decreasing (sigma_t >= 0 in the cell), so Newton steps are kept inside a
    // shrinking bracket and fall back to bisection.
    float solve(float target, float len) const {
        float lo = 0.f, hi = len;
        const float total = integral(len);
        float s = total > 0.f ? len * (target / total) : 0.5f * len;
        for (int it = 0; it < 24; ++it) {
            const float f = integral(s) - target;
            if (f > 0.f) hi = s; else lo = s;
            if (hi - lo <= 1e-6f * len) break;
            const float slope = value(s);
            float next = slope > 0.f ? s - f / slope : 0.5f * (lo + hi);
            if (!(next > lo && next < hi)) next = 0.5f * (lo + hi);
            if (std::abs(next - s) <= 1e-7f * len) { s = next; break; }
            s = next;
        }
        return std::clamp(s, 0.f, len);
    }
};

// One lattice cell crossed by a ray over [ta, tb]: its corners, where the ray enters it (local
// coordinates in [0, 1]^3) and its optical depth.
struct VoxelSegment {
    float v[2][2][2];
    Vec3f local;
    float ta, tb, tau;

    CellPolynomial polynomial(const Vec3f& d) const { return CellPolynomial::of(v, local, d); }
};

inline float trilinear_in_cell(const float v[2][2][2], const Vec3f& u) {
    auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
    const float c00 = lerp(v[0][0][0], v[0][0][1], u.x), c10 = lerp(v[0][1][0], v[0][1][1], u.x);
    const float c01 = lerp(v[1][0][0], v[1][0][1], u.x), c11 = lerp(v[1][1][0], v[1][1][1], u.x);
    return lerp(lerp(c00, c10, u.y), lerp(c01, c11, u.y), u.z);
}

// Calls cell(segment) for each lattice cell with material along [ta, tb], front to back; cell
// returns false to stop (and so does this). Along the ray sigma_t is a cubic inside a cell, so
// Simpson's rule gives its integral exactly from the values at entry, middle and exit; the exit
// value is the next cell's entry value (trilinear interpolation is continuous across faces).
template <class Cell>
inline bool for_each_voxel_cell(const TrilinearF32& sigma, const IndexRay& r, float ta, float tb, Cell&& cell) {
    float carried_t = -kInfinity, carried_f = 0.f;
    VoxelSegment seg;
    return dda(sigma.cells(), 1.f, r, ta, tb, [&](const Vec3i& c, float ca, float cb) {
        if (!sigma.corners(c, seg.v)) return true;  // all eight 0: nothing to integrate
        const Vec3f origin(c);
        seg.local = glm::clamp(r.at(ca) - origin, Vec3f(0.f), Vec3f(1.f));
        const float fa = ca == carried_t ? carried_f : trilinear_in_cell(seg.v, seg.local);
        const float fm = trilinear_in_cell(seg.v, glm::clamp(r.at(0.5f * (ca + cb)) - origin, Vec3f(0.f), Vec3f(1.f)));
        const float fb = trilinear_in_cell(seg.v, glm::clamp(r.at(cb) - origin, Vec3f(0.f), Vec3f(1.f)));
        carried_t = cb, carried_f = fb;
        seg.ta = ca, seg.tb = cb;
        seg.tau = std::max(0.f, (cb - ca) * (1.f / 6.f) * (fa + 4.f * fm + fb));
        return cell(seg);
    });
}

// The distance to the first real collision in [t0, t1], where the optical depth from t0
// reaches `left` (drawn as -ln(1 - u) for a stratified u: the collision then has the
// free-flight law), or +inf when it stays below (probability exp(-tau)). `left` is then what
// remains, so a flight can go on over the next interval (clip planes cut a ray into several).
inline float analytic_collision(const TrilinearF32& sigma, const MajorantGrid& majorants, const IndexRay& r, float t0, float t1,
                                float& left, TrackingCounters& c) {
    float hit = kInfinity;
    walk_majorants(majorants, r, t0, t1, [&](float ta, float tb, float) {
        return for_each_voxel_cell(sigma, r, ta, tb, [&](const VoxelSegment& seg) {
            ++c.tentative;
            if (seg.tau < left) {
                left -= seg.tau;
                return true;
            }
            hit = seg.ta + seg.polynomial(r.d).solve(std::min(left, seg.tau), seg.tb - seg.ta);
            return false;
        });
    });
    return hit;
}

// exp(-optical depth over [t0, t1]), exact. Once below 0.1 it is rouletted (kept with
// probability 1/2 at twice the weight), so dense material ends the walk without bias; the test
// compares the optical depth with ln(weight) + ln(10) instead of taking an exp per voxel.
inline float analytic_transmittance(const TrilinearF32& sigma, const MajorantGrid& majorants, const IndexRay& r, float t0,
                                    float t1, Rng& rng, TrackingCounters& c) {
    constexpr float kLn2 = 0.69314718f, kLn10 = 2.30258509f;
    float weight = 1.f, tau = 0.f, tau_limit = kLn10;
    walk_majorants(majorants, r, t0, t1, [&](float ta, float tb, float) {
        return for_each_voxel_cell(sigma, r, ta, tb, [&](const VoxelSegment& seg) {
            ++c.tentative;
            tau += seg.tau;
            while (tau > tau_limit) {
                if (rng.uniform() < 0.5f) {
                    weight = 0.f;
                    return false;
                }
                weight *= 2.f;
                tau_limit += kLn2;
            }
            return true;
        });
    });
    return weight * std::exp(-tau);
}

}  // namespace voxray
