// The part of ray casting every ray-processing mode shares (seed 003 §4.5): the ray taken to
// continuous index space and clipped, and an Amanatides-Woo walk over the macrocells with
// samples on the global grid t_k = (k + jitter) dt. The grid is global so that skipping a cell
// never shifts the samples of the next one; each mode decides which cells it may skip (its
// predicate sees the cell's index and [t_enter, t_exit]) and what a sample does.
#pragma once

#include <algorithm>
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

// Walks the macrocells the ray crosses in iv, front to back. For each cell `visit(cell, t_enter,
// t_exit)` says whether to sample it; if so `sample(t, p)` runs at every grid point in the
// cell, p = o + t d, and returns false to stop the ray. Returns the number of cells skipped.
template <class Visit, class Sample>
inline uint64_t march_ray(const MacrocellGrid& macrocells, const IndexRay& r, float dt, float jitter,
                          Visit&& visit, Sample&& sample) {
    uint64_t skipped = 0;
    const Vec3f& o = r.o;
    const Vec3f& d = r.d;
    const Interval iv = r.iv;
    const float C = float(MacrocellGrid::kCellSize);
    const Vec3i cells = macrocells.cells();
    const Vec3f p0 = o + iv.t0 * d;
    Vec3i cell, step;
    Vec3f t_max, t_delta;
    for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp(int(std::floor(p0[a] / C)), 0, cells[a] - 1);
        if (d[a] > 0.f) {
            step[a] = 1; t_max[a] = (float(cell[a] + 1) * C - o[a]) / d[a]; t_delta[a] = C / d[a];
        } else if (d[a] < 0.f) {
            step[a] = -1; t_max[a] = (float(cell[a]) * C - o[a]) / d[a]; t_delta[a] = -C / d[a];
        } else {
            step[a] = 0; t_max[a] = kInfinity; t_delta[a] = kInfinity;
        }
    }
    long long k_next = (long long)std::ceil(iv.t0 / dt - jitter);
    float t_enter = iv.t0;
    while (t_enter <= iv.t1) {
        const int axis = t_max.x < t_max.y ? (t_max.x < t_max.z ? 0 : 2) : (t_max.y < t_max.z ? 1 : 2);
        const float t_exit = std::min(t_max[axis], iv.t1);
        const bool last = t_max[axis] >= iv.t1;
        if (visit(macrocells.cell_index(cell.x, cell.y, cell.z), t_enter, t_exit)) {
            long long k = std::max(k_next, (long long)std::ceil(t_enter / dt - jitter));
            for (;; ++k) {
                const float t = (float(k) + jitter) * dt;
                if (t > t_exit || (!last && t == t_exit)) break;
                k_next = k + 1;
                if (!sample(t, o + t * d)) return skipped;
            }
        } else {
            ++skipped;
        }
        if (last) break;
        cell[axis] += step[axis];
        if (cell[axis] < 0 || cell[axis] >= cells[axis]) break;
        t_enter = t_exit;
        t_max[axis] += t_delta[axis];
    }
    return skipped;
}

}  // namespace voxray
