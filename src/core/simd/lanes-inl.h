// Lane helpers the SIMD kernels share: index truncation, pairs of adjacent words by one 64-bit
// gather, a mask as bits.
//
// TruncateToIndex: float to int32 truncation for the kernels' cell and bin indices, which clamp
// the result into their grid or table right after. Highway's ConvertTo also fixes up lanes outside the int32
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

#include <cstddef>
#include <cstdint>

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

// The two adjacent 32-bit words at each lane's byte offset from `base` (`first` at the offset,
// `second` after it): one 64-bit gather per lane, half the loads of two 32-bit gathers, then the
// words back in the lanes' order. The one-lane target, which has no halves, loads them apart.
template <class DI, class VI = hn::Vec<DI>>
HWY_INLINE void GatherWordPairs(DI di, const void* base, VI offsets, VI& first, VI& second) {
#if HWY_TARGET == HWY_SCALAR
    const int32_t* words = static_cast<const int32_t*>(base);
    first = hn::GatherOffset(di, words, offsets);
    second = hn::GatherOffset(di, words, offsets + hn::Set(di, 4));
#else
    const hn::Repartition<int64_t, DI> dq;
    const hn::Half<DI> dh;
    const int64_t* quads = static_cast<const int64_t*>(base);
    const auto lo = hn::BitCast(di, hn::GatherOffset(dq, quads, hn::PromoteTo(dq, hn::LowerHalf(dh, offsets))));
    const auto hi = hn::BitCast(di, hn::GatherOffset(dq, quads, hn::PromoteTo(dq, hn::UpperHalf(dh, offsets))));
    first = hn::ConcatEven(di, hi, lo);
    second = hn::ConcatOdd(di, hi, lo);
#endif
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
