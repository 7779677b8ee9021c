// Linear material classification with the transition parameter p (seed 003 §4.4): the same
// plateau-then-ramp as LinearOpacity (see its header for the reading of the printed formula),
// applied to every component of the material. Outside [f_1, f_N] the material is zero (black,
// no reflection), as the seed states.
#pragma once

#include <vector>

#include "voxray/classify/material.h"

namespace voxray {

struct MaterialPoint {
    float value = 0.f;
    Material material;
    float p = 0.f;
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
        return Material::mix(a.material, b.material, (f - t) / (b.value - t));
    }

    const std::vector<MaterialPoint>& points() const { return m_points; }

private:
    std::vector<MaterialPoint> m_points;
};

}  // namespace voxray
