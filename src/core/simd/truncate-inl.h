// Float to int32 truncation for the SIMD kernels' cell and bin indices, which clamp the result
// into their grid or table right after. Highway's ConvertTo also fixes up lanes outside the int32
// range (four more operations per vector on x86: a scan vector converts three times); here an
// out-of-range or NaN lane gives INT_MIN on x86, as the instruction does, and the clamp after it
// still puts it inside. Never use it where that lane's value matters.
// Highway's per-target header pattern: see volume/simd/cell_axis-inl.h.
#if defined(VOXRAY_TRUNCATE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXRAY_TRUNCATE_INL_H_
#undef VOXRAY_TRUNCATE_INL_H_
#else
#define VOXRAY_TRUNCATE_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> TruncateToIndex(DF df, VF x) {
    const hn::RebindToSigned<DF> di;
#if HWY_ARCH_X86 && (HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL)
    // The zero-masking form: GCC 12 warns that the plain one's undefined pass-through "may be used
    // uninitialized" (a false positive of the intrinsic's header at -O2).
    if constexpr (hn::MaxLanes(df) == 16) return hn::Vec<decltype(di)>{_mm512_maskz_cvttps_epi32(__mmask16(0xFFFF), x.raw)};
#endif
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
    if constexpr (hn::MaxLanes(df) == 8) return hn::Vec<decltype(di)>{_mm256_cvttps_epi32(x.raw)};
#endif
    return hn::ConvertTo(di, x);
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
