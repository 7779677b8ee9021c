// Warps of uniform random numbers onto the shapes a path tracer samples (directions on the
// sphere, hemisphere and cone, points on a disk), each with its density, and the orthonormal
// frame that takes a local direction (z = the normal) to the world. Every warp takes numbers in
// [0, 1) and is exact (no rejection), so a sample uses a fixed count of dimensions; the tests in
// tests/unit/core/sampling_test.cpp check each density against a histogram of its samples.
#pragma once

#include <algorithm>
#include <cmath>

#include "voxray/core/math.h"

namespace voxray {

constexpr float kPiF = 3.14159265358979323846f;
constexpr float kInvPiF = 0.31830988618379067154f;
constexpr float kInv4PiF = 0.07957747154594766788f;

// sqrt of max(0, x): rounding may make 1 - cos^2 slightly negative.
inline float safe_sqrt(float x) { return std::sqrt(std::max(0.f, x)); }

// Uniform on the unit sphere; density 1 / (4 pi) per steradian.
inline Vec3f sample_uniform_sphere(Vec2f u) {
    const float z = 1.f - 2.f * u.x;
    const float r = safe_sqrt(1.f - z * z), phi = 2.f * kPiF * u.y;
    return Vec3f(r * std::cos(phi), r * std::sin(phi), z);
}
inline float uniform_sphere_pdf() { return kInv4PiF; }

// Concentric map of the square onto the unit disk (Shirley & Chiu 1997): uniform in area,
// low distortion, so stratified squares stay compact on the disk.
inline Vec2f sample_concentric_disk(Vec2f u) {
    const Vec2f o = 2.f * u - Vec2f(1.f);
    if (o.x == 0.f && o.y == 0.f) return Vec2f(0.f);
    float r, theta;
    if (std::abs(o.x) > std::abs(o.y)) {
        r = o.x;
        theta = 0.25f * kPiF * (o.y / o.x);
    } else {
        r = o.y;
        theta = 0.5f * kPiF - 0.25f * kPiF * (o.x / o.y);
    }
    return r * Vec2f(std::cos(theta), std::sin(theta));
}

// Cosine-weighted on the hemisphere z > 0 (Malley's method); density cos(theta) / pi.
inline Vec3f sample_cosine_hemisphere(Vec2f u) {
    const Vec2f d = sample_concentric_disk(u);
    return Vec3f(d.x, d.y, safe_sqrt(1.f - d.x * d.x - d.y * d.y));
}
inline float cosine_hemisphere_pdf(float cos_theta) { return std::max(0.f, cos_theta) * kInvPiF; }

// Uniform on the hemisphere z > 0; density 1 / (2 pi).
inline Vec3f sample_uniform_hemisphere(Vec2f u) {
    const float z = u.x;
    const float r = safe_sqrt(1.f - z * z), phi = 2.f * kPiF * u.y;
    return Vec3f(r * std::cos(phi), r * std::sin(phi), z);
}
inline float uniform_hemisphere_pdf() { return 0.5f * kInvPiF; }

// Uniform in the cone of directions within theta_max of +z. The cone is given by
// one_minus_cos_max = 1 - cos(theta_max), which the caller computes from the angle (for a
// small cone 2 sin^2(theta/2), exact in float where 1 - cos would cancel); density
// 1 / (2 pi one_minus_cos_max).
inline Vec3f sample_uniform_cone(Vec2f u, float one_minus_cos_max) {
    const float one_minus_z = u.x * one_minus_cos_max;               // 1 - cos(theta), uniform
    const float sin2 = one_minus_z * (2.f - one_minus_z);            // 1 - cos^2 without cancellation
    const float r = safe_sqrt(sin2), phi = 2.f * kPiF * u.y;
    return Vec3f(r * std::cos(phi), r * std::sin(phi), 1.f - one_minus_z);
}
inline float uniform_cone_pdf(float one_minus_cos_max) { return 1.f / (2.f * kPiF * one_minus_cos_max); }
// 1 - cos(theta) for an angle in radians, accurate for tiny angles.
inline float one_minus_cos(float theta) {
    const float s = std::sin(0.5f * theta);
    return 2.f * s * s;
}

// Uniform on the triangle with corners (1,0), (0,1), (0,0) in barycentric coordinates (b0, b1).
inline Vec2f sample_uniform_triangle(Vec2f u) {
    const float s = std::sqrt(u.x);
    return Vec2f(1.f - s, u.y * s);
}

// The power heuristic with beta = 2 (Veach 1997) for one sample of each of two strategies with
// densities pdf_a (the strategy that drew the sample) and pdf_b. A delta density on the other
// side is 0 and gives weight 1; an infinite pdf_a (a delta of this strategy) gives 1 too.
inline float power_heuristic(float pdf_a, float pdf_b) {
    if (std::isinf(pdf_a)) return 1.f;
    const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
    if (!(a + b > 0.f)) return 0.f;
    return a / (a + b);
}

// A right-handed orthonormal basis (s, t, n). from_normal builds it without branches on the
// normal's direction (Duff et al. 2017, "Building an orthonormal basis, revisited").
struct Frame {
    Vec3f s{1.f, 0.f, 0.f}, t{0.f, 1.f, 0.f}, n{0.f, 0.f, 1.f};

    static Frame from_normal(const Vec3f& n) {
        const float sign = std::copysign(1.f, n.z);
        const float a = -1.f / (sign + n.z), b = n.x * n.y * a;
        Frame f;
        f.n = n;
        f.s = Vec3f(1.f + sign * n.x * n.x * a, sign * b, -sign * n.x);
        f.t = Vec3f(b, sign + n.y * n.y * a, -n.y);
        return f;
    }
    Vec3f to_local(const Vec3f& v) const { return Vec3f(glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)); }
    Vec3f to_world(const Vec3f& v) const { return v.x * s + v.y * t + v.z * n; }
};

// Luminance of linear Rec.709 RGB (the Y row of its XYZ matrix): the weight light selection,
// Russian roulette and environment importance use.
inline float luminance(const Vec3f& rgb) { return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z; }
inline float max_component(const Vec3f& v) { return std::max(v.x, std::max(v.y, v.z)); }
inline float max_component(const Vec4f& v) { return std::max(std::max(v.x, v.y), std::max(v.z, v.w)); }

}  // namespace voxray
