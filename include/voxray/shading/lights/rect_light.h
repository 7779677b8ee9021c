// A rectangular (in general parallelogram) area light of uniform radiance L (W/m^2/sr): centre
// c and full edge vectors edge_u, edge_v, corners c +- edge_u/2 +- edge_v/2. It emits from the
// side cross(edge_u, edge_v) points to, or from both sides when two_sided.
//
// sample() draws directions uniformly in the solid angle the rect subtends (spherical_rect.h:
// pdf = 1 / solid angle) when the edges are perpendicular and the solid angle is at least
// 1e-4 sr; otherwise -- a parallelogram, a small or far rect -- it picks a point uniformly by
// area and converts to solid angle (pdf = d^2 / (|cos| A)). pdf() makes the same choice from p,
// so it is the sampler's true density for any ray that hits the rect, from either side;
// emitted() and a sample's radiance read 0 behind a one-sided light. Points in the rect's plane
// get pdf 0 (no sample).
#pragma once

#include <optional>

#include "voxray/core/sampling.h"
#include "voxray/shading/lights/light_sample.h"
#include "voxray/shading/lights/spherical_rect.h"

namespace voxray {

class RectLight {
public:
    RectLight(const Vec3f& centre, const Vec3f& edge_u, const Vec3f& edge_v, const Vec3f& radiance, bool two_sided);

    LightSample sample(const Vec3f& p, Vec2f u) const;
    bool intersect(const Ray& ray, float tmax, float& t) const;
    Vec3f emitted(const Vec3f& p, const Vec3f& w) const;
    float pdf(const Vec3f& p, const Vec3f& w) const;
    bool is_delta() const { return false; }
    bool is_infinite() const { return false; }
    float power(float) const;  // W: pi L A (twice that when two-sided), A in m^2

    Vec3f centre() const { return m_corner + 0.5f * (m_edge_u + m_edge_v); }
    const Vec3f& normal() const { return m_normal; }  // unit, the front side
    float area() const { return m_area; }             // mm^2
    const Vec3f& radiance() const { return m_radiance; }
    bool two_sided() const { return m_two_sided; }
    // The spherical rectangle seen from p when sample() uses it there; nullopt: area sampling.
    std::optional<SphericalRect> spherical_from(const Vec3f& p) const;

private:
    // Does the ray (p, w) hit the rect before tmax, and where (t)?
    bool hit(const Vec3f& p, const Vec3f& w, float tmax, float& t) const;
    // Radiance leaving the rect towards a viewer on the side w comes from (w: viewer -> rect).
    Vec3f radiance_towards(const Vec3f& w) const {
        return m_two_sided || glm::dot(w, m_normal) < 0.f ? m_radiance : Vec3f(0.f);
    }

    Vec3f m_corner, m_edge_u, m_edge_v;
    Vec3f m_cross;      // cross(edge_u, edge_v): |.| = area
    Vec3f m_normal;
    float m_area;
    float m_inv_cross2;  // 1 / |cross|^2, for the edge coordinates of a hit
    Vec3f m_radiance;
    bool m_two_sided;
    bool m_perpendicular = false;  // a true rectangle: spherical sampling applies
    float m_plane_eps = 0.f;       // mm: points this close to the plane sample by area (pdf 0)
};

}  // namespace voxray
