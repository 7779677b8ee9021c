#include <algorithm>
#include <cmath>
#include <string>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/linear_opacity.h"
#include "voxray/colour/cie_lab_luv.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

// Shared validation of control-point lists: the classifiers are undefined otherwise.
template <class Point>
void check_points(const std::vector<Point>& points, const char* what) {
    if (points.size() < 2)
        throw Error(std::string(what) + ": needs at least two control points, got " + std::to_string(points.size()));
    for (size_t i = 0; i < points.size(); ++i) {
        const Point& pt = points[i];
        if (!std::isfinite(pt.value))
            throw Error(std::string(what) + ": point " + std::to_string(i + 1) + " has a non-finite value");
        if (!(pt.p >= 0.f && pt.p <= 1.f))
            throw Error(std::string(what) + ": point " + std::to_string(i + 1) + ": p must be in [0, 1], got " +
                        std::to_string(pt.p));
        if (i > 0 && !(points[i - 1].value < pt.value))
            throw Error(std::string(what) + ": point values must increase strictly; point " + std::to_string(i + 1) +
                        " (" + std::to_string(pt.value) + ") is not above point " + std::to_string(i) + " (" +
                        std::to_string(points[i - 1].value) + ")");
    }
}

}  // namespace

LinearOpacity::LinearOpacity(std::vector<OpacityPoint> points) : m_points(std::move(points)) {
    check_points(m_points, "linear opacity");
    for (size_t i = 0; i < m_points.size(); ++i)
        if (!(m_points[i].alpha >= 0.f && m_points[i].alpha <= 1.f))
            throw Error("linear opacity: point " + std::to_string(i + 1) + ": alpha must be in [0, 1], got " +
                        std::to_string(m_points[i].alpha));
}

float LinearOpacity::max_alpha(float lo, float hi) const {
    const size_t n = m_points.size();
    if (hi < m_points[0].value || lo > m_points[n - 1].value) return 0.f;
    // alpha is monotone within each segment, so the endpoints of every overlapped segment
    // bound it from above.
    float best = 0.f;
    for (size_t i = 0; i + 1 < n; ++i) {
        if (m_points[i + 1].value < lo || m_points[i].value > hi) continue;
        best = std::max({best, m_points[i].alpha, m_points[i + 1].alpha});
    }
    if (hi >= m_points[n - 1].value) best = std::max(best, m_points[n - 1].alpha);
    return best;
}

LinearMaterial::LinearMaterial(std::vector<MaterialPoint> points) : m_points(std::move(points)) {
    check_points(m_points, "linear material");
}

void LinearMaterial::interpolate_colour_in_luv(ColourSpace working) {
    const Mat3d to_xyz = rgb_to_xyz(working);
    m_luv_to_rgb = xyz_to_rgb(working);
    m_luv_white = xy_to_xyz(white_point(working));
    m_luv.clear();
    for (const MaterialPoint& p : m_points) {
        const Luv c = xyz_to_luv(to_xyz * Vec3d(p.material.color), m_luv_white);
        m_luv.emplace_back(c.L, c.u, c.v);
    }
}

Vec3f LinearMaterial::luv_mix(size_t i, float w) const {
    const Vec3d m = glm::mix(m_luv[i], m_luv[i + 1], double(w));
    return Vec3f(m_luv_to_rgb * luv_to_xyz(Luv{m.x, m.y, m.z}, m_luv_white));
}

}  // namespace voxray
