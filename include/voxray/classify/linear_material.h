// Linear material classification with the transition parameter p (seed 003 §4.4): the same
// plateau-then-ramp as LinearOpacity (see its header for the reading of the printed formula),
// applied to every component of the material. Outside [f_1, f_N] the material is zero (black,
// no reflection), as the seed states.
#pragma once

#include <memory>
#include <vector>

#include "voxray/classify/material.h"
#include "voxray/colour/colour_spaces.h"

namespace voxray {

class Spectrum;

struct MaterialPoint {
    float value = 0.f;
    Material material;
    float p = 0.f;
    // material.color as a reflectance spectrum when the scene gives one (spectral mode);
    // material.color is then its Rec.709 colour under D65.
    std::shared_ptr<const Spectrum> spectrum;
};

class LinearMaterial {
public:
    LinearMaterial() = default;
    explicit LinearMaterial(std::vector<MaterialPoint> points);  // same checks as LinearOpacity

    Material operator()(float f) const {
        const size_t n = m_points.size();
        if (!(f >= m_points[0].value && f <= m_points[n - 1].value)) return Material{};
        size_t i = 0;
        while (i + 1 < n && f >= m_points[i + 1].value) ++i;
        if (i + 1 == n) return m_points[i].material;
        const MaterialPoint& a = m_points[i];
        const MaterialPoint& b = m_points[i + 1];
        const float t = a.value + a.p * (b.value - a.value);
        if (f < t || b.value <= t) return a.material;
        const float w = (f - t) / (b.value - t);
        Material m = Material::mix(a.material, b.material, w);
        if (!m_luv.empty()) m.color = luv_mix(i, w);
        return m;
    }

    const std::vector<MaterialPoint>& points() const { return m_points; }

    // film.colour = "luv": the colour between two control points is interpolated in CIE L*u*v*
    // (reference white: the working space's, Y = 1; D65 for Rec.709) instead of linearly, then
    // converted back to the working space for shading and compositing. Only the interpolation
    // is non-linear; the control points' own colours are unchanged (docs/colour.md).
    void interpolate_colour_in_luv(ColourSpace working = ColourSpace::linear_rec709);
    bool colour_in_luv() const { return !m_luv.empty(); }

private:
    Vec3f luv_mix(size_t i, float w) const;  // Rec.709 of the L*u*v* mix of points i and i + 1

    std::vector<MaterialPoint> m_points;
    std::vector<Vec3d> m_luv;  // per point, when interpolating in L*u*v*
    Mat3d m_luv_to_rgb{1.0};   // XYZ -> the working space
    Vec3d m_luv_white{1.0};    // its white's XYZ
};

}  // namespace voxray
