// The SIMD kernel of TrilinearBatch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL (AVX-512 with VBMI, VNNI, ...) only when asked for; without it, Highway 1.0.3 stops
// on -march=native for CPUs that have those extensions ("best baseline should be included").
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "volume/simd/trilinear_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "volume/simd/cell_axis-inl.h"

#include <cstdint>

#include "voxray/volume/trilinear_batch.h"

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

template <class T>
HWY_INLINE void TrilinearT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                           const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT out) {
    // At most kCapacity lanes: the caller's arrays hold that many points.
    const hn::CappedTag<float, TrilinearBatch::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    const auto sy = hn::Set(di, nx), sz = hn::Set(di, nx * ny);
    for (int s = 0; s < n; s += lanes) {
        hn::Vec<decltype(di)> i, j, k;
        hn::Vec<decltype(df)> fx, fy, fz;
        Axis(df, hn::LoadU(df, x + s), nx, i, fx);
        Axis(df, hn::LoadU(df, y + s), ny, j, fy);
        Axis(df, hn::LoadU(df, z + s), nz, k, fz);
        const auto base = k * sz + j * sy + i;
        hn::Vec<decltype(df)> a00, b00, a10, b10, a01, b01, a11, b11;
        EdgePair<T>(df, data, base, a00, b00);
        EdgePair<T>(df, data, base + sy, a10, b10);
        EdgePair<T>(df, data, base + sz, a01, b01);
        EdgePair<T>(df, data, base + sy + sz, a11, b11);
        const auto c00 = Lerp<decltype(df)>(a00, b00, fx), c10 = Lerp<decltype(df)>(a10, b10, fx);
        const auto c01 = Lerp<decltype(df)>(a01, b01, fx), c11 = Lerp<decltype(df)>(a11, b11, fx);
        const auto v = Lerp<decltype(df)>(Lerp<decltype(df)>(c00, c10, fy), Lerp<decltype(df)>(c01, c11, fy), fz);
        hn::StoreU(v, df, out + s);
    }
}

void TrilinearU8(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n,
                 float* out) {
    TrilinearT<uint8_t>(data, nx, ny, nz, x, y, z, n, out);
}
void TrilinearU16(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n,
                 float* out) {
    TrilinearT<uint16_t>(data, nx, ny, nz, x, y, z, n, out);
}
void TrilinearI16(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n,
                 float* out) {
    TrilinearT<int16_t>(data, nx, ny, nz, x, y, z, n, out);
}
void TrilinearF32(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n,
                 float* out) {
    TrilinearT<float>(data, nx, ny, nz, x, y, z, n, out);
}
const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(TrilinearU8);
HWY_EXPORT(TrilinearU16);
HWY_EXPORT(TrilinearI16);
HWY_EXPORT(TrilinearF32);
HWY_EXPORT(TargetName);

bool TrilinearBatch::takes(const Vec3i& d, VoxelType t) {
    const bool type_ok = t == VoxelType::u8 || t == VoxelType::u16 || t == VoxelType::i16 || t == VoxelType::f32;
    if (!type_ok || d.x < 2 || d.y < 2 || d.z < 2) return false;
    // Gathers address voxels by 32-bit offsets: in voxels for f32, in bytes (plus the word
    // read past a row's start) for the 8- and 16-bit types.
    const double count = double(d.x) * d.y * d.z;
    const double units = t == VoxelType::f32 ? count : count * double(voxel_size(t)) + 8.0;
    return units < 2147483647.0;
}

TrilinearBatch::TrilinearBatch(const Volume& volume) {
    const Vec3i d = volume.dims();
    const VoxelType t = volume.type();
    if (!takes(d, t)) return;
    m_data = volume.bytes().data();
    m_type = t;
    m_nx = d.x;
    m_ny = d.y;
    m_nz = d.z;
}

void TrilinearBatch::operator()(const float* x, const float* y, const float* z, int n, float* values) const {
    switch (m_type) {
    case VoxelType::u8: HWY_DYNAMIC_DISPATCH(TrilinearU8)(m_data, m_nx, m_ny, m_nz, x, y, z, n, values); break;
    case VoxelType::u16: HWY_DYNAMIC_DISPATCH(TrilinearU16)(m_data, m_nx, m_ny, m_nz, x, y, z, n, values); break;
    case VoxelType::i16: HWY_DYNAMIC_DISPATCH(TrilinearI16)(m_data, m_nx, m_ny, m_nz, x, y, z, n, values); break;
    default: HWY_DYNAMIC_DISPATCH(TrilinearF32)(m_data, m_nx, m_ny, m_nz, x, y, z, n, values); break;
    }
}

const char* TrilinearBatch::target_name() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace voxray
#endif  // HWY_ONCE
