// What the SIMD sampling kernels do alike: place a point in its cell as Sampler::axis does,
// flag the cells far enough from the faces for a gradient stencil, and Sampler's lerp.
// Highway's per-target header pattern: foreach_target re-includes the kernels once per
// instruction set, and the toggle guard lets this header follow them into each target's namespace.
#if defined(VOXRAY_CELL_AXIS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXRAY_CELL_AXIS_INL_H_
#undef VOXRAY_CELL_AXIS_INL_H_
#else
#define VOXRAY_CELL_AXIS_INL_H_
#endif

#include <hwy/highway.h>

#include <cstdint>

#include "core/simd/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One axis of Sampler::axis(): x clamped to [0, n-1], the cell min(int(x), n-2), the fraction.
template <class DF, class VF = hn::Vec<DF>, class VI = hn::Vec<hn::RebindToSigned<DF>>>
HWY_INLINE void Axis(DF df, VF x, int n, VI& cell, VF& frac) {
    const hn::RebindToSigned<DF> di;
    x = hn::Min(hn::Max(x, hn::Zero(df)), hn::Set(df, float(n - 1)));
    cell = hn::Min(TruncateToIndex(df, x), hn::Set(di, n - 2));  // x in range: clamped above
    frac = x - hn::ConvertTo(df, cell);
}

// The point batch's cells, fractions and `interior` flags: cell c along an axis of n voxels is
// interior when lo <= c and c + 2 < n; other lanes read the safe cell (lo, lo, lo).
template <class DF, class VI = hn::Vec<hn::RebindToSigned<DF>>, class VF = hn::Vec<DF>>
HWY_INLINE VI Place(DF df, const float* x, const float* y, const float* z, int nx, int ny, int nz, int lo, VF& fx,
                    VF& fy, VF& fz, int32_t* interior) {
    const hn::RebindToSigned<DF> di;
    VI i, j, k;
    Axis(df, hn::LoadU(df, x), nx, i, fx);
    Axis(df, hn::LoadU(df, y), ny, j, fy);
    Axis(df, hn::LoadU(df, z), nz, k, fz);
    const VI low = hn::Set(di, lo), below = hn::Set(di, lo - 1), two = hn::Set(di, 2);  // no >= on integer lanes
    const auto inside = hn::And(hn::And(hn::And(i > below, i + two < hn::Set(di, nx)), hn::And(j > below, j + two < hn::Set(di, ny))),
                                hn::And(k > below, k + two < hn::Set(di, nz)));
    hn::StoreU(hn::IfThenElseZero(inside, hn::Set(di, 1)), di, interior);
    i = hn::IfThenElse(inside, i, low);
    j = hn::IfThenElse(inside, j, low);
    k = hn::IfThenElse(inside, k, low);
    return k * hn::Set(di, nx * ny) + j * hn::Set(di, nx) + i;  // the cell's voxel
}

template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Lerp(VF a, VF b, VF t) {
    return hn::MulAdd(t, b - a, a);  // a + t (b - a), as Sampler's lerp
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#endif  // include guard toggled per target
