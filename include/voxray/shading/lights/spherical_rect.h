// Uniform sampling of the solid angle a rectangle subtends (Urena, Fajardo and King 2013, "An
// Area-Preserving Parametrization for Spherical Rectangles"): every direction towards the
// rectangle is drawn with density 1 / solid_angle, so a rect light close to a surface -- where
// area sampling's d^2 / cos swings over orders of magnitude -- adds no variance of its own.
//
// Set up once per shading point (in double: the solid angle is a sum of four angles near pi/2
// minus 2 pi, which float would cancel away for a small rect), then sample() maps [0, 1)^2 onto
// points of the rectangle. The rectangle's edges must be perpendicular.
#pragma once

#include <glm/glm.hpp>

#include "voxray/core/math.h"

namespace voxray {

class SphericalRect {
public:
    // From p, towards the rectangle corner + [0, 1] ex + [0, 1] ey (ex perpendicular to ey).
    SphericalRect(const Vec3f& p, const Vec3f& corner, const Vec3f& ex, const Vec3f& ey);

    double solid_angle() const { return m_solid_angle; }
    // A point on the rectangle, uniform in the solid angle seen from p.
    Vec3f sample(Vec2f u) const;

private:
    glm::dvec3 m_o, m_x, m_y, m_z;      // p and the rectangle's frame (z towards p's side, negated)
    double m_x0, m_x1, m_y0, m_y1, m_z0; // the rectangle in that frame, z0 <= 0
    double m_b0, m_b1, m_k;
    double m_solid_angle = 0.0;
};

}  // namespace voxray
