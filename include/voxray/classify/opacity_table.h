// A value-only opacity classifier, already corrected for the ray caster's step, as a table:
// the alpha of a sample becomes one lookup and one lerp where it was a variant dispatch, a scan
// of the control points, a division and a square root (bench/dvr: the classifier was 11 % of a
// shaded frame). VTK's ray casters classify through such tables too.
//
// The table holds the corrected alpha at kBins + 1 evenly spaced values over [lo, hi], linear in
// between. A bin is tabulated only where that is faithful: the classifier, evaluated at the
// bin's quarter points, must lie within kTolerance of the chord. A bin holding a control point,
// a transition or a jump fails that test (a single kink puts its whole tent-shaped error above
// the chord, at least half of it at one of the three points) and is marked to be evaluated
// exactly. So every alpha read from the table is within 2 kTolerance of the exact one for
// classifiers with at most one kink per bin, and values outside [lo, hi] (or NaN) are not
// covered: the caller asks the classifier itself.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "voxray/classify/opacity_classifier.h"

namespace voxray {

class OpacityTable {
public:
    static constexpr int kBins = 4096;
    static constexpr float kTolerance = 1e-5f;

    OpacityTable() = default;
    // `ratio`: the step over the opacity unit length (integrator/opacity_correction.h). Only
    // for classifiers that read the value alone (!needs_gradient()); [lo, hi] the range the
    // samples will span (the volume's value range).
    OpacityTable(const OpacityClassifier& classifier, float ratio, float lo, float hi);

    bool empty() const { return m_alpha.empty(); }
    // False when `f` lies outside the table or in a bin that needs the exact classifier.
    [[gnu::always_inline]] bool lookup(float f, float& alpha) const {
        // On f itself, not on x: a value just beyond an end can round onto it, and a classifier
        // may jump there (a last control point at the top of the data).
        if (!(f >= m_lo && f <= m_hi)) return false;  // NaN too
        const float x = (f - m_lo) * m_scale;
        const int i = std::min(int(x), kBins - 1);
        if (m_exact[size_t(i)]) return false;
        const float w = x - float(i);
        alpha = m_alpha[size_t(i)] + w * (m_alpha[size_t(i) + 1] - m_alpha[size_t(i)]);
        return true;
    }
    // lookup() for f[0..n), n <= kBatch, with SIMD: alpha[i] as lookup() gives it (the same
    // float operations), or 0 where lookup() would say false; bit i of the result is set there,
    // for the caller to ask the classifier. f and alpha hold whole vectors: up to kBatch entries
    // are read and written (entries past n are meaningless).
    static constexpr int kBatch = 16;
    uint32_t lookup(const float* f, int n, float* alpha) const;
    // How many bins need the exact classifier (for tests and --stats).
    int exact_bins() const;

    // What the SIMD kernel reads (also the ray caster's fused sample kernel,
    // integrator/visible_samples.h). Only when !empty().
    struct View {
        float lo, hi, scale;
        // kBins pairs (alpha[i], slope[i]), slope[i] = alpha[i + 1] - alpha[i], NaN where the bin
        // is exact: one 64-bit gather per lane reads both.
        const float* pairs;
    };
    View view() const { return View{m_lo, m_hi, m_scale, m_pairs.data()}; }

private:
    float m_lo = 0.f, m_hi = -1.f, m_scale = 0.f;
    std::vector<float> m_alpha;    // kBins + 1 corrected alphas
    std::vector<uint8_t> m_exact;  // per bin: 1 = evaluate the classifier
    std::vector<float> m_pairs;    // View::pairs
};

}  // namespace voxray
