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

#include "volume/simd/trilinear-inl.h"

#include <cstdint>

#include "voxray/volume/trilinear_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
HWY_INLINE void TrilinearT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                           const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT out) {
    // At most kCapacity lanes: the caller's arrays hold that many points.
    const hn::CappedTag<float, TrilinearBatch::kCapacity> df;
    const int lanes = int(hn::Lanes(df));
    for (int s = 0; s < n; s += lanes)
        hn::StoreU(TrilinearAt<T>(df, data, nx, ny, nz, hn::LoadU(df, x + s), hn::LoadU(df, y + s), hn::LoadU(df, z + s)), df, out + s);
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
