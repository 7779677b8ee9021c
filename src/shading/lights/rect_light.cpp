// RectLight: spherical-rectangle sampling where it pays, area sampling converted to solid angle
// elsewhere, and the ray-parallelogram test (rect_light.h).
#include "voxray/shading/lights/rect_light.h"

#include <cmath>

namespace voxray {

namespace {

// A hit this far outside [0, 1] in edge coordinates still counts: the float error of a point
// sampled on an edge, re-found from p along wi, must not make pdf(p, wi) read 0. It widens the
// rect by 1e-5 of its edges (4e-5 in area), far below any test tolerance.
constexpr float kEdgeSlack = 1e-5f;

// Below this solid angle (sr; a 10 mm square at 1 m) area sampling's d^2 / cos hardly varies
// over the rect, so its samples are as good and cost no trigonometry.
constexpr double kMinSphericalSolidAngle = 1e-4;

}  // namespace

RectLight::RectLight(const Vec3f& centre, const Vec3f& edge_u, const Vec3f& edge_v, const Vec3f& radiance,
                     bool two_sided)
    : m_corner(centre - 0.5f * (edge_u + edge_v)), m_edge_u(edge_u), m_edge_v(edge_v),
      m_cross(glm::cross(edge_u, edge_v)), m_radiance(radiance), m_two_sided(two_sided) {
    m_area = glm::length(m_cross);
    m_normal = m_cross / m_area;
    m_inv_cross2 = 1.f / glm::dot(m_cross, m_cross);
    const float lu = glm::length(edge_u), lv = glm::length(edge_v);
    m_perpendicular = std::abs(glm::dot(edge_u, edge_v)) <= 1e-5f * lu * lv;
    m_plane_eps = 1e-6f * std::max(lu, lv);
}

std::optional<SphericalRect> RectLight::spherical_from(const Vec3f& p) const {
    if (!m_perpendicular || std::abs(glm::dot(p - m_corner, m_normal)) <= m_plane_eps) return std::nullopt;
    SphericalRect sr(p, m_corner, m_edge_u, m_edge_v);
    if (!(sr.solid_angle() >= kMinSphericalSolidAngle)) return std::nullopt;
    return sr;
}

LightSample RectLight::sample(const Vec3f& p, Vec2f u) const {
    LightSample s;
    if (const std::optional<SphericalRect> sr = spherical_from(p)) {
        const Vec3f v = sr->sample(u) - p;
        s.distance = glm::length(v);
        if (!(s.distance > 0.f)) return s;
        s.wi = v / s.distance;
        s.pdf = float(1.0 / sr->solid_angle());
        s.radiance = radiance_towards(s.wi);
        return s;
    }
    const Vec3f q = m_corner + u.x * m_edge_u + u.y * m_edge_v;
    const Vec3f v = q - p;
    const float d2 = glm::dot(v, v);
    if (!(d2 > 0.f)) return s;
    s.distance = std::sqrt(d2);
    s.wi = v / s.distance;
    const float cos_light = std::abs(glm::dot(s.wi, m_normal));
    if (!(cos_light > 0.f)) return s;  // p in the rect's plane: the density is infinite
    s.pdf = d2 / (cos_light * m_area);
    s.radiance = radiance_towards(s.wi);
    return s;
}

bool RectLight::hit(const Vec3f& p, const Vec3f& w, float tmax, float& t) const {
    const float denom = glm::dot(w, m_cross);
    if (denom == 0.f) return false;
    const float th = glm::dot(m_corner - p, m_cross) / denom;
    if (!(th > 0.f && th < tmax)) return false;
    // Edge coordinates (a, b) of the hit q = corner + a edge_u + b edge_v: crossing with one
    // edge leaves the other's coefficient times cross(edge_u, edge_v).
    const Vec3f q = p + th * w - m_corner;
    const float a = glm::dot(glm::cross(q, m_edge_v), m_cross) * m_inv_cross2;
    const float b = glm::dot(glm::cross(m_edge_u, q), m_cross) * m_inv_cross2;
    if (a < -kEdgeSlack || a > 1.f + kEdgeSlack || b < -kEdgeSlack || b > 1.f + kEdgeSlack) return false;
    t = th;
    return true;
}

bool RectLight::intersect(const Ray& ray, float tmax, float& t) const { return hit(ray.origin, ray.dir, tmax, t); }

Vec3f RectLight::emitted(const Vec3f& p, const Vec3f& w) const {
    float t;
    return hit(p, w, kInfinity, t) ? radiance_towards(w) : Vec3f(0.f);
}

float RectLight::pdf(const Vec3f& p, const Vec3f& w) const {
    float t;
    if (!hit(p, w, kInfinity, t)) return 0.f;
    // The same choice of strategy as sample() makes from p.
    if (const std::optional<SphericalRect> sr = spherical_from(p)) return float(1.0 / sr->solid_angle());
    const float cos_light = std::abs(glm::dot(w, m_normal));
    return cos_light > 0.f ? t * t / (cos_light * m_area) : 0.f;
}

float RectLight::power(float) const {
    const float a = m_area * kMetresPerMm * kMetresPerMm;
    return luminance(m_radiance) * kPiF * a * (m_two_sided ? 2.f : 1.f);
}

}  // namespace voxray
