// EnvironmentLight: uniform sky, rotated map, or the mixture of both (environment_light.h).
#include "voxray/shading/lights/environment_light.h"

#include <cmath>

namespace voxray {

EnvironmentLight::EnvironmentLight(const Vec3f& uniform_radiance) : m_uniform(uniform_radiance) {}

EnvironmentLight::EnvironmentLight(std::shared_ptr<const EnvironmentMap> map, const Vec3f& scale, float rotation_deg,
                                   const Vec3f& uniform_radiance)
    : m_map(std::move(map)), m_scale(scale), m_uniform(uniform_radiance), m_rotation_deg(rotation_deg) {
    const double a = double(rotation_deg) * kPi / 180.0;
    m_cos = float(std::cos(a));
    m_sin = float(std::sin(a));
    if (m_map) {
        const float map_l = luminance(m_scale * m_map->mean_radiance()), uniform_l = luminance(m_uniform);
        // A map scaled to black still gets sampled when nothing else is there, so that sampling
        // stays defined (power() is then 0 and the light sampler never picks it).
        m_map_probability = map_l + uniform_l > 0.f ? map_l / (map_l + uniform_l) : 1.f;
    }
}

LightSample EnvironmentLight::sample(const Vec3f& p, Vec2f u) const {
    LightSample s;
    s.distance = kInfinity;
    const float pm = m_map_probability;
    if (pm > 0.f && u.x < pm) {
        const Vec2f um(std::min(u.x / pm, 0x1.fffffep-1f), u.y);
        s.wi = map_to_world(m_map->sample(um).direction);
    } else {
        const Vec2f uu(pm > 0.f ? std::min((u.x - pm) / (1.f - pm), 0x1.fffffep-1f) : u.x, u.y);
        s.wi = sample_uniform_sphere(uu);
    }
    // Both read at wi: the mixture's pdf, and the sum of the two parts' radiance.
    s.pdf = pdf(p, s.wi);
    s.radiance = s.pdf > 0.f ? emitted(p, s.wi) : Vec3f(0.f);
    return s;
}

Vec3f EnvironmentLight::emitted(const Vec3f&, const Vec3f& w) const {
    if (!m_map) return m_uniform;
    return m_scale * m_map->radiance(world_to_map(w)) + m_uniform;
}

float EnvironmentLight::pdf(const Vec3f&, const Vec3f& w) const {
    const float pm = m_map_probability;
    const float uniform = pm < 1.f ? (1.f - pm) * uniform_sphere_pdf() : 0.f;
    return pm > 0.f ? pm * m_map->pdf(world_to_map(w)) + uniform : uniform;
}

Vec3f EnvironmentLight::mean_radiance() const {
    return m_map ? m_scale * m_map->mean_radiance() + m_uniform : m_uniform;
}

float EnvironmentLight::power(float scene_radius_mm) const {
    const float r = scene_radius_mm * kMetresPerMm;
    return 4.f * kPiF * kPiF * r * r * luminance(mean_radiance());
}

}  // namespace voxray
