// Construction checks, widget evaluation and empty-space bounds of the 1-D and 2-D transfer
// functions.
#include <algorithm>
#include <cmath>
#include <string>

#include "voxray/classify/transfer_function_1d.h"
#include "voxray/classify/transfer_function_2d.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

bool unit(float x) { return x >= 0.f && x <= 1.f; }

std::string num(float x) { return std::to_string(x); }

}  // namespace

TransferFunction1D::TransferFunction1D(std::vector<TfPoint> points, Outside outside)
    : m_points(std::move(points)), m_clamp(outside == Outside::clamp) {
    if (m_points.size() < 2) throw Error("tf1d opacity: needs at least two points, got " + std::to_string(m_points.size()));
    for (size_t i = 0; i < m_points.size(); ++i) {
        const std::string where = "tf1d opacity: point " + std::to_string(i + 1);
        const TfPoint& p = m_points[i];
        if (!std::isfinite(p.value)) throw Error(where + " has a non-finite value");
        if (!unit(p.alpha)) throw Error(where + ": alpha must be in [0, 1], got " + num(p.alpha));
        if (i > 0 && p.value < m_points[i - 1].value)
            throw Error(where + ": values must not decrease (" + num(p.value) + " after " + num(m_points[i - 1].value) + ")");
        if (i > 1 && p.value == m_points[i - 2].value)
            throw Error(where + ": at most two points may share a value (a step), three have " + num(p.value));
    }
    if (m_points.front().value == m_points.back().value) throw Error("tf1d opacity: the points span no values");
}

float TransferFunction1D::max_alpha(float lo, float hi) const {
    const size_t n = m_points.size();
    float best = 0.f;
    if (m_clamp) {
        if (lo < m_points[0].value) best = m_points[0].alpha;
        if (hi > m_points[n - 1].value) best = std::max(best, m_points[n - 1].alpha);
    }
    for (size_t i = 0; i + 1 < n; ++i) {
        if (m_points[i + 1].value < lo || m_points[i].value > hi) continue;
        best = std::max({best, m_points[i].alpha, m_points[i + 1].alpha});
    }
    return best;
}

float Tf2dWidget::operator()(float f, float g) const {
    if (!(g >= g_lo && g <= g_hi)) return 0.f;
    // e: how far inside the widget the sample lies, 0 at an edge, 1 on the centre line.
    float e = 1.f;
    if (shape == Shape::box) {
        if (!(f >= value_lo && f <= value_hi)) return 0.f;
        const float hv = 0.5f * (value_hi - value_lo), hg = 0.5f * (g_hi - g_lo);
        if (hv > 0.f) e = std::min(e, std::min(f - value_lo, value_hi - f) / hv);
        if (hg > 0.f) e = std::min(e, std::min(g - g_lo, g_hi - g) / hg);
    } else {
        if (!(g > 0.f)) return 0.f;  // the apex: a single point
        const float span = half_width * g, d = std::fabs(f - value);
        if (!(d <= span)) return 0.f;
        if (span > 0.f) e = 1.f - d / span;
    }
    return soft > 0.f ? alpha * std::min(1.f, e / soft) : alpha;
}

TransferFunction2D::TransferFunction2D(std::vector<Tf2dWidget> widgets) : m_widgets(std::move(widgets)) {
    if (m_widgets.empty()) throw Error("tf2d opacity: needs at least one widget");
    for (size_t i = 0; i < m_widgets.size(); ++i) {
        const Tf2dWidget& w = m_widgets[i];
        const std::string where = "tf2d opacity: widget " + std::to_string(i + 1);
        if (!unit(w.alpha)) throw Error(where + ": alpha must be in [0, 1], got " + num(w.alpha));
        if (!unit(w.soft)) throw Error(where + ": soft must be in [0, 1], got " + num(w.soft));
        if (!(unit(w.g_lo) && unit(w.g_hi) && w.g_lo <= w.g_hi))
            throw Error(where + ": gradient range must lie in [0, 1] with lo <= hi, got [" + num(w.g_lo) + ", " +
                        num(w.g_hi) + "]");
        if (w.shape == Tf2dWidget::Shape::box) {
            if (!(std::isfinite(w.value_lo) && std::isfinite(w.value_hi) && w.value_lo <= w.value_hi))
                throw Error(where + ": value range must be finite with lo <= hi, got [" + num(w.value_lo) + ", " +
                            num(w.value_hi) + "]");
        } else {
            if (!std::isfinite(w.value)) throw Error(where + ": value must be finite");
            if (!(w.half_width >= 0.f && std::isfinite(w.half_width)))
                throw Error(where + ": half_width must not be negative, got " + num(w.half_width));
        }
    }
}

float TransferFunction2D::operator()(float value, float gradient_magnitude) const {
    const float g = gradient_magnitude > 0.f ? std::min(gradient_magnitude, 1.f) : 0.f;
    float best = 0.f;
    for (const Tf2dWidget& w : m_widgets) best = std::max(best, w(value, g));
    return best;
}

float TransferFunction2D::max_alpha(float lo, float hi) const {
    float best = 0.f;
    for (const Tf2dWidget& w : m_widgets)
        if (!(w.extent_hi() < lo || w.extent_lo() > hi)) best = std::max(best, w.alpha);
    return best;
}

}  // namespace voxray
