// SphericalRect: the spherical rectangle's angles and its area-preserving inversion
// (spherical_rect.h; the paper's section 3 and its Algorithm 1, in our own notation).
#include "voxray/shading/lights/spherical_rect.h"

#include <algorithm>
#include <cmath>

namespace voxray {

SphericalRect::SphericalRect(const Vec3f& p, const Vec3f& corner, const Vec3f& ex, const Vec3f& ey) {
    m_o = glm::dvec3(p);
    const glm::dvec3 ex_d(ex), ey_d(ey);
    const double ex_len = glm::length(ex_d), ey_len = glm::length(ey_d);
    m_x = ex_d / ex_len;
    m_y = ey_d / ey_len;
    m_z = glm::cross(m_x, m_y);
    const glm::dvec3 d = glm::dvec3(corner) - m_o;
    m_x0 = glm::dot(d, m_x);
    m_y0 = glm::dot(d, m_y);
    m_z0 = glm::dot(d, m_z);
    // Work from the side where the rectangle lies at negative z: the formulas below assume it.
    if (m_z0 > 0.0) {
        m_z = -m_z;
        m_z0 = -m_z0;
    }
    m_x1 = m_x0 + ex_len;
    m_y1 = m_y0 + ey_len;
    // The normals of the four planes through p and an edge, written out for the axis-aligned
    // corners (x0|x1, y0|y1, z0), and the spherical rectangle's interior angles between them.
    const glm::dvec3 n0 = glm::normalize(glm::dvec3(0.0, m_z0, -m_y0));
    const glm::dvec3 n1 = glm::normalize(glm::dvec3(-m_z0, 0.0, m_x1));
    const glm::dvec3 n2 = glm::normalize(glm::dvec3(0.0, -m_z0, m_y1));
    const glm::dvec3 n3 = glm::normalize(glm::dvec3(m_z0, 0.0, -m_x0));
    auto angle = [](const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(-glm::dot(a, b), -1.0, 1.0)); };
    const double g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
    m_b0 = n0.z;
    m_b1 = n2.z;
    m_k = 2.0 * kPi - g2 - g3;
    m_solid_angle = std::max(0.0, g0 + g1 - m_k);  // Girard: the angles' excess over 2 pi
}

Vec3f SphericalRect::sample(Vec2f u) const {
    // u.x picks the x of the point by the solid angle to its left (an angle in (k, k + S)),
    // u.y the y along that column by the column's own solid angle.
    const double au = double(u.x) * m_solid_angle + m_k;
    const double sin_au = std::sin(au);
    const double fu = sin_au != 0.0 ? (std::cos(au) * m_b0 - m_b1) / sin_au : 0.0;
    double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + m_b0 * m_b0);
    cu = std::clamp(cu, -1.0, 1.0);
    const double sin_cu = std::sqrt(std::max(0.0, 1.0 - cu * cu));
    const double xu = std::clamp(sin_cu > 0.0 ? -(cu * m_z0) / sin_cu : m_x1, m_x0, m_x1);
    const double d = std::sqrt(xu * xu + m_z0 * m_z0);
    const double h0 = m_y0 / std::sqrt(d * d + m_y0 * m_y0), h1 = m_y1 / std::sqrt(d * d + m_y1 * m_y1);
    const double hv = h0 + double(u.y) * (h1 - h0), hv2 = hv * hv;
    const double yv = hv2 < 1.0 - 1e-12 ? std::clamp(hv * d / std::sqrt(1.0 - hv2), m_y0, m_y1) : m_y1;
    return Vec3f(m_o + xu * m_x + yv * m_y + m_z0 * m_z);
}

}  // namespace voxray
