// The participating medium the path tracer sees in a volume ([volume.medium]): extinction
// sigma_t (per mm) and single-scattering albedo as functions of the value, the phase function,
// and the surface-like scattering at strong gradients. Two forms (docs/path-tracing.md):
//
//  * from the ray caster's classification (the default): sigma_t = -ln(1 - alpha(f, |grad f|))
//    x density_scale / l, with alpha the [volume.opacity] classifier's opacity for the opacity
//    unit distance l (mm), so one transfer function gives the same look in both integrators;
//    the albedo is the [volume.material] colour at f.
//  * physical: sigma_t and albedo given directly as piecewise-linear functions of the value,
//    clamped beyond their end points (`sigma_t = [{value, sigma_t}]`, `albedo = [{value, color}]`
//    or one colour), for users who know their medium.
//
// classification = "post" (default) reconstructs the value at a point and classifies it;
// "pre" classifies each voxel and interpolates sigma_t trilinearly -- what OpenVDB fog volumes
// and Cycles do, so a scene converted for them renders the same (the albedo stays post).
#pragma once

#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray {

enum class PhaseKind { isotropic, henyey_greenstein };
enum class MediumClassification { post, pre };

// How free flights and shadow rays cross the medium: null-collision delta and ratio tracking
// over the majorant grid (any medium), or exact optical depth (a pre-classified sigma_t grid
// reconstructed trilinearly: the optical depth across a voxel is a closed-form quartic).
// automatic = analytic where it applies, delta elsewhere.
enum class MediumTracking { automatic, delta, analytic };

// An opacity of 1 would be an infinite extinction; alpha is capped here, so the thickest
// classified material has sigma_t = -ln(1e-4) / l = 9.2 / l: opaque within a unit distance.
constexpr float kMediumAlphaCap = 1.f - 1e-4f;

// y(value), linear between increasing control values, constant beyond the ends. T is float or Vec3f.
template <class T>
class PiecewiseLinear {
public:
    struct Point {
        float value;
        T y;
    };

    PiecewiseLinear() = default;
    explicit PiecewiseLinear(std::vector<Point> points) : m_points(std::move(points)) {}

    T operator()(float f) const {
        const size_t n = m_points.size();
        if (!(f > m_points[0].value)) return m_points[0].y;  // NaN reads the first point
        if (f >= m_points[n - 1].value) return m_points[n - 1].y;
        size_t i = 0;
        while (i + 2 < n && f >= m_points[i + 1].value) ++i;
        const Point& a = m_points[i];
        const Point& b = m_points[i + 1];
        const float w = (f - a.value) / (b.value - a.value);
        return a.y + w * (b.y - a.y);
    }

    // The largest y over [lo, hi] (scalar): linear pieces peak at their ends.
    float max_over(float lo, float hi) const
        requires std::is_same_v<T, float>
    {
        float m = std::max((*this)(lo), (*this)(hi));
        for (const Point& p : m_points)
            if (p.value > lo && p.value < hi) m = std::max(m, p.y);
        return m;
    }

    const std::vector<Point>& points() const { return m_points; }

private:
    std::vector<Point> m_points;
};

struct MediumDesc {
    SourceLoc loc;                    // the [volume.medium] table (or the volume's, when absent)
    float density_scale = 1.f;        // multiplies sigma_t in both forms
    PhaseKind phase = PhaseKind::isotropic;
    float g = 0.f;                    // Henyey-Greenstein asymmetry, (-1, 1); > 0 scatters forward
    std::optional<PiecewiseLinear<float>> sigma_t;  // per mm; absent: from the opacity classifier
    std::optional<PiecewiseLinear<Vec3f>> albedo;   // absent: the material colour
    MediumClassification classification = MediumClassification::post;
    // Surface-like scattering (Kroes et al. 2012, Exposure Render's hybrid scattering): at a
    // scattering event, scatter by a BRDF about the gradient normal with probability
    // 1 - exp(-surface_scattering * |grad f|_n) (|grad f| normalised by the volume's largest),
    // instead of the phase function; 0 = off.
    float surface_scattering = 0.f;
    float surface_roughness = 0.35f;  // of that BRDF (GGX alpha = roughness^2)
    float surface_specular = 0.04f;   // its specular reflectance at normal incidence
    // Voxels per edge of the majorant grid's cells: smaller cells bound sigma_t more tightly
    // (fewer null collisions) at the price of more DDA steps and memory.
    int majorant_cell = 4;
    MediumTracking tracking = MediumTracking::automatic;
    // > 0: a coloured absorber instead (path/coloured_absorber.h): it absorbs per channel by
    // render.mode = "absorption"'s extinction, the material colour the transmittance of a layer
    // this thick (mm), and never scatters.
    float absorption_length = 0.f;
};

}  // namespace voxray
