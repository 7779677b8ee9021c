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

#include "classify/simd/opacity_table-inl.h"

#include "voxray/classify/opacity_table.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

uint32_t LookupOpacities(const OpacityTable::View& t, const float* HWY_RESTRICT f, int n, float* HWY_RESTRICT alpha) {
    const hn::CappedTag<float, OpacityTable::kBatch> df;
    const int lanes = int(hn::Lanes(df));
    uint32_t uncovered = 0;
    for (int s = 0; s < n; s += lanes) {
        hn::Mask<decltype(df)> covered;
        hn::StoreU(TableOpacity(df, t, hn::LoadU(df, f + s), covered), df, alpha + s);
        uncovered |= LaneBits(df, hn::Not(covered), s);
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
    return HWY_DYNAMIC_DISPATCH(LookupOpacities)(view(), f, n, alpha);
}

}  // namespace voxray
#endif  // HWY_ONCE
