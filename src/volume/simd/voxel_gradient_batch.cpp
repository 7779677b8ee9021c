// The SIMD kernels of VoxelGradientBatch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL only when asked for: see trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "volume/simd/voxel_gradient_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "volume/simd/cell_axis-inl.h"

#include <cstdint>
#include <cstring>

#include "voxray/volume/voxel_gradient_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// 8 bytes at data + (index << kShift) per lane, as their low and high 32-bit halves. The offsets
// are 64-bit, so they reach the end of any volume of fewer than 2^31 voxels.
template <int kShift, class DF, class VI = hn::Vec<hn::RebindToSigned<DF>>>
HWY_INLINE void Quad(DF df, const std::byte* data, VI index, VI& lo, VI& hi) {
    const hn::RebindToSigned<DF> di;
#if HWY_TARGET == HWY_SCALAR
    uint32_t w[2];
    std::memcpy(w, data + (int64_t(hn::GetLane(index)) << kShift), 8);
    lo = hn::Set(di, int32_t(w[0]));
    hi = hn::Set(di, int32_t(w[1]));
#else
    const hn::Half<decltype(di)> dh;
    const hn::Repartition<int64_t, decltype(di)> dq;
    const int64_t* quads = reinterpret_cast<const int64_t*>(data);
    const auto a = hn::BitCast(di, hn::GatherOffset(dq, quads, hn::ShiftLeft<kShift>(hn::PromoteTo(dq, hn::LowerHalf(dh, index)))));
    const auto b = hn::BitCast(di, hn::GatherOffset(dq, quads, hn::ShiftLeft<kShift>(hn::PromoteTo(dq, hn::UpperHalf(dh, index)))));
    lo = hn::ConcatEven(di, b, a);  // little-endian: the low half of each quad is its even lane
    hi = hn::ConcatOdd(di, b, a);
#endif
}

// Voxels first .. first+N-1 of one row, as floats. u8 rows come from one gathered 32-bit word
// per lane, 16-bit rows from one 64-bit word, f32 rows from two: a gather costs about the same
// per element whatever its width, and the gathers are most of the kernels' time. The words of a
// row shorter than 4 still reach voxel first+3; callers keep that inside the data.
template <class T, int N, class DF, class VI = hn::Vec<hn::RebindToSigned<DF>>, class VF = hn::Vec<DF>>
HWY_INLINE void Row(DF df, const std::byte* data, VI first, VF* v) {
    const hn::RebindToSigned<DF> di;
    if constexpr (sizeof(T) == 1) {
        const auto w = hn::GatherOffset(di, reinterpret_cast<const int32_t*>(data), first);
        const auto byte = hn::Set(di, 0xFF);
        v[0] = hn::ConvertTo(df, hn::And(w, byte));
        v[1] = hn::ConvertTo(df, hn::And(hn::ShiftRight<8>(w), byte));
        if constexpr (N > 2) v[2] = hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w), byte));
        if constexpr (N > 3) {
            const hn::RebindToUnsigned<DF> du;  // a logical shift needs no mask
            v[3] = hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<24>(hn::BitCast(du, w))));
        }
    } else if constexpr (sizeof(T) == 2) {
        VI lo, hi;
        Quad<1>(df, data, first, lo, hi);
        auto low = [&](VI w) {
            if constexpr (std::is_same_v<T, uint16_t>) return hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFFFF)));
            else return hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w)));  // int16: sign-extends
        };
        auto high = [&](VI w) {
            if constexpr (std::is_same_v<T, uint16_t>) return hn::ConvertTo(df, hn::And(hn::ShiftRight<16>(w), hn::Set(di, 0xFFFF)));
            else return hn::ConvertTo(df, hn::ShiftRight<16>(w));
        };
        v[0] = low(lo);
        v[1] = high(lo);
        if constexpr (N > 2) v[2] = low(hi);
        if constexpr (N > 3) v[3] = high(hi);
    } else {
        for (int q = 0; 2 * q < N; ++q) {
            VI lo, hi;
            Quad<2>(df, data, first + hn::Set(di, 2 * q), lo, hi);
            v[2 * q] = hn::BitCast(df, lo);
            if (2 * q + 1 < N) v[2 * q + 1] = hn::BitCast(df, hi);
        }
    }
}

// glm::mix(a, b, t) = a (1 - t) + b t with b t fused, as GCC contracts glm::mix on its own.
// Inlined into the Sampler, GCC fuses one product or the other depending on the surrounding
// code (per component, per level of the blend), so with fused multiply-add the blend may differ
// from the Sampler's by an ulp and no order matches every build; without it (targets before
// AVX2, a portable build's scalar code) both round each product and match exactly.
template <class VF>
HWY_INLINE VF Mix(VF a, VF b, VF t, VF one_minus_t) {
    return hn::MulAdd(b, t, a * one_minus_t);
}

// Sampler::blend of corner values g[z][y][x] (z, y, x in 0, 1) to the cell fractions.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Blend(DF df, const VF g[2][2][2], VF fx, VF fy, VF fz) {
    const auto one = hn::Set(df, 1.f);
    const VF ux = one - fx, uy = one - fy, uz = one - fz;
    const VF a = Mix(Mix(g[0][0][0], g[0][0][1], fx, ux), Mix(g[0][1][0], g[0][1][1], fx, ux), fy, uy);
    const VF b = Mix(Mix(g[1][0][0], g[1][0][1], fx, ux), Mix(g[1][1][0], g[1][1][1], fx, ux), fy, uy);
    return Mix(a, b, fz, uz);
}

// s / 52, correctly rounded like the Sampler's division, for 24 divisions per point. With fused
// multiply-add, s hi + RN(s lo) with 1/52 split into two floats hi + lo is correctly rounded for
// every normal float s (all 2^23 significands checked, tests/unit/volume/
// voxel_gradient_batch_test.cpp; powers of 2 scale both sides alike); without, a division.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Over52(DF df, VF s) {
#if HWY_NATIVE_FMA
    const auto hi = hn::Set(df, 0x1.3b13b2p-6f), lo = hn::Set(df, -0x1.89d89ep-31f);
    return hn::MulAdd(s, hi, s * lo);
#else
    return hn::Div(s, hn::Set(df, 52.f));
#endif
}

// Sampler::sobel_gradient at the cell's 8 corners, blended. v[z][y][x] is voxel (i-1+x, j-1+y,
// k-1+z) of cell (i, j, k); corner (cx, cy, cz) is v[cz+1][cy+1][cx+1]. Each sum runs over the
// Sampler's loop (a outer, b inner) with its weights, so f32 sums round as the Sampler's do when
// it fuses them; on integer voxels every partial sum is an integer below 2^24 (26 * 65535 at
// most), exact in any order. The corners share their differences; unrolled, each is computed once.
template <class T>
HWY_INLINE void SobelT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                       const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT gx,
                       float* HWY_RESTRICT gy, float* HWY_RESTRICT gz, int32_t* HWY_RESTRICT interior) {
    const hn::CappedTag<float, VoxelGradientBatch::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    using VF = decltype(hn::Zero(df));
    const int lanes = int(hn::Lanes(df));
    static constexpr float w[3][3] = {{2.f, 3.f, 2.f}, {3.f, 6.f, 3.f}, {2.f, 3.f, 2.f}};
    for (int s = 0; s < n; s += lanes) {
        VF fx, fy, fz;
        const auto cell = Place(df, x + s, y + s, z + s, nx, ny, nz, 1, fx, fy, fz, interior + s);
        const auto first = cell - hn::Set(di, 1 + nx + nx * ny);  // voxel (i-1, j-1, k-1)
        VF v[4][4][4];
        for (int dz = 0; dz < 4; ++dz)
            for (int dy = 0; dy < 4; ++dy) Row<T, 4>(df, data, first + hn::Set(di, dz * nx * ny + dy * nx), v[dz][dy]);
        VF g[3][2][2][2];
HWY_UNROLL(2)
        for (int cz = 0; cz < 2; ++cz)
HWY_UNROLL(2)
            for (int cy = 0; cy < 2; ++cy)
HWY_UNROLL(2)
                for (int cx = 0; cx < 2; ++cx) {
                    // The differences along x, y and z weighted by w[a][b]; the first term of
                    // each sum is a product (the Sampler adds it to 0), the rest fused.
                    auto dx = [&](int a, int b) { return v[cz + b][cy + a][cx + 2] - v[cz + b][cy + a][cx]; };
                    auto dy = [&](int a, int b) { return v[cz + b][cy + 2][cx + a] - v[cz + b][cy][cx + a]; };
                    auto dz = [&](int a, int b) { return v[cz + 2][cy + b][cx + a] - v[cz][cy + b][cx + a]; };
                    const VF w00 = hn::Set(df, w[0][0]);
                    VF sx = w00 * dx(0, 0), sy = w00 * dy(0, 0), sz = w00 * dz(0, 0);
HWY_UNROLL(8)
                    for (int ab = 1; ab < 9; ++ab) {
                        const int a = ab / 3, b = ab % 3;
                        const VF wab = hn::Set(df, w[a][b]);
                        sx = hn::MulAdd(wab, dx(a, b), sx);
                        sy = hn::MulAdd(wab, dy(a, b), sy);
                        sz = hn::MulAdd(wab, dz(a, b), sz);
                    }
                    g[0][cz][cy][cx] = Over52(df, sx);
                    g[1][cz][cy][cx] = Over52(df, sy);
                    g[2][cz][cy][cx] = Over52(df, sz);
                }
        hn::StoreU(Blend(df, g[0], fx, fy, fz), df, gx + s);
        hn::StoreU(Blend(df, g[1], fx, fy, fz), df, gy + s);
        hn::StoreU(Blend(df, g[2], fx, fy, fz), df, gz + s);
    }
}

// Sampler::intermediate_gradient (forward differences) at the cell's 8 corners, blended.
// v[z][y][x] is voxel (i+x, j+y, k+z): the rows of the 2x2 core to x+2, the rows beside it in y
// and in z to x+1. Row's words may reach x+3 <= nx, one voxel into the next row at most, and no
// row read is the grid's last (z+2 only with y <= j+1 <= ny-2, y+2 only with z <= k+1 <= nz-2).
template <class T>
HWY_INLINE void IntermediateT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                              const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT gx,
                              float* HWY_RESTRICT gy, float* HWY_RESTRICT gz, int32_t* HWY_RESTRICT interior) {
    const hn::CappedTag<float, VoxelGradientBatch::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    using VF = decltype(hn::Zero(df));
    const int lanes = int(hn::Lanes(df));
    for (int s = 0; s < n; s += lanes) {
        VF fx, fy, fz;
        const auto first = Place(df, x + s, y + s, z + s, nx, ny, nz, 0, fx, fy, fz, interior + s);
        VF v[3][3][3];
        auto at = [&](int dy, int dz) { return first + hn::Set(di, dz * nx * ny + dy * nx); };
        for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy) Row<T, 3>(df, data, at(dy, dz), v[dz][dy]);
        for (int d = 0; d < 2; ++d) Row<T, 2>(df, data, at(2, d), v[d][2]), Row<T, 2>(df, data, at(d, 2), v[2][d]);
        VF g[3][2][2][2];
        for (int cz = 0; cz < 2; ++cz)
            for (int cy = 0; cy < 2; ++cy)
                for (int cx = 0; cx < 2; ++cx) {
                    const VF c = v[cz][cy][cx];
                    g[0][cz][cy][cx] = v[cz][cy][cx + 1] - c;
                    g[1][cz][cy][cx] = v[cz][cy + 1][cx] - c;
                    g[2][cz][cy][cx] = v[cz + 1][cy][cx] - c;
                }
        hn::StoreU(Blend(df, g[0], fx, fy, fz), df, gx + s);
        hn::StoreU(Blend(df, g[1], fx, fy, fz), df, gy + s);
        hn::StoreU(Blend(df, g[2], fx, fy, fz), df, gz + s);
    }
}

#define VOXRAY_GRADIENT_KERNEL(NAME, KERNEL, T)                                                                  \
    void NAME(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n, \
              float* gx, float* gy, float* gz, int32_t* interior) {                                               \
        KERNEL<T>(data, nx, ny, nz, x, y, z, n, gx, gy, gz, interior);                                            \
    }
VOXRAY_GRADIENT_KERNEL(SobelU8, SobelT, uint8_t)
VOXRAY_GRADIENT_KERNEL(SobelU16, SobelT, uint16_t)
VOXRAY_GRADIENT_KERNEL(SobelI16, SobelT, int16_t)
VOXRAY_GRADIENT_KERNEL(SobelF32, SobelT, float)
VOXRAY_GRADIENT_KERNEL(IntermediateU8, IntermediateT, uint8_t)
VOXRAY_GRADIENT_KERNEL(IntermediateU16, IntermediateT, uint16_t)
VOXRAY_GRADIENT_KERNEL(IntermediateI16, IntermediateT, int16_t)
VOXRAY_GRADIENT_KERNEL(IntermediateF32, IntermediateT, float)
#undef VOXRAY_GRADIENT_KERNEL
const char* GradientTargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(SobelU8);
HWY_EXPORT(SobelU16);
HWY_EXPORT(SobelI16);
HWY_EXPORT(SobelF32);
HWY_EXPORT(IntermediateU8);
HWY_EXPORT(IntermediateU16);
HWY_EXPORT(IntermediateI16);
HWY_EXPORT(IntermediateF32);
HWY_EXPORT(GradientTargetName);

VoxelGradientBatch::VoxelGradientBatch(const Volume& volume, GradientEstimator estimator) {
    const Vec3i d = volume.dims();
    const VoxelType t = volume.type();
    const bool type_ok = t == VoxelType::u8 || t == VoxelType::u16 || t == VoxelType::i16 || t == VoxelType::f32;
    const int least = estimator == GradientEstimator::sobel ? 4 : 3;
    const bool estimator_ok = estimator == GradientEstimator::sobel || estimator == GradientEstimator::intermediate;
    const double voxels = double(d.x) * d.y * d.z;
    if (!type_ok || !estimator_ok || d.x < least || d.y < least || d.z < least || voxels >= 2147483647.0) return;
    m_data = volume.bytes().data();
    m_type = t;
    m_estimator = estimator;
    m_nx = d.x;
    m_ny = d.y;
    m_nz = d.z;
}

void VoxelGradientBatch::operator()(const float* x, const float* y, const float* z, int n, float* gx, float* gy,
                                    float* gz, int32_t* interior) const {
    const auto args = [&](auto kernel) {
        kernel(m_data, m_nx, m_ny, m_nz, x, y, z, n, gx, gy, gz, interior);
    };
    if (m_estimator == GradientEstimator::sobel) {
        switch (m_type) {
        case VoxelType::u8: args(HWY_DYNAMIC_DISPATCH(SobelU8)); break;
        case VoxelType::u16: args(HWY_DYNAMIC_DISPATCH(SobelU16)); break;
        case VoxelType::i16: args(HWY_DYNAMIC_DISPATCH(SobelI16)); break;
        default: args(HWY_DYNAMIC_DISPATCH(SobelF32)); break;
        }
    } else {
        switch (m_type) {
        case VoxelType::u8: args(HWY_DYNAMIC_DISPATCH(IntermediateU8)); break;
        case VoxelType::u16: args(HWY_DYNAMIC_DISPATCH(IntermediateU16)); break;
        case VoxelType::i16: args(HWY_DYNAMIC_DISPATCH(IntermediateI16)); break;
        default: args(HWY_DYNAMIC_DISPATCH(IntermediateF32)); break;
        }
    }
}

const char* VoxelGradientBatch::target_name() { return HWY_DYNAMIC_DISPATCH(GradientTargetName)(); }

}  // namespace voxray
#endif  // HWY_ONCE
