// The SIMD kernel of append_visible (integrator/visible_samples.h), compiled once per instruction
// set by Highway's foreach_target (this file includes itself) and chosen at run time by
// HWY_DYNAMIC_DISPATCH. AVX3_DL only when asked for: see volume/simd/trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "integrator/simd/visible_samples.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "integrator/visible_samples.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

int AppendVisible(const BatchLanes& in, int n, const QueueLanes& out, int at) {
    const hn::CappedTag<float, 16> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    for (int s = 0; s < n; s += lanes) {
        // a > 0 is false for NaN, as the one-by-one test was.
        const auto visible = hn::And(hn::Gt(hn::LoadU(df, in.a + s), hn::Zero(df)), hn::FirstN(df, size_t(n - s)));
        auto append = [&](const float* from, float* to) { hn::StoreU(hn::Compress(hn::LoadU(df, from + s), visible), df, to + at); };
        append(in.x, out.x), append(in.y, out.y), append(in.z, out.z);
        append(in.t, out.t), append(in.f, out.f), append(in.a, out.a);
        hn::StoreU(hn::Compress(hn::Iota(di, s), hn::RebindMask(di, visible)), di, out.index + at);
        at += int(hn::CountTrue(df, visible));
    }
    return at;
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(AppendVisible);

int append_visible(const BatchLanes& in, int n, const QueueLanes& out, int at) {
    return HWY_DYNAMIC_DISPATCH(AppendVisible)(in, n, out, at);
}

}  // namespace voxray
#endif  // HWY_ONCE
