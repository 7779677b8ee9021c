// OpacityTable::lookup for one vector of values, shared by the table's batch kernel
// (classify/simd/opacity_table_lookup.cpp) and the ray caster's fused sample kernel
// (integrator/simd/visible_samples.cpp). Highway's per-target header pattern: see
// volume/simd/cell_axis-inl.h.
#if defined(VOXRAY_OPACITY_TABLE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXRAY_OPACITY_TABLE_INL_H_
#undef VOXRAY_OPACITY_TABLE_INL_H_
#else
#define VOXRAY_OPACITY_TABLE_INL_H_
#endif

#include <hwy/highway.h>

#include <cstdint>

#include "core/simd/truncate-inl.h"
#include "voxray/classify/opacity_table.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The step-corrected alphas of the values v as lookup() gives them (the same float operations),
// 0 where lookup() would say false; `covered` is false there, for the caller to ask the
// classifier: outside [lo, hi], NaN, or an exact bin (its slope is NaN).
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF TableOpacity(DF df, const OpacityTable::View& t, VF v, hn::Mask<DF>& covered) {
    const hn::RebindToSigned<DF> di;
    // lookup(): the range test on f itself (false for NaN), then x, the bin and the lerp.
    const auto inside = hn::And(hn::Ge(v, hn::Set(df, t.lo)), hn::Le(v, hn::Set(df, t.hi)));
    const auto x = hn::Mul(hn::Sub(v, hn::Set(df, t.lo)), hn::Set(df, t.scale));
    // Lanes outside the range still gather: their bin is clamped into the table (a NaN or
    // huge x converts to INT_MIN, or INT_MAX off x86).
    const auto bin = hn::Max(hn::Min(TruncateToIndex(df, x), hn::Set(di, OpacityTable::kBins - 1)), hn::Zero(di));
#if HWY_TARGET == HWY_SCALAR  // one lane: the pair's two floats by two loads
    const auto a0 = hn::GatherIndex(df, t.pairs, hn::ShiftLeft<1>(bin));
    const auto slope = hn::GatherIndex(df, t.pairs, hn::Add(hn::ShiftLeft<1>(bin), hn::Set(di, 1)));
#else
    // Both halves of the bins' pairs, back in the values' order.
    const hn::Repartition<int64_t, decltype(di)> dq;
    const hn::Half<decltype(di)> dh;
    const int64_t* pairs = reinterpret_cast<const int64_t*>(t.pairs);
    const auto low_lanes = hn::BitCast(df, hn::GatherIndex(dq, pairs, hn::PromoteTo(dq, hn::LowerHalf(dh, bin))));
    const auto high_lanes = hn::BitCast(df, hn::GatherIndex(dq, pairs, hn::PromoteTo(dq, hn::UpperHalf(dh, bin))));
    const auto a0 = hn::ConcatEven(df, high_lanes, low_lanes);
    const auto slope = hn::ConcatOdd(df, high_lanes, low_lanes);
#endif
    const auto w = hn::Sub(x, hn::ConvertTo(df, bin));
    covered = hn::AndNot(hn::IsNaN(slope), inside);
    return hn::IfThenElseZero(covered, hn::MulAdd(w, slope, a0));
}

// The lanes of `m` as bits (bit i: lane i), shifted to the vector's first lane s of a batch.
template <class DF>
HWY_INLINE uint32_t LaneBits(DF df, hn::Mask<DF> m, int s) {
    uint8_t bits[8] = {};
    hn::StoreMaskBits(df, m, bits);
    uint32_t word = 0;
    for (size_t b = 0; b < (hn::Lanes(df) + 7) / 8 && b < 4; ++b) word |= uint32_t(bits[b]) << (8 * b);
    return word << s;
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
