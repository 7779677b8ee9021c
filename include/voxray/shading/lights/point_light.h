// An isotropic point light of radiant intensity I (W/sr): a delta light whose irradiance at
// normal incidence falls off as I / d^2, with d in metres (light_sample.h) so that a point light
// and a sun in one scene compare in the same W/m^2.
#pragma once

#include "voxray/core/sampling.h"
#include "voxray/shading/lights/light_sample.h"

namespace voxray {

class PointLight {
public:
    PointLight(const Vec3f& position, const Vec3f& intensity) : m_position(position), m_intensity(intensity) {}

    LightSample sample(const Vec3f& p, Vec2f) const {
        LightSample s;
        const Vec3f v = m_position - p;
        const float d2 = glm::dot(v, v);
        if (!(d2 > 0.f)) return s;  // p at the light: no direction, no sample
        s.distance = std::sqrt(d2);
        s.wi = v / s.distance;
        s.radiance = m_intensity / (d2 * kMetresPerMm * kMetresPerMm);
        s.pdf = 1.f;
        s.delta = true;
        return s;
    }
    bool intersect(const Ray&, float, float&) const { return false; }
    Vec3f emitted(const Vec3f&, const Vec3f&) const { return Vec3f(0.f); }  // never hit
    float pdf(const Vec3f&, const Vec3f&) const { return 0.f; }
    bool is_delta() const { return true; }
    bool is_infinite() const { return false; }
    float power(float) const { return 4.f * kPiF * luminance(m_intensity); }  // W

    const Vec3f& position() const { return m_position; }
    const Vec3f& intensity() const { return m_intensity; }

private:
    Vec3f m_position;
    Vec3f m_intensity;  // W/sr, colour x intensity
};

}  // namespace voxray
