// Construction checks and empty-space bounds of the two Levoy classifiers.
#include <algorithm>
#include <cmath>
#include <string>

#include "voxray/classify/levoy_boundary.h"
#include "voxray/classify/levoy_isovalue.h"
#include "voxray/core/error.h"

namespace voxray {

LevoyIsovalueClassifier::LevoyIsovalueClassifier(std::vector<Isovalue> isovalues) : m_isovalues(std::move(isovalues)) {
    if (m_isovalues.empty()) throw Error("levoy-isovalue opacity: needs at least one isovalue");
    for (size_t i = 0; i < m_isovalues.size(); ++i) {
        const Isovalue& iso = m_isovalues[i];
        const std::string where = "levoy-isovalue opacity: isovalue " + std::to_string(i + 1);
        if (!std::isfinite(iso.value)) throw Error(where + " has a non-finite value");
        if (!(iso.alpha >= 0.f && iso.alpha <= 1.f))
            throw Error(where + ": alpha must be in [0, 1], got " + std::to_string(iso.alpha));
        if (!(iso.thickness > 0.f && std::isfinite(iso.thickness)))
            throw Error(where + ": thickness must be positive, got " + std::to_string(iso.thickness));
    }
}

float LevoyIsovalueClassifier::max_alpha(float lo, float hi) const {
    // With g_n clamped to 1 the raw magnitude never exceeds G_max, and each term is largest at
    // the value in [lo, hi] nearest to f_v and the steepest gradient. 1 - prod(1 - a_n) grows
    // with every a_n, so bounding the terms one by one bounds the combination.
    float transparency = 1.f;
    for (const Isovalue& iso : m_isovalues) {
        const float d = iso.value < lo ? lo - iso.value : (iso.value > hi ? iso.value - hi : 0.f);
        float bound = d == 0.f ? iso.alpha : 0.f;
        const float reach = iso.thickness * m_gradient_max;
        if (d > 0.f && d < reach) bound = iso.alpha * (1.f - d / reach);
        // Headroom for rounding in operator(); zero stays zero so transparent cells stay skipped.
        if (bound > 0.f) bound = std::min(iso.alpha, bound * (1.f + 1e-5f) + 1e-6f);
        transparency *= 1.f - bound;
    }
    // Float products and 1 - x are monotone, so combining the bounds in operator()'s order
    // keeps them above the combined alphas.
    return 1.f - transparency;
}

namespace {

LinearOpacity boundary_ramp(const std::vector<BoundaryPoint>& points) {
    if (points.size() < 2)
        throw Error("levoy-boundary opacity: needs at least two points, got " + std::to_string(points.size()));
    std::vector<OpacityPoint> ramp;
    for (const BoundaryPoint& p : points) ramp.push_back({p.value, p.alpha, 0.f});
    try {
        return LinearOpacity(std::move(ramp));
    } catch (const Error& e) {
        // Same checks as the linear classifier; say whose they are.
        throw Error(std::string("levoy-boundary opacity: ") + e.what());
    }
}

}  // namespace

LevoyBoundaryClassifier::LevoyBoundaryClassifier(std::vector<BoundaryPoint> points, float h)
    : m_ramp(boundary_ramp(points)) {
    if (!(h > 0.f && std::isfinite(h))) throw Error("levoy-boundary opacity: h must be positive, got " + std::to_string(h));
    m_inv_h = 1.f / h;
    if (!std::isfinite(m_inv_h)) throw Error("levoy-boundary opacity: h is too small, got " + std::to_string(h));
}

}  // namespace voxray
