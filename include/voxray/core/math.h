// GLM aliases and the small geometric types every stage shares. GLM's one vec3 type does not
// say whether it is a point, a vector or a normal; names do (world_from_index, dir, normal).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace voxray {

using Vec2f = glm::vec2;
using Vec3f = glm::vec3;
using Vec4f = glm::vec4;
using Vec3d = glm::dvec3;
using Vec3i = glm::ivec3;
using Mat3d = glm::dmat3;
using Mat4d = glm::dmat4;

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr double kPi = 3.14159265358979323846;

struct Ray {
    Vec3f origin{0.f};
    Vec3f dir{0.f, 0.f, 1.f};  // unit length
    Vec3f at(float t) const { return origin + t * dir; }
};

// A parametric range [t0, t1] along a ray; empty when t0 > t1.
struct Interval {
    float t0 = kInfinity;
    float t1 = -kInfinity;
    bool empty() const { return !(t0 <= t1); }
};

// An axis-aligned box in some named space.
struct Bounds3f {
    Vec3f lo{kInfinity};
    Vec3f hi{-kInfinity};
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    void expand(const Vec3f& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
    Vec3f center() const { return 0.5f * (lo + hi); }
    Vec3f extent() const { return hi - lo; }
};

// Slab test; returns the part of [tmin, tmax] inside the box.
inline Interval intersect(const Bounds3f& b, const Ray& ray, float tmin = 0.f, float tmax = kInfinity) {
    Interval out{tmin, tmax};
    for (int a = 0; a < 3; ++a) {
        float inv = 1.f / ray.dir[a];  // +-inf for axis-parallel rays; the min/max below cope
        float tn = (b.lo[a] - ray.origin[a]) * inv;
        float tf = (b.hi[a] - ray.origin[a]) * inv;
        if (tn > tf) std::swap(tn, tf);
        // Written so that a NaN (origin on a slab plane, dir 0 on that axis) compares false and
        // leaves the interval alone.
        if (tn > out.t0) out.t0 = tn;
        if (tf < out.t1) out.t1 = tf;
        if (out.t0 > out.t1) return Interval{};
    }
    return out;
}

}  // namespace voxray
