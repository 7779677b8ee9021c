// The SIMD kernel of CentralGradientBatch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL only when asked for: see trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "volume/simd/central_gradient_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/simd/lanes-inl.h"
#include "volume/simd/cell_axis-inl.h"

#include <cstdint>

#include "voxray/volume/central_gradient_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The four voxels x-1 .. x+2 of one row, as floats.
template <class T, class DF, class VI = hn::Vec<hn::RebindToSigned<DF>>, class VF = hn::Vec<DF>>
HWY_INLINE void Row(DF df, const std::byte* data, VI first, VF v[4]) {
    const hn::RebindToSigned<DF> di;
    const int32_t* words = reinterpret_cast<const int32_t*>(data);
    if constexpr (sizeof(T) == 1) {
        const auto w = hn::GatherOffset(di, words, first);
        const auto byte = hn::Set(di, 0xFF);
        v[0] = hn::ConvertTo(df, hn::And(w, byte));
        v[1] = hn::ConvertTo(df, hn::And(hn::ShiftRight<8>(w), byte));
        v[2] = hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w), byte));
        v[3] = hn::ConvertTo(df, hn::And(hn::ShiftRight<24>(w), byte));
    } else {
        // The row's eight bytes: the voxels x-1, x as one word, x+1, x+2 as the next.
        hn::Vec<decltype(di)> w0, w1;
        GatherWordPairs(di, data, hn::ShiftLeft<1>(first), w0, w1);
        if constexpr (std::is_same_v<T, uint16_t>) {
            const auto half = hn::Set(di, 0xFFFF);
            v[0] = hn::ConvertTo(df, hn::And(w0, half));
            v[1] = hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w0), half));
            v[2] = hn::ConvertTo(df, hn::And(w1, half));
            v[3] = hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w1), half));
        } else {  // int16: arithmetic shifts sign-extend
            v[0] = hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w0)));
            v[1] = hn::ConvertTo(df, hn::ShiftRight<16>(w0));
            v[2] = hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w1)));
            v[3] = hn::ConvertTo(df, hn::ShiftRight<16>(w1));
        }
    }
}

// Sampler::axis_gradient for one pair (a, b): central differences of the two voxels around
// the cell along the axis (m1 = -1, p0 = 0, p1 = +1, p2 = +2), blended along it by f.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Blend(DF df, VF m1, VF p0, VF p1, VF p2, VF f) {
    const auto half = hn::Set(df, 0.5f);
    const auto g0 = half * (p1 - m1);
    const auto g1 = half * (p2 - p0);
    return hn::MulAdd(f, g1 - g0, g0);
}

template <class T>
HWY_INLINE void GradientT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                          const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT gx,
                          float* HWY_RESTRICT gy, float* HWY_RESTRICT gz, int32_t* HWY_RESTRICT interior) {
    const hn::CappedTag<float, CentralGradientBatch::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    using VF = decltype(hn::Zero(df));
    const int lanes = int(hn::Lanes(df));
    const auto sy = hn::Set(di, nx), sz = hn::Set(di, nx * ny), one = hn::Set(di, 1);
    for (int s = 0; s < n; s += lanes) {
        VF fx, fy, fz;
        // Away from the faces (Sampler::central_blended's test); face cells read a safe cell.
        // `first` is voxel x-1 of the cell's row (y, z).
        const auto first = Place(df, x + s, y + s, z + s, nx, ny, nz, 1, fx, fy, fz, interior + s) - one;
        // r[dy + 1][dz + 1][0..3]: the row at (y + dy, z + dz), dy, dz in -1 .. 2, where used.
        VF r[4][4][4];
        auto row = [&](int dy, int dz) {
            Row<T>(df, data, first + hn::Set(di, dy) * sy + hn::Set(di, dz) * sz, r[dy + 1][dz + 1]);
        };
        for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy) row(dy, dz);
        for (int dz = 0; dz < 2; ++dz) row(-1, dz), row(2, dz);
        for (int dy = 0; dy < 2; ++dy) row(dy, -1), row(dy, 2);
        VF g[2][2];
        // x: along the row, pairs over (y + a, z + b).
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a) {
                const VF* v = r[a + 1][b + 1];
                g[b][a] = Blend(df, v[0], v[1], v[2], v[3], fx);
            }
        hn::StoreU(Lerp<decltype(df)>(Lerp<decltype(df)>(g[0][0], g[0][1], fy), Lerp<decltype(df)>(g[1][0], g[1][1], fy), fz), df, gx + s);
        // y: across rows y-1 .. y+2, pairs over (x + a, z + b).
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a)
                g[b][a] = Blend(df, r[0][b + 1][1 + a], r[1][b + 1][1 + a], r[2][b + 1][1 + a], r[3][b + 1][1 + a], fy);
        hn::StoreU(Lerp<decltype(df)>(Lerp<decltype(df)>(g[0][0], g[0][1], fx), Lerp<decltype(df)>(g[1][0], g[1][1], fx), fz), df, gy + s);
        // z: across rows z-1 .. z+2, pairs over (x + a, y + b).
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a)
                g[b][a] = Blend(df, r[b + 1][0][1 + a], r[b + 1][1][1 + a], r[b + 1][2][1 + a], r[b + 1][3][1 + a], fz);
        hn::StoreU(Lerp<decltype(df)>(Lerp<decltype(df)>(g[0][0], g[0][1], fx), Lerp<decltype(df)>(g[1][0], g[1][1], fx), fy), df, gz + s);
    }
}

#define VOXRAY_GRADIENT_KERNEL(NAME, T)                                                                            \
    void NAME(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n, \
              float* gx, float* gy, float* gz, int32_t* interior) {                                               \
        GradientT<T>(data, nx, ny, nz, x, y, z, n, gx, gy, gz, interior);                                          \
    }
VOXRAY_GRADIENT_KERNEL(GradientU8, uint8_t)
VOXRAY_GRADIENT_KERNEL(GradientU16, uint16_t)
VOXRAY_GRADIENT_KERNEL(GradientI16, int16_t)
#undef VOXRAY_GRADIENT_KERNEL

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(GradientU8);
HWY_EXPORT(GradientU16);
HWY_EXPORT(GradientI16);

bool CentralGradientBatch::takes(const Vec3i& d, VoxelType t) {
    const bool type_ok = t == VoxelType::u8 || t == VoxelType::u16 || t == VoxelType::i16;
    if (!type_ok || d.x < 4 || d.y < 4 || d.z < 4) return false;
    // Gathers address voxels by 32-bit offsets: in voxels for f32, in bytes (plus the word
    // read past a row's start) for the 8- and 16-bit types.
    const double count = double(d.x) * d.y * d.z;
    const double units = t == VoxelType::f32 ? count : count * double(voxel_size(t)) + 8.0;
    return units < 2147483647.0;
}

CentralGradientBatch::CentralGradientBatch(const Volume& volume) {
    const Vec3i d = volume.dims();
    const VoxelType t = volume.type();
    if (!takes(d, t)) return;
    m_data = volume.bytes().data();
    m_type = t;
    m_nx = d.x;
    m_ny = d.y;
    m_nz = d.z;
}

void CentralGradientBatch::operator()(const float* x, const float* y, const float* z, int n, float* gx, float* gy,
                                      float* gz, int32_t* interior) const {
    switch (m_type) {
    case VoxelType::u8: HWY_DYNAMIC_DISPATCH(GradientU8)(m_data, m_nx, m_ny, m_nz, x, y, z, n, gx, gy, gz, interior); break;
    case VoxelType::u16: HWY_DYNAMIC_DISPATCH(GradientU16)(m_data, m_nx, m_ny, m_nz, x, y, z, n, gx, gy, gz, interior); break;
    default: HWY_DYNAMIC_DISPATCH(GradientI16)(m_data, m_nx, m_ny, m_nz, x, y, z, n, gx, gy, gz, interior); break;
    }
}

}  // namespace voxray
#endif  // HWY_ONCE
