// The sky seen by escaping rays: a uniform radiance (an `environment` light without a map, and
// every `ambient` light, summed), plus at most one lat-long map times its scale (colour x
// intensity) turned by rotation_deg about world +z.
//
// Rotation: a positive angle turns the map counter-clockwise seen from above (right-handed
// about +z), so what the unrotated map shows along +x appears along +y after 90 degrees.
//
// With both parts, sampling is one mixture: the map's importance sampling with probability
// p = its share of the mean luminance, the uniform sphere otherwise, and pdf() the same mixture
// p pdf_map + (1 - p) / (4 pi), so texels the map leaves black still get the ambient term's
// samples. Radiance and pdf of a sample are re-read at its direction, as for the map alone.
#pragma once

#include <memory>

#include "voxray/core/sampling.h"
#include "voxray/shading/lights/environment_map.h"
#include "voxray/shading/lights/light_sample.h"

namespace voxray {

class EnvironmentLight {
public:
    // A uniform sky of radiance L (W/m^2/sr).
    explicit EnvironmentLight(const Vec3f& uniform_radiance);
    // A map times scale, turned by rotation_deg, plus a uniform radiance (0 for none).
    EnvironmentLight(std::shared_ptr<const EnvironmentMap> map, const Vec3f& scale, float rotation_deg,
                     const Vec3f& uniform_radiance = Vec3f(0.f));

    LightSample sample(const Vec3f& p, Vec2f u) const;
    bool intersect(const Ray&, float, float&) const { return false; }
    Vec3f emitted(const Vec3f& p, const Vec3f& w) const;
    float pdf(const Vec3f& p, const Vec3f& w) const;
    bool is_delta() const { return false; }
    bool is_infinite() const { return true; }
    // W: the power crossing a disk of the scene's radius, pi R^2 \int L dw = 4 pi^2 R^2 mean L.
    float power(float scene_radius_mm) const;

    // The mean radiance over all directions (W/m^2/sr): the ray caster's ambient light.
    Vec3f mean_radiance() const;
    const EnvironmentMap* map() const { return m_map.get(); }
    const Vec3f& scale() const { return m_scale; }
    const Vec3f& uniform_radiance() const { return m_uniform; }
    float rotation_deg() const { return m_rotation_deg; }
    float map_probability() const { return m_map_probability; }
    size_t size_bytes() const { return m_map ? m_map->size_bytes() : 0; }

    // The rotation between world and map frames (about +z).
    Vec3f world_to_map(const Vec3f& w) const {
        return Vec3f(m_cos * w.x + m_sin * w.y, -m_sin * w.x + m_cos * w.y, w.z);
    }
    Vec3f map_to_world(const Vec3f& m) const {
        return Vec3f(m_cos * m.x - m_sin * m.y, m_sin * m.x + m_cos * m.y, m.z);
    }

private:
    std::shared_ptr<const EnvironmentMap> m_map;  // shared: the scene loads each map once
    Vec3f m_scale{1.f};
    Vec3f m_uniform{0.f};
    float m_rotation_deg = 0.f;
    float m_cos = 1.f, m_sin = 0.f;
    float m_map_probability = 0.f;  // of drawing from the map rather than the uniform sphere
};

}  // namespace voxray
