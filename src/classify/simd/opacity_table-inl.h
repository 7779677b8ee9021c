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

#include "core/simd/lanes-inl.h"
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
    // A bin's pair (alpha, slope) is 8 bytes.
    hn::Vec<decltype(di)> alpha_bits, slope_bits;
    GatherWordPairs(di, t.pairs, hn::ShiftLeft<3>(bin), alpha_bits, slope_bits);
    const auto a0 = hn::BitCast(df, alpha_bits), slope = hn::BitCast(df, slope_bits);
    const auto w = hn::Sub(x, hn::ConvertTo(df, bin));
    covered = hn::AndNot(hn::IsNaN(slope), inside);
    return hn::IfThenElseZero(covered, hn::MulAdd(w, slope, a0));
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
