// Trilinear reconstruction of one vector of points, shared by the trilinear batch kernel
// (volume/simd/trilinear_batch.cpp) and the ray caster's fused sample kernel
// (integrator/simd/visible_samples.cpp): Sampler<T>::value's trilinear result, lerp for lerp.
// Highway's per-target header pattern: see volume/simd/cell_axis-inl.h.
#if defined(VOXRAY_TRILINEAR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXRAY_TRILINEAR_INL_H_
#undef VOXRAY_TRILINEAR_INL_H_
#else
#define VOXRAY_TRILINEAR_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "volume/simd/cell_axis-inl.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The voxel at `index` and its +x neighbour, as floats. Integer types come from one 32-bit word
// per lane: its low bytes hold the voxel, the next ones the neighbour (little-endian).
template <class T, class DF, class VI = hn::Vec<hn::RebindToSigned<DF>>, class VF = hn::Vec<DF>>
HWY_INLINE void EdgePair(DF df, const std::byte* data, VI index, VF& a, VF& b) {
    const hn::RebindToSigned<DF> di;
    if constexpr (sizeof(T) == 4) {  // f32: two gathers
        const float* f = reinterpret_cast<const float*>(data);
        a = hn::GatherIndex(df, f, index);
        b = hn::GatherIndex(df, f, index + hn::Set(di, 1));
    } else {
        const auto offsets = sizeof(T) == 1 ? index : hn::ShiftLeft<1>(index);
        const auto w = hn::GatherOffset(di, reinterpret_cast<const int32_t*>(data), offsets);
        if constexpr (std::is_same_v<T, uint8_t>) {
            a = hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFF)));
            b = hn::ConvertTo(df, hn::And(hn::ShiftRight<8>(w), hn::Set(di, 0xFF)));
        } else if constexpr (std::is_same_v<T, uint16_t>) {
            a = hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFFFF)));
            b = hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w), hn::Set(di, 0xFFFF)));
        } else {  // int16: arithmetic shifts sign-extend both halves
            a = hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w)));
            b = hn::ConvertTo(df, hn::ShiftRight<16>(w));
        }
    }
}

// The trilinear values at the index-space points (x, y, z), clamped to the grid.
template <class T, class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF TrilinearAt(DF df, const std::byte* data, int nx, int ny, int nz, VF x, VF y, VF z) {
    const hn::RebindToSigned<DF> di;
    const auto sy = hn::Set(di, nx), sz = hn::Set(di, nx * ny);
    hn::Vec<decltype(di)> i, j, k;
    VF fx, fy, fz;
    Axis(df, x, nx, i, fx);
    Axis(df, y, ny, j, fy);
    Axis(df, z, nz, k, fz);
    const auto base = k * sz + j * sy + i;
    VF a00, b00, a10, b10, a01, b01, a11, b11;
    EdgePair<T>(df, data, base, a00, b00);
    EdgePair<T>(df, data, base + sy, a10, b10);
    EdgePair<T>(df, data, base + sz, a01, b01);
    EdgePair<T>(df, data, base + sy + sz, a11, b11);
    const auto c00 = Lerp<DF>(a00, b00, fx), c10 = Lerp<DF>(a10, b10, fx);
    const auto c01 = Lerp<DF>(a01, b01, fx), c11 = Lerp<DF>(a11, b11, fx);
    return Lerp<DF>(Lerp<DF>(c00, c10, fy), Lerp<DF>(c01, c11, fy), fz);
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
