// The SIMD kernel of OpacityTable::lookup(f, n, alpha), compiled once per instruction set by
// Highway's foreach_target (this file includes itself) and chosen at run time by
// HWY_DYNAMIC_DISPATCH. AVX3_DL only when asked for: see volume/simd/trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "classify/simd/opacity_table_lookup.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/simd/truncate-inl.h"

#include "voxray/classify/opacity_table.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

uint32_t LookupOpacities(const OpacityTable::View& t, const float* HWY_RESTRICT f, int n, float* HWY_RESTRICT alpha) {
    const hn::CappedTag<float, OpacityTable::kBatch> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    const auto lo = hn::Set(df, t.lo), hi = hn::Set(df, t.hi), scale = hn::Set(df, t.scale);
    const auto last_bin = hn::Set(di, OpacityTable::kBins - 1);
    uint32_t uncovered = 0;
    for (int s = 0; s < n; s += lanes) {
        const auto v = hn::LoadU(df, f + s);
        // lookup(): the range test on f itself (false for NaN), then x, the bin and the lerp.
        const auto inside = hn::And(hn::Ge(v, lo), hn::Le(v, hi));
        const auto x = hn::Mul(hn::Sub(v, lo), scale);
        // Lanes outside the range still gather: their bin is clamped into the table (a NaN or
        // huge x converts to INT_MIN, or INT_MAX off x86).
        const auto bin = hn::Max(hn::Min(TruncateToIndex(df, x), last_bin), hn::Zero(di));
        const auto a0 = hn::GatherIndex(df, t.alpha, bin);
        const auto slope = hn::GatherIndex(df, t.slope, bin);
        const auto w = hn::Sub(x, hn::ConvertTo(df, bin));
        const auto a = hn::MulAdd(w, slope, a0);
        const auto covered = hn::AndNot(hn::IsNaN(slope), inside);
        hn::StoreU(hn::IfThenElseZero(covered, a), df, alpha + s);
        uint8_t bits[8] = {};
        hn::StoreMaskBits(df, hn::Not(covered), bits);
        uint32_t word = 0;
        for (int b = 0; b < (lanes + 7) / 8 && b < 4; ++b) word |= uint32_t(bits[b]) << (8 * b);
        uncovered |= word << s;
    }
    return n >= 32 ? uncovered : uncovered & ((1u << n) - 1u);
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(LookupOpacities);

uint32_t OpacityTable::lookup(const float* f, int n, float* alpha) const {
    if (m_alpha.empty()) {
        for (int i = 0; i < kBatch; ++i) alpha[i] = 0.f;
        return n >= 32 ? ~0u : (1u << n) - 1u;
    }
    const View view{m_lo, m_hi, m_scale, m_alpha.data(), m_slope.data()};
    return HWY_DYNAMIC_DISPATCH(LookupOpacities)(view, f, n, alpha);
}

}  // namespace voxray
#endif  // HWY_ONCE
