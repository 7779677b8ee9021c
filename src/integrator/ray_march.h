// The part of ray casting every ray-processing mode shares (seed 003 §4.5): the ray taken to
// continuous index space and clipped, and an Amanatides-Woo walk over the macrocells with
// samples on the global grid t_k = (k + jitter) dt. The grid is global so that skipping a cell
// never shifts the samples of the next one; each mode decides which cells it may skip (its
// predicate sees the cell's index and [t_enter, t_exit]) and what a sample does.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <vector>

#include "voxray/scene/render_scene.h"
#include "voxray/shading/light.h"

namespace voxray {

// Index <-> world maps of one volume, fixed per integrator.
struct VolumeFrame {
    glm::mat3 index_from_world{1.f};
    glm::mat3 gradient_to_world{1.f};  // grad_world = A^-T grad_index (the gradient is a covector)
    Vec3f world_origin{0.f};
    float dt = 0.f;                    // step in world millimetres
    Bounds3f box;                      // the grid in index space

    explicit VolumeFrame(const VolumeObject& obj) {
        const GridGeometry& g = obj.volume.geometry();
        const Mat3d a = g.world_from_index_linear();
        index_from_world = glm::mat3(glm::inverse(a));
        world_origin = Vec3f(g.origin);
        gradient_to_world = glm::mat3(glm::transpose(glm::inverse(a)));
        dt = float(obj.step_voxels * g.min_spacing());
        box = Bounds3f{Vec3f(0.f), Vec3f(g.dims - 1)};
    }
};

// The ray in index space; t stays in world millimetres because the world direction is unit
// length. `iv` is empty when the ray misses the (clipped) volume.
struct IndexRay {
    Vec3f o, d;
    Interval iv;
    Vec3f at(float t) const { return o + t * d; }
};

// Keeps the part of iv on the plane's kept side (normal . (x - point) <= 0).
inline void clip_interval(Interval& iv, const Ray& ray, const ClipPlane& plane) {
    const float dist = glm::dot(plane.normal, ray.origin - plane.point);
    const float denom = glm::dot(plane.normal, ray.dir);
    if (denom == 0.f) {
        if (dist > 0.f) iv = Interval{};
        return;
    }
    const float t = -dist / denom;
    if (denom > 0.f) iv.t1 = std::min(iv.t1, t);  // heading into the cut-away side
    else iv.t0 = std::max(iv.t0, t);
}

inline IndexRay to_index_ray(const VolumeObject& obj, const VolumeFrame& frame, const Ray& ray) {
    IndexRay r;
    r.o = frame.index_from_world * (ray.origin - frame.world_origin);
    r.d = frame.index_from_world * ray.dir;
    r.iv = intersect(frame.box, Ray{r.o, r.d}, 0.f, kInfinity);
    for (const ClipPlane& plane : obj.clip_planes) clip_interval(r.iv, ray, plane);
    return r;
}

// Lights as the ray caster uses them: ambient summed, headlights turned along the view.
struct ResolvedLights {
    std::vector<Light> lights;
    Vec3f ambient{0.f};
};

inline ResolvedLights resolve_lights(const std::vector<Light>& lights, const Vec3f& camera_forward) {
    ResolvedLights out;
    for (const Light& l : lights) {
        if (l.type == LightType::ambient) { out.ambient += l.radiance(); continue; }
        Light resolved = l;
        if (l.headlight) { resolved.type = LightType::directional; resolved.direction = camera_forward; }
        out.lights.push_back(resolved);
    }
    return out;
}

// The finer level of two-level empty-space skipping: cells of MacrocellGrid::kFineCellSize voxels (each inside
// one macrocell) with their own occupancy under the classification. Inside an occupied
// macrocell the walk descends to these, so a ray samples only the fine cells that can
// contribute: near a surface, most of a macrocell is air the classifier leaves transparent.
struct FineCells {
    const MacrocellGrid* grid = nullptr;
    const uint8_t* occupied = nullptr;
    // Per macrocell: 1 when all its fine cells are occupied. Such a cell is sampled whole, as
    // without the fine level: descending would find the same samples at a higher cost.
    const uint8_t* full = nullptr;
};

namespace detail {

// The DDA's next axis, chosen without a branch: it changes from step to step in no pattern a
// branch predictor learns, and a mispredicted branch per step cost more than the step itself
// (the walk was 38 % of a shaded CT frame). The same choice as
// `x < y ? (x < z ? x : z) : (y < z ? y : z)`, ties included, so the walk visits the same cells.
struct DdaAxis {
    bool x, y, z;
    float t;  // the crossing along it
    [[gnu::always_inline]] explicit DdaAxis(const Vec3f& t_max)
        : x(t_max.x < t_max.y && t_max.x < t_max.z), y(!(t_max.x < t_max.y) && t_max.y < t_max.z), z(!x && !y),
          t(x ? t_max.x : (y ? t_max.y : t_max.z)) {}
};

// v where `keep`, else +0 (added to a crossing time it leaves that exactly as it was).
[[gnu::always_inline]] inline float keep_if(float v, bool keep) {
    return std::bit_cast<float>(std::bit_cast<uint32_t>(v) & (0u - uint32_t(keep)));
}

// How a grid's linear cell index moves along each axis, for one ray's step directions.
struct DdaStrides {
    ptrdiff_t x, y, z;
    DdaStrides(const Vec3i& step, const Vec3i& cells)
        : x(step.x), y(ptrdiff_t(step.y) * cells.x), z(ptrdiff_t(step.z) * cells.x * cells.y) {}
    [[gnu::always_inline]] size_t along(const DdaAxis& a) const { return size_t(a.x ? x : (a.y ? y : z)); }
};

// The samples t_k = (k + jitter) dt of [t0, t1] from k_next on, t1 itself only when `closed`
// (the last span of the ray: otherwise a sample on a boundary belongs to the next span).
// Returns false when `sample` stops the ray.
template <class Sample>
[[gnu::always_inline]] inline bool sample_span(const Vec3f& o, const Vec3f& d, float dt, float jitter, float t0, float t1,
                                               bool closed, long long& k_next, Sample& sample) {
    // The next sample is the first of this span unless skipped cells lie between: then the
    // first index at or after t0 (a division, spared for spans that continue the last one).
    long long k = k_next;
    if ((float(k) + jitter) * dt < t0) k = std::max(k_next, (long long)std::ceil(t0 / dt - jitter));
    for (;; ++k) {
        const float t = (float(k) + jitter) * dt;
        if (t > t1 || (!closed && t == t1)) break;
        k_next = k + 1;
        if (!sample(t, o + t * d)) return false;
    }
    return true;
}

// The fine cells of macrocell `cell` along [t_enter, t_exit], front to back; samples those the
// fine occupancy marks. The walk stays inside the macrocell: its outermost fine cells run to
// t_exit, so rounding can never end it early or leave part of the span unsampled.
template <class Sample>
inline bool sample_fine_cells(const FineCells& fine, const Vec3i& cell, const Vec3i& step, const Vec3f& inv_d,
                              const Vec3f& o, const Vec3f& d, float dt, float jitter, float t_enter, float t_exit,
                              bool last, long long& k_next, Sample& sample, uint64_t& skipped) {
    constexpr int R = MacrocellGrid::kCellSize / MacrocellGrid::kFineCellSize;
    const float Cf = float(MacrocellGrid::kFineCellSize);
    const Vec3i cells = fine.grid->cells();
    const Vec3f pe = o + t_enter * d;
    Vec3i fc, lo, hi;
    Vec3f t_max, t_delta;
    for (int a = 0; a < 3; ++a) {
        lo[a] = cell[a] * R;
        hi[a] = std::min(lo[a] + R - 1, cells[a] - 1);
        fc[a] = std::clamp(int(std::floor(pe[a] / Cf)), lo[a], hi[a]);
        t_delta[a] = Cf * std::abs(inv_d[a]);
        if (step[a] > 0 && fc[a] < hi[a]) t_max[a] = (float(fc[a] + 1) * Cf - o[a]) * inv_d[a];
        else if (step[a] < 0 && fc[a] > lo[a]) t_max[a] = (float(fc[a]) * Cf - o[a]) * inv_d[a];
        else t_max[a] = kInfinity;
    }
    // Steps left along each axis inside the macrocell; the cell's linear index moves with it.
    int left_x = step.x > 0 ? hi.x - fc.x : fc.x - lo.x, left_y = step.y > 0 ? hi.y - fc.y : fc.y - lo.y,
        left_z = step.z > 0 ? hi.z - fc.z : fc.z - lo.z;
    size_t index = fine.grid->cell_index(fc.x, fc.y, fc.z);
    const DdaStrides strides(step, cells);
    float t0 = t_enter;
    for (;;) {
        const DdaAxis axis(t_max);
        const bool fine_last = axis.t >= t_exit;
        const float t1 = fine_last ? t_exit : axis.t;
        if (fine.occupied[index]) {
            if (!sample_span(o, d, dt, jitter, t0, t1, fine_last && last, k_next, sample)) return false;
        } else {
            ++skipped;
        }
        if (fine_last) return true;
        index += strides.along(axis);
        // The axis's last fine cell of the macrocell: no further crossing along it.
        left_x -= axis.x, left_y -= axis.y, left_z -= axis.z;
        t_max.x = axis.x && left_x == 0 ? kInfinity : t_max.x + keep_if(t_delta.x, axis.x);
        t_max.y = axis.y && left_y == 0 ? kInfinity : t_max.y + keep_if(t_delta.y, axis.y);
        t_max.z = axis.z && left_z == 0 ? kInfinity : t_max.z + keep_if(t_delta.z, axis.z);
        t0 = t1;
    }
}

}  // namespace detail

// Walks the macrocells the ray crosses in iv, front to back. For each cell `visit(cell, t_enter,
// t_exit)` says whether to sample it; if so `sample(t, p)` runs at every grid point in the
// cell, p = o + t d, and returns false to stop the ray. With `fine` levels the walk descends
// into each visited macrocell and samples only its occupied fine cells. Returns the number of
// cells skipped (macrocells and fine cells).
template <class Visit, class Sample>
inline uint64_t march_ray(const MacrocellGrid& macrocells, const IndexRay& r, float dt, float jitter,
                          Visit&& visit, Sample&& sample, const FineCells& fine = {}) {
    uint64_t skipped = 0;
    const Vec3f& o = r.o;
    const Vec3f& d = r.d;
    const Interval iv = r.iv;
    const float C = float(MacrocellGrid::kCellSize);
    const Vec3i cells = macrocells.cells();
    const Vec3f p0 = o + iv.t0 * d;
    Vec3i cell, step;
    Vec3f t_max, t_delta, inv_d;
    for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp(int(std::floor(p0[a] / C)), 0, cells[a] - 1);
        inv_d[a] = d[a] != 0.f ? 1.f / d[a] : 0.f;
        if (d[a] > 0.f) {
            step[a] = 1; t_max[a] = (float(cell[a] + 1) * C - o[a]) / d[a]; t_delta[a] = C / d[a];
        } else if (d[a] < 0.f) {
            step[a] = -1; t_max[a] = (float(cell[a]) * C - o[a]) / d[a]; t_delta[a] = -C / d[a];
        } else {
            step[a] = 0; t_max[a] = kInfinity; t_delta[a] = kInfinity;
        }
    }
    long long k_next = (long long)std::ceil(iv.t0 / dt - jitter);
    // Steps left along each axis inside the grid (negative: the walk has left it); the cell's
    // linear index moves with it.
    int left_x = step.x > 0 ? cells.x - 1 - cell.x : cell.x, left_y = step.y > 0 ? cells.y - 1 - cell.y : cell.y,
        left_z = step.z > 0 ? cells.z - 1 - cell.z : cell.z;
    size_t index = macrocells.cell_index(cell.x, cell.y, cell.z);
    const detail::DdaStrides strides(step, cells);
    float t_enter = iv.t0;
    while (t_enter <= iv.t1) {
        const detail::DdaAxis axis(t_max);
        const float t_exit = std::min(axis.t, iv.t1);
        const bool last = axis.t >= iv.t1;
        if (visit(index, t_enter, t_exit)) {
            const bool alive =
                fine.grid && !fine.full[index]
                    ? detail::sample_fine_cells(fine, cell, step, inv_d, o, d, dt, jitter, t_enter, t_exit, last,
                                                      k_next, sample, skipped)
                          : detail::sample_span(o, d, dt, jitter, t_enter, t_exit, last, k_next, sample);
            if (!alive) return skipped;
        } else {
            ++skipped;
        }
        if (last) break;
        left_x -= axis.x, left_y -= axis.y, left_z -= axis.z;
        if ((left_x | left_y | left_z) < 0) break;
        cell.x += axis.x ? step.x : 0, cell.y += axis.y ? step.y : 0, cell.z += axis.z ? step.z : 0;
        index += strides.along(axis);
        t_enter = t_exit;
        t_max.x += detail::keep_if(t_delta.x, axis.x);
        t_max.y += detail::keep_if(t_delta.y, axis.y);
        t_max.z += detail::keep_if(t_delta.z, axis.z);
    }
    return skipped;
}

}  // namespace voxray
