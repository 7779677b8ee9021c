// A distant light: parallel light from one direction (a delta light), or with an angular radius a
// uniform disk on the sky (a sun). The scene gives the irradiance E it delivers at normal
// incidence (light.h); the disk's radiance is L = E / (pi sin^2 theta), since a uniform disk of
// angular radius theta gives L * pi sin^2 theta at normal incidence -- so widening a sun softens
// its shadows without changing how bright it lights a surface facing it.
#pragma once

#include "voxray/core/sampling.h"
#include "voxray/shading/lights/light_sample.h"

namespace voxray {

class DirectionalLight {
public:
    // Below this angular radius (radians, 0.0057 degrees) the light is a delta light: float
    // directions cannot resolve a narrower cone (kConeChordSlack), and no shadow could show it.
    static constexpr float kDeltaBelowRad = 1e-4f;

    // travel: the direction the light travels (normalised here); irradiance: E (W/m^2, colour x
    // intensity); angular_radius: radians, < pi/2.
    DirectionalLight(const Vec3f& travel, const Vec3f& irradiance, float angular_radius);

    LightSample sample(const Vec3f& p, Vec2f u) const;
    bool intersect(const Ray&, float, float&) const { return false; }
    Vec3f emitted(const Vec3f& p, const Vec3f& w) const;
    float pdf(const Vec3f& p, const Vec3f& w) const;
    bool is_delta() const { return m_delta; }
    bool is_infinite() const { return true; }
    float power(float scene_radius_mm) const;

    Vec3f to_light() const { return m_frame.n; }
    Vec3f irradiance() const { return m_irradiance; }
    Vec3f radiance() const { return m_radiance; }  // of the disk; 0 for a delta light
    float angular_radius() const { return m_angular_radius; }

private:
    Frame m_frame;             // n = towards the light (-travel)
    Vec3f m_irradiance{0.f};
    Vec3f m_radiance{0.f};
    float m_angular_radius = 0.f;
    float m_one_minus_cos = 0.f;  // of the angular radius, from the angle (sampling.h one_minus_cos)
    float m_chord = 0.f;          // 2 sin(theta / 2), for in_cone
    bool m_delta = true;
};

}  // namespace voxray
