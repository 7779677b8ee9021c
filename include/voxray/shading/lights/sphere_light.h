// A spherical area light of uniform radiance L (W/m^2/sr) on its surface, emitting in every
// direction, outwards and inwards (so inside it the radiance is L everywhere, a furnace).
//
// From outside, sample() draws directions uniformly in the cone the sphere subtends (the
// density is constant, 1 / (2 pi (1 - cos theta_max)), unlike area sampling's d^2 / cos), with
// 1 - cos theta_max = sin^2 / (1 + cos), which stays exact for a small far sphere where
// 1 - cos would cancel -- pbrt needs a Taylor branch below 1.5 degrees for the same reason.
// From inside, it draws the uniform sphere of directions. pdf() and emitted() use the same cone.
#pragma once

#include "voxray/core/sampling.h"
#include "voxray/shading/lights/light_sample.h"

namespace voxray {

class SphereLight {
public:
    SphereLight(const Vec3f& centre, float radius_mm, const Vec3f& radiance)
        : m_centre(centre), m_radius(radius_mm), m_radiance(radiance) {}

    LightSample sample(const Vec3f& p, Vec2f u) const;
    // The first crossing of the sphere in (0, tmax): the near side from outside, the far side
    // from inside.
    bool intersect(const Ray& ray, float tmax, float& t) const;
    Vec3f emitted(const Vec3f& p, const Vec3f& w) const;
    float pdf(const Vec3f& p, const Vec3f& w) const;
    bool is_delta() const { return false; }
    bool is_infinite() const { return false; }
    float power(float) const;  // W: pi L times the area in m^2

    const Vec3f& centre() const { return m_centre; }
    float radius() const { return m_radius; }
    const Vec3f& radiance() const { return m_radiance; }

private:
    // The cone of directions the sphere fills, seen from p.
    struct Cone {
        bool inside = false;       // p within the sphere: every direction
        Vec3f axis{0.f};           // unit, p -> centre
        float distance = 0.f;      // |centre - p|, mm
        float one_minus_cos = 0.f; // 1 - cos theta_max
        float chord = 0.f;         // 2 sin(theta_max / 2)
    };
    Cone cone_from(const Vec3f& p) const;

    Vec3f m_centre;
    float m_radius;
    Vec3f m_radiance;
};

}  // namespace voxray
