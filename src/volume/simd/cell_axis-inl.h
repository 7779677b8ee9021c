// What both SIMD sampling kernels (trilinear_batch.cpp, central_gradient_batch.cpp) do alike:
// place a point in its cell as Sampler::axis does, and Sampler's lerp. Highway's per-target
// header pattern: foreach_target re-includes the kernels once per instruction set, and the
// toggle guard lets this header follow them into each target's namespace.
#if defined(VOXRAY_CELL_AXIS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXRAY_CELL_AXIS_INL_H_
#undef VOXRAY_CELL_AXIS_INL_H_
#else
#define VOXRAY_CELL_AXIS_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One axis of Sampler::axis(): x clamped to [0, n-1], the cell min(int(x), n-2), the fraction.
template <class DF, class VF = hn::Vec<DF>, class VI = hn::Vec<hn::RebindToSigned<DF>>>
HWY_INLINE void Axis(DF df, VF x, int n, VI& cell, VF& frac) {
    const hn::RebindToSigned<DF> di;
    x = hn::Min(hn::Max(x, hn::Zero(df)), hn::Set(df, float(n - 1)));
    cell = hn::Min(hn::ConvertTo(di, x), hn::Set(di, n - 2));
    frac = x - hn::ConvertTo(df, cell);
}

template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Lerp(VF a, VF b, VF t) {
    return hn::MulAdd(t, b - a, a);  // a + t (b - a), as Sampler's lerp
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
