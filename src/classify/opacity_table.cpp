#include "voxray/classify/opacity_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "voxray/core/error.h"
#include "voxray/integrator/opacity_correction.h"

namespace voxray {

OpacityTable::OpacityTable(const OpacityClassifier& classifier, float ratio, float lo, float hi) {
    if (classifier.needs_gradient()) throw Error("OpacityTable: the classifier reads the gradient; it has no table");
    if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) return;  // a constant volume: no table, always exact
    m_lo = lo;
    m_hi = hi;
    m_scale = float(kBins) / (hi - lo);
    const double width = (double(hi) - double(lo)) / kBins;
    auto corrected = [&](double f) { return correct_opacity(classifier(float(f), 0.f), ratio); };
    m_alpha.resize(size_t(kBins) + 1);
    for (int i = 0; i <= kBins; ++i) m_alpha[size_t(i)] = corrected(double(lo) + width * i);
    m_exact.assign(size_t(kBins), 0);
    for (int i = 0; i < kBins; ++i) {
        const double x0 = double(lo) + width * i;
        for (double q : {0.25, 0.5, 0.75}) {
            // The value the lookup would compute at this point, in the lookup's own float arithmetic.
            const float x = (float(x0 + q * width) - m_lo) * m_scale;
            const float w = x - float(i);
            const float table = m_alpha[size_t(i)] + w * (m_alpha[size_t(i) + 1] - m_alpha[size_t(i)]);
            if (!(std::abs(table - corrected(x0 + q * width)) <= kTolerance)) m_exact[size_t(i)] = 1;
        }
    }
    // The SIMD lookup's form of the same table: a bin's alpha and slope side by side (one 64-bit
    // gather per lane reads both), the exact bins flagged by the NaN slope they give.
    m_pairs.resize(2 * size_t(kBins));
    for (int i = 0; i < kBins; ++i) {
        m_pairs[2 * size_t(i)] = m_alpha[size_t(i)];
        m_pairs[2 * size_t(i) + 1] = m_exact[size_t(i)] ? std::numeric_limits<float>::quiet_NaN()
                                                        : m_alpha[size_t(i) + 1] - m_alpha[size_t(i)];
    }
}

int OpacityTable::exact_bins() const { return int(std::accumulate(m_exact.begin(), m_exact.end(), 0)); }

}  // namespace voxray
