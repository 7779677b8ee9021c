// SphereLight: cone sampling from outside, the uniform sphere from inside, and the analytic
// ray-sphere intersection (sphere_light.h).
#include "voxray/shading/lights/sphere_light.h"

#include <cmath>

namespace voxray {

SphereLight::Cone SphereLight::cone_from(const Vec3f& p) const {
    Cone c;
    const Vec3f v = m_centre - p;
    const float d2 = glm::dot(v, v), r2 = m_radius * m_radius;
    if (d2 <= r2) {
        c.inside = true;
        return c;
    }
    c.distance = std::sqrt(d2);
    c.axis = v / c.distance;
    const float sin2 = r2 / d2;
    c.one_minus_cos = sin2 / (1.f + safe_sqrt(1.f - sin2));  // = 1 - sqrt(1 - sin2), no cancellation
    c.chord = std::sqrt(2.f * c.one_minus_cos);
    return c;
}

LightSample SphereLight::sample(const Vec3f& p, Vec2f u) const {
    LightSample s;
    const Cone cone = cone_from(p);
    s.radiance = m_radiance;
    if (cone.inside) {
        s.wi = sample_uniform_sphere(u);
        s.pdf = uniform_sphere_pdf();
        float t = 0.f;
        s.distance = intersect(Ray{p, s.wi}, kInfinity, t) ? t : 0.f;
        return s;
    }
    const Vec3f local = sample_uniform_cone(u, cone.one_minus_cos);
    s.wi = Frame::from_normal(cone.axis).to_world(local);
    s.pdf = uniform_cone_pdf(cone.one_minus_cos);
    // The near crossing along wi at angle theta off the axis: d cos - sqrt(r^2 - d^2 sin^2),
    // with sin^2 taken from the local direction (exact for small angles).
    const float sin2 = local.x * local.x + local.y * local.y;
    s.distance = cone.distance * local.z - safe_sqrt(m_radius * m_radius - cone.distance * cone.distance * sin2);
    return s;
}

bool SphereLight::intersect(const Ray& ray, float tmax, float& t) const {
    // b and the discriminant from the perpendicular offset h (Haines et al., Ray Tracing Gems
    // ch. 7): r^2 - |h|^2 keeps its precision for a small sphere far away, where b^2 - c cancels.
    const Vec3f oc = ray.origin - m_centre;
    const float b = glm::dot(oc, ray.dir);
    const Vec3f h = oc - b * ray.dir;
    const float disc = m_radius * m_radius - glm::dot(h, h);
    if (disc < 0.f) return false;
    const float c = glm::dot(oc, oc) - m_radius * m_radius;
    // The root of larger magnitude without cancellation, the other from the product c.
    const float q = -b - std::copysign(std::sqrt(disc), b);
    float t0 = q, t1 = q != 0.f ? c / q : 0.f;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > 0.f && t0 < tmax) {
        t = t0;
        return true;
    }
    if (t1 > 0.f && t1 < tmax) {
        t = t1;
        return true;
    }
    return false;
}

Vec3f SphereLight::emitted(const Vec3f& p, const Vec3f& w) const {
    const Cone cone = cone_from(p);
    return cone.inside || in_cone(w, cone.axis, cone.chord) ? m_radiance : Vec3f(0.f);
}

float SphereLight::pdf(const Vec3f& p, const Vec3f& w) const {
    const Cone cone = cone_from(p);
    if (cone.inside) return uniform_sphere_pdf();
    return in_cone(w, cone.axis, cone.chord) ? uniform_cone_pdf(cone.one_minus_cos) : 0.f;
}

float SphereLight::power(float) const {
    const float r = m_radius * kMetresPerMm;
    return luminance(m_radiance) * kPiF * 4.f * kPiF * r * r;
}

}  // namespace voxray
