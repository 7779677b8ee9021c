// The SIMD kernels of integrator/visible_samples.h, compiled once per instruction set by
// Highway's foreach_target (this file includes itself) and chosen at run time by
// HWY_DYNAMIC_DISPATCH. AVX3_DL only when asked for: see volume/simd/trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "integrator/simd/visible_samples.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "classify/simd/opacity_table-inl.h"
#include "volume/simd/trilinear-inl.h"

#include "integrator/visible_samples.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::CappedTag<float, 16>;
using VF = hn::Vec<DF>;

// The lanes of one vector (batch lanes s, s + 1, ...) with a > 0 among `in_batch`, appended at
// `at`; returns the new end. a > 0 is false for NaN, as the one-by-one test was.
HWY_INLINE int AppendLanes(DF df, hn::Mask<DF> in_batch, VF x, VF y, VF z, VF t, VF f, VF a, int s, const QueueLanes& out,
                           int at) {
    const hn::RebindToSigned<DF> di;
    const auto visible = hn::And(hn::Gt(a, hn::Zero(df)), in_batch);
    hn::StoreU(hn::Compress(x, visible), df, out.x + at);
    hn::StoreU(hn::Compress(y, visible), df, out.y + at);
    hn::StoreU(hn::Compress(z, visible), df, out.z + at);
    hn::StoreU(hn::Compress(t, visible), df, out.t + at);
    hn::StoreU(hn::Compress(f, visible), df, out.f + at);
    hn::StoreU(hn::Compress(a, visible), df, out.a + at);
    hn::StoreU(hn::Compress(hn::Add(hn::Iota(di, 0), hn::Set(di, s)), hn::RebindMask(di, visible)), di, out.index + at);
    return at + int(hn::CountTrue(df, visible));
}

int AppendVisible(const BatchLanes& in, int first, int n, const QueueLanes& out, int at) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    for (int s = first; s < n; s += lanes)
        at = AppendLanes(df, hn::FirstN(df, size_t(n - s)), hn::LoadU(df, in.x + s), hn::LoadU(df, in.y + s), hn::LoadU(df, in.z + s),
                         hn::LoadU(df, in.t + s), hn::LoadU(df, in.f + s), hn::LoadU(df, in.a + s), s, out, at);
    return at;
}

template <class T>
ClassifiedLanes ClassifyAppendT(const TrilinearBatch::Grid& g, const OpacityTable::View& table, const PointLanes& p, int n,
                                float* HWY_RESTRICT f, float* HWY_RESTRICT a, const QueueLanes& out, int at) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    ClassifiedLanes r{at, n, 0u};
    for (int s = 0; s < n; s += lanes) {
        const VF x = hn::LoadU(df, p.x + s), y = hn::LoadU(df, p.y + s), z = hn::LoadU(df, p.z + s);
        const VF v = TrilinearAt<T>(df, g.data, g.nx, g.ny, g.nz, x, y, z);
        hn::Mask<DF> covered;
        const VF alpha = TableOpacity(df, table, v, covered);
        hn::StoreU(v, df, f + s);
        hn::StoreU(alpha, df, a + s);
        const auto in_batch = hn::FirstN(df, size_t(n - s));
        const auto uncovered = hn::AndNot(covered, in_batch);
        if (r.first_left == n && hn::AllFalse(df, uncovered)) {
            r.end = AppendLanes(df, in_batch, x, y, z, hn::LoadU(df, p.t + s), v, alpha, s, out, r.end);
            continue;
        }
        if (r.first_left == n) r.first_left = s;
        r.uncovered |= LaneBits(df, uncovered, s);
    }
    return r;
}

#define VOXRAY_CLASSIFY_APPEND(NAME, T)                                                                                  \
    ClassifiedLanes NAME(const TrilinearBatch::Grid& g, const OpacityTable::View& table, const PointLanes& p, int n, float* f, \
                         float* a, const QueueLanes& out, int at) {                                                      \
        return ClassifyAppendT<T>(g, table, p, n, f, a, out, at);                                                        \
    }
VOXRAY_CLASSIFY_APPEND(ClassifyAppendU8, uint8_t)
VOXRAY_CLASSIFY_APPEND(ClassifyAppendU16, uint16_t)
VOXRAY_CLASSIFY_APPEND(ClassifyAppendI16, int16_t)
VOXRAY_CLASSIFY_APPEND(ClassifyAppendF32, float)
#undef VOXRAY_CLASSIFY_APPEND

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(AppendVisible);
HWY_EXPORT(ClassifyAppendU8);
HWY_EXPORT(ClassifyAppendU16);
HWY_EXPORT(ClassifyAppendI16);
HWY_EXPORT(ClassifyAppendF32);

int append_visible(const BatchLanes& in, int first, int n, const QueueLanes& out, int at) {
    return HWY_DYNAMIC_DISPATCH(AppendVisible)(in, first, n, out, at);
}

ClassifiedLanes classify_and_append(const TrilinearBatch::Grid& grid, const OpacityTable::View& table, const PointLanes& p,
                                    int n, float* f, float* a, const QueueLanes& out, int at) {
    switch (grid.type) {
    case VoxelType::u8: return HWY_DYNAMIC_DISPATCH(ClassifyAppendU8)(grid, table, p, n, f, a, out, at);
    case VoxelType::u16: return HWY_DYNAMIC_DISPATCH(ClassifyAppendU16)(grid, table, p, n, f, a, out, at);
    case VoxelType::i16: return HWY_DYNAMIC_DISPATCH(ClassifyAppendI16)(grid, table, p, n, f, a, out, at);
    default: return HWY_DYNAMIC_DISPATCH(ClassifyAppendF32)(grid, table, p, n, f, a, out, at);
    }
}

}  // namespace voxray
#endif  // HWY_ONCE
