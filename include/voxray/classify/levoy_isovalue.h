// Levoy's isovalue contour surfaces (seed 003 §4.3.2; Levoy 1988): each isovalue f_v is drawn
// as a shell of thickness r_v voxels whose opacity falls off with the distance to the isosurface,
// estimated as |f_v - f| / |grad f|:
//     alpha_v                                  |grad f| = 0 and f = f_v
//     alpha_v (1 - |f_v - f| / (r_v |grad f|))  |grad f| > 0 and |f_v - f| <= r_v |grad f|
//     0                                        otherwise
// and several isovalues combine as 1 - prod(1 - alpha_n).
//
// |grad f| here is the raw gradient magnitude in value per voxel, so that r_v is a thickness in
// voxels. The integrator passes the normalised magnitude g_n = |grad f| / G_max in [0, 1]; the
// scene builder tells the classifier G_max with set_gradient_max() (value per voxel of the
// smallest spacing). Until then G_max = 0 and every sample counts as zero-gradient. g_n is
// clamped to [0, 1] (NaN to 0) first: interpolated gradients can exceed the largest voxel gradient a
// little, and the clamp is what makes max_alpha() an honest bound for empty-space skipping.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace voxray {

struct Isovalue {
    float value = 0.f;
    float alpha = 1.f;      // in [0, 1]
    float thickness = 1.f;  // r_v, voxels, > 0
};

class LevoyIsovalueClassifier {
public:
    static constexpr bool needs_gradient = true;

    LevoyIsovalueClassifier() = default;
    // Throws voxray::Error if there is no isovalue, a value is not finite, an alpha is outside
    // [0, 1] or a thickness is not positive.
    explicit LevoyIsovalueClassifier(std::vector<Isovalue> isovalues);

    float operator()(float value, float gradient_magnitude) const {
        if (!(value == value)) return 0.f;  // NaN
        const float g = (gradient_magnitude > 0.f ? std::min(gradient_magnitude, 1.f) : 0.f) * m_gradient_max;
        float transparency = 1.f;
        for (const Isovalue& iso : m_isovalues) transparency *= 1.f - single(iso, value, g);
        return 1.f - transparency;
    }

    // One isovalue's term; g is the raw magnitude (value per voxel).
    static float single(const Isovalue& iso, float value, float g) {
        const float d = std::fabs(iso.value - value);
        if (!(g > 0.f)) return d == 0.f ? iso.alpha : 0.f;  // the seed's first case, exactly
        const float reach = iso.thickness * g;
        if (!(d <= reach)) return 0.f;
        return iso.alpha * std::max(0.f, 1.f - d / reach);
    }

    float max_alpha(float lo, float hi) const;

    // G_max in value per voxel; negative or non-finite values count as 0.
    void set_gradient_max(float g) { m_gradient_max = std::isfinite(g) && g > 0.f ? g : 0.f; }
    float gradient_max() const { return m_gradient_max; }
    const std::vector<Isovalue>& isovalues() const { return m_isovalues; }

private:
    std::vector<Isovalue> m_isovalues;
    float m_gradient_max = 0.f;
};

}  // namespace voxray
