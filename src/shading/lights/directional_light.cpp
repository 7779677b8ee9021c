// DirectionalLight: a delta direction, or a cone sampled uniformly (directional_light.h).
#include "voxray/shading/lights/directional_light.h"

#include <cmath>

namespace voxray {

DirectionalLight::DirectionalLight(const Vec3f& travel, const Vec3f& irradiance, float angular_radius)
    : m_frame(Frame::from_normal(-glm::normalize(travel))), m_irradiance(irradiance),
      m_angular_radius(angular_radius) {
    m_delta = !(angular_radius >= kDeltaBelowRad);
    if (!m_delta) {
        m_one_minus_cos = one_minus_cos(angular_radius);
        m_chord = 2.f * std::sin(0.5f * angular_radius);
        const float sin_r = std::sin(angular_radius);
        m_radiance = irradiance / (kPiF * sin_r * sin_r);
    }
}

LightSample DirectionalLight::sample(const Vec3f&, Vec2f u) const {
    LightSample s;
    s.distance = kInfinity;
    if (m_delta) {
        s.wi = m_frame.n;
        s.radiance = m_irradiance;
        s.pdf = 1.f;
        s.delta = true;
        return s;
    }
    s.wi = m_frame.to_world(sample_uniform_cone(u, m_one_minus_cos));
    s.radiance = m_radiance;
    s.pdf = uniform_cone_pdf(m_one_minus_cos);
    return s;
}

Vec3f DirectionalLight::emitted(const Vec3f&, const Vec3f& w) const {
    if (m_delta || !in_cone(w, m_frame.n, m_chord)) return Vec3f(0.f);
    return m_radiance;
}

float DirectionalLight::pdf(const Vec3f&, const Vec3f& w) const {
    if (m_delta || !in_cone(w, m_frame.n, m_chord)) return 0.f;
    return uniform_cone_pdf(m_one_minus_cos);
}

// pbrt's Phi for a distant light: the power crossing a disk of the scene's radius that faces it.
float DirectionalLight::power(float scene_radius_mm) const {
    const float r = scene_radius_mm * kMetresPerMm;
    return luminance(m_irradiance) * kPiF * r * r;
}

}  // namespace voxray
