// The SIMD kernels of TricubicBatch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL only when asked for: see trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "volume/simd/tricubic_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "volume/simd/cell_axis-inl.h"

#include <cstdint>
#include <cstring>

#include "voxray/volume/tricubic_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace {  // other kernels name their helpers alike (Row, Halves): keep these to this file

// bspline_weights and catmull_rom_weights (reconstruction_filters.h), with the fused
// multiply-adds GCC contracts their expressions into, so the weights agree to the bit.
struct BsplineWeights {
    template <class DF, class VF = hn::Vec<DF>>
    HWY_INLINE void operator()(DF df, VF t, VF w[4]) const {
        const VF t2 = t * t, t3 = t2 * t, s = hn::Set(df, 1.f) - t;
        const VF three = hn::Set(df, 3.f), six = hn::Set(df, 6.f);
        w[0] = s * s * s / six;
        w[1] = (hn::MulSub(three, t3, six * t2) + hn::Set(df, 4.f)) / six;
        w[2] = (hn::MulAdd(three, t, hn::NegMulAdd(three, t3, three * t2)) + hn::Set(df, 1.f)) / six;
        w[3] = t3 / six;
    }
};
struct CatmullRomWeights {
    template <class DF, class VF = hn::Vec<DF>>
    HWY_INLINE void operator()(DF df, VF t, VF w[4]) const {
        const VF t2 = t * t, t3 = t2 * t;
        const VF half = hn::Set(df, 0.5f), two = hn::Set(df, 2.f), three = hn::Set(df, 3.f);
        w[0] = half * (hn::MulSub(two, t2, t3) - t);
        w[1] = half * (hn::MulSub(three, t3, hn::Set(df, 5.f) * t2) + two);
        w[2] = half * (hn::NegMulAdd(three, t3, hn::Set(df, 4.f) * t2) + t);
        w[3] = half * (t3 - t2);
    }
};

// The offsets of the four taps -1 .. 2 around cell c along an axis of n >= 2 voxels and
// stride `stride`, mirrored at the faces as mirror_index does: -1 -> 1, n -> n-2.
template <class DI, class VI = hn::Vec<DI>>
HWY_INLINE void MirroredTaps(DI di, VI c, int n, int stride, VI o[4]) {
    const VI s = hn::Set(di, stride);
    o[1] = c * s;
    o[2] = o[1] + s;
    o[0] = hn::IfThenElse(hn::Eq(c, hn::Zero(di)), s, o[1] - s);
    o[3] = hn::IfThenElse(hn::Eq(c, hn::Set(di, n - 2)), o[1], o[2] + s);
}

// The 16 rows of four taps along x that the points read, one per (y tap b, z tap c), fetched
// lane by lane with scalar loads into a buffer that the arithmetic then loads as vectors. On
// the Zen 5 this was measured on, hardware gathers of the same rows (a 32-bit word per u8 row,
// a 64-bit one per 16-bit row, two 64-bit pairs per f32 row) took 15% longer per point for u8,
// 27-42% for u16 and i16 and 60% for f32 (9.3-13.2 ns against 8.0-8.9 ns; a row of floats is
// one 16-byte copy here); Intel CPUs with the Gather Data Sampling mitigation gather more
// slowly still. Tap a of a row is voxel c-1+a of the point's cell c, mirrored at the faces as
// mirror_index does (-1 -> 1, n -> n-2): inside, the four lie in order and are copied at once;
// in a face cell they are read one by one. Nothing outside the grid is read, so neither the
// voxel buffer's padding nor any for the coefficients (a plain std::vector) is needed.
//
// The buffer holds row r's taps for the L lanes in 4 L values of T. u8: lane l's four taps as
// the 32-bit word l. u16, i16: lane l's as the 64-bit word l, so that the even 32-bit words
// are taps 0-1 of every lane and the odd ones taps 2-3. f32: four vectors of L floats, lane l
// in vector l mod 4 at block l / 4 (a 128-bit block holds one lane's taps), so that the 4x4
// transpose within each block leaves tap a of lane l in vector a, lane l.
template <class T, class DF>
class Rows {
    using DI = hn::RebindToSigned<DF>;
    using VI = hn::Vec<DI>;
    using VF = hn::Vec<DF>;
    static constexpr int kLanes = int(hn::MaxLanes(DF()));

public:
    // For the first `count` lanes (the rest read zeros) of cells `cell` along x of n voxels,
    // and the mirrored offsets of the y and z taps.
    HWY_INLINE Rows(DF df, const std::byte* data, int n, int count, VI cell, const VI oy[4], const VI oz[4]) {
        const DI di;
        const int lanes = int(hn::Lanes(df));
        if (count < lanes) std::memset(m_rows, 0, sizeof m_rows);
        HWY_ALIGN int32_t c[kLanes], y[4][kLanes], z[4][kLanes];
        hn::Store(cell, di, c);
        for (int a = 0; a < 4; ++a) hn::Store(oy[a], di, y[a]), hn::Store(oz[a], di, z[a]);
        const T* voxels = reinterpret_cast<const T*>(data);
        for (int l = 0; l < count; ++l) {
            const int i = c[l];
            if (i > 0 && i < n - 2) [[likely]] {
                // Scalars, not an array: GCC's SLP vectoriser would pack an array into a vector.
                const int32_t y0 = y[0][l], y1 = y[1][l], y2 = y[2][l], y3 = y[3][l];
                for (int zc = 0; zc < 4; ++zc) {
                    const T* plane = voxels + z[zc][l] + (i - 1);
                    Put(zc * 4 + 0, l, lanes, plane + y0);
                    Put(zc * 4 + 1, l, lanes, plane + y1);
                    Put(zc * 4 + 2, l, lanes, plane + y2);
                    Put(zc * 4 + 3, l, lanes, plane + y3);
                }
            } else {
                const int ox[4] = {i == 0 ? 1 : i - 1, i, i + 1, i == n - 2 ? i : i + 2};
                for (int zc = 0; zc < 4; ++zc)
                    for (int yb = 0; yb < 4; ++yb) {
                        const T* row = voxels + z[zc][l] + y[yb][l];
                        const T taps[4] = {row[ox[0]], row[ox[1]], row[ox[2]], row[ox[3]]};
                        Put(zc * 4 + yb, l, lanes, taps);
                    }
            }
        }
    }

    // The taps of row (y tap b, z tap c) as floats, t[a] for tap a.
    HWY_INLINE void operator()(int b, int c, VF t[4]) const {
        const DF df;
        const DI di;
        const T* row = m_rows[c * 4 + b];
        if constexpr (sizeof(T) == 1) {
            // A byte shuffle per tap moves its byte to the bottom of the lane and clears the rest
            // (lane l's bytes start at 4 (l mod 4) in its 128-bit block; 0x80 clears).
            const VI w = hn::Load(di, reinterpret_cast<const int32_t*>(row));
            const VI bytes = hn::And(hn::Iota(di, 0), hn::Set(di, 3)) * hn::Set(di, 4) + hn::Set(di, int32_t(0x80808000u));
            for (int a = 0; a < 4; ++a) t[a] = hn::ConvertTo(df, hn::TableLookupBytesOr0(w, bytes + hn::Set(di, a)));
        } else if constexpr (sizeof(T) == 2) {
            const int32_t* words = reinterpret_cast<const int32_t*>(row);
            const VI lo = hn::Load(di, words), hi = hn::Load(di, words + hn::Lanes(di));
#if HWY_TARGET == HWY_SCALAR  // one lane: the two words are lo and hi
            Halves(df, lo, t[0], t[1]);
            Halves(df, hi, t[2], t[3]);
#else
            Halves(df, hn::ConcatEven(di, hi, lo), t[0], t[1]);
            Halves(df, hn::ConcatOdd(di, hi, lo), t[2], t[3]);
#endif
        } else {
            VF v[4];
            for (int a = 0; a < 4; ++a) v[a] = hn::Load(df, row + a * hn::Lanes(df));
#if HWY_TARGET == HWY_SCALAR  // one lane: vector a is tap a
            for (int a = 0; a < 4; ++a) t[a] = v[a];
#else
            static_assert(kLanes % 4 == 0, "whole 128-bit blocks");
            const hn::Repartition<double, DF> dd;
            const auto lo01 = hn::BitCast(dd, hn::InterleaveLower(df, v[0], v[1]));
            const auto lo23 = hn::BitCast(dd, hn::InterleaveLower(df, v[2], v[3]));
            const auto hi01 = hn::BitCast(dd, hn::InterleaveUpper(df, v[0], v[1]));
            const auto hi23 = hn::BitCast(dd, hn::InterleaveUpper(df, v[2], v[3]));
            t[0] = hn::BitCast(df, hn::InterleaveLower(dd, lo01, lo23));
            t[1] = hn::BitCast(df, hn::InterleaveUpper(dd, lo01, lo23));
            t[2] = hn::BitCast(df, hn::InterleaveLower(dd, hi01, hi23));
            t[3] = hn::BitCast(df, hn::InterleaveUpper(dd, hi01, hi23));
#endif
        }
    }

private:
    // Row r's four taps of lane l (of `lanes`), from `taps` on.
    HWY_INLINE void Put(int r, int l, int lanes, const T* taps) {
        T* row = m_rows[r];
        if constexpr (sizeof(T) == 4)
            std::memcpy(row + (l % 4) * lanes + (l / 4) * 4, taps, 16);
        else
            std::memcpy(row + 4 * l, taps, 4 * sizeof(T));
    }

    // The two 16-bit voxels in the halves of 32-bit lanes, as floats.
    HWY_INLINE static void Halves(DF df, VI w, VF& a, VF& b) {
        const DI di;
        if constexpr (std::is_same_v<T, uint16_t>) {
            a = hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFFFF)));
            b = hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<16>(hn::BitCast(hn::RebindToUnsigned<DF>(), w))));
        } else {  // int16: arithmetic shifts sign-extend
            a = hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w)));
            b = hn::ConvertTo(df, hn::ShiftRight<16>(w));
        }
    }

    HWY_ALIGN T m_rows[16][4 * kLanes];
};

template <class T, class Weights>
HWY_INLINE void TricubicT(const std::byte* data, int nx, int ny, int nz, const float* HWY_RESTRICT x,
                          const float* HWY_RESTRICT y, const float* HWY_RESTRICT z, int n, float* HWY_RESTRICT out) {
    // At most kCapacity lanes: the caller's arrays hold that many points.
    const hn::CappedTag<float, TricubicBatch::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    using VF = hn::Vec<decltype(df)>;
    using VI = hn::Vec<decltype(di)>;
    const Weights weights;
    const int lanes = int(hn::Lanes(df));
    for (int s = 0; s < n; s += lanes) {
        VI i, j, k;
        VF fx, fy, fz;
        Axis(df, hn::LoadU(df, x + s), nx, i, fx);
        Axis(df, hn::LoadU(df, y + s), ny, j, fy);
        Axis(df, hn::LoadU(df, z + s), nz, k, fz);
        VF wx[4], wy[4], wz[4];
        weights(df, fx, wx);
        weights(df, fy, wy);
        weights(df, fz, wz);
        VI oy[4], oz[4];
        MirroredTaps(di, j, ny, nx, oy);
        MirroredTaps(di, k, nz, nx * ny, oz);
        const Rows<T, decltype(df)> row(df, data, nx, HWY_MIN(lanes, n - s), i, oy, oz);
        // Sampler::cubic_value: lines along x, weighted along y into planes, along z into the sum.
        // A line w0 v0 + w1 v1 + w2 v2 + w3 v3 as GCC contracts it: fma(w3, v3, fma(w2, v2,
        // fma(w0, v0, w1 v1))); on targets without FMA, MulAdd rounds twice as the Sampler does.
        VF sum = hn::Zero(df);
        for (int c = 0; c < 4; ++c) {
            VF plane = hn::Zero(df);
            for (int b = 0; b < 4; ++b) {
                VF t[4];
                row(b, c, t);
                const VF line = hn::MulAdd(wx[3], t[3], hn::MulAdd(wx[2], t[2], hn::MulAdd(wx[0], t[0], wx[1] * t[1])));
                plane = hn::MulAdd(wy[b], line, plane);
            }
            sum = hn::MulAdd(wz[c], plane, sum);
        }
        hn::StoreU(sum, df, out + s);
    }
}

}  // namespace

#define VOXRAY_TRICUBIC_KERNEL(NAME, T, WEIGHTS)                                                                   \
    void NAME(const std::byte* data, int nx, int ny, int nz, const float* x, const float* y, const float* z, int n, \
              float* out) {                                                                                        \
        TricubicT<T, WEIGHTS>(data, nx, ny, nz, x, y, z, n, out);                                                  \
    }
VOXRAY_TRICUBIC_KERNEL(TricubicBsplineU8, uint8_t, BsplineWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicBsplineU16, uint16_t, BsplineWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicBsplineI16, int16_t, BsplineWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicBsplineF32, float, BsplineWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicCatmullRomU8, uint8_t, CatmullRomWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicCatmullRomU16, uint16_t, CatmullRomWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicCatmullRomI16, int16_t, CatmullRomWeights)
VOXRAY_TRICUBIC_KERNEL(TricubicCatmullRomF32, float, CatmullRomWeights)
#undef VOXRAY_TRICUBIC_KERNEL
const char* TricubicTargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(TricubicBsplineU8);
HWY_EXPORT(TricubicBsplineU16);
HWY_EXPORT(TricubicBsplineI16);
HWY_EXPORT(TricubicBsplineF32);
HWY_EXPORT(TricubicCatmullRomU8);
HWY_EXPORT(TricubicCatmullRomU16);
HWY_EXPORT(TricubicCatmullRomI16);
HWY_EXPORT(TricubicCatmullRomF32);
HWY_EXPORT(TricubicTargetName);

TricubicBatch::TricubicBatch(const Volume& volume, Reconstruction filter, const float* coefficients) {
    const Vec3i d = volume.dims();
    const VoxelType t = volume.type();
    const bool bspline = filter == Reconstruction::tricubic_bspline;
    if (!bspline && filter != Reconstruction::catmull_rom) return;
    if (d.x < 2 || d.y < 2 || d.z < 2) return;
    const bool prefiltered = bspline && coefficients;
    Kernel kernel = Kernel::f32;
    if (!prefiltered) {
        switch (t) {
        case VoxelType::u8: kernel = Kernel::u8; break;
        case VoxelType::u16: kernel = Kernel::u16; break;
        case VoxelType::i16: kernel = Kernel::i16; break;
        case VoxelType::f32: kernel = Kernel::f32; break;
        default: return;
        }
    }
    if (double(d.x) * d.y * d.z >= 2147483647.0) return;  // 32-bit voxel indices
    m_data = prefiltered ? reinterpret_cast<const std::byte*>(coefficients) : volume.bytes().data();
    m_kernel = kernel;
    m_catmull_rom = !bspline;
    m_nx = d.x;
    m_ny = d.y;
    m_nz = d.z;
}

void TricubicBatch::operator()(const float* x, const float* y, const float* z, int n, float* values) const {
#define VOXRAY_TRICUBIC_CALL(NAME) HWY_DYNAMIC_DISPATCH(NAME)(m_data, m_nx, m_ny, m_nz, x, y, z, n, values)
    if (m_catmull_rom) {
        switch (m_kernel) {
        case Kernel::u8: VOXRAY_TRICUBIC_CALL(TricubicCatmullRomU8); break;
        case Kernel::u16: VOXRAY_TRICUBIC_CALL(TricubicCatmullRomU16); break;
        case Kernel::i16: VOXRAY_TRICUBIC_CALL(TricubicCatmullRomI16); break;
        case Kernel::f32: VOXRAY_TRICUBIC_CALL(TricubicCatmullRomF32); break;
        }
    } else {
        switch (m_kernel) {
        case Kernel::u8: VOXRAY_TRICUBIC_CALL(TricubicBsplineU8); break;
        case Kernel::u16: VOXRAY_TRICUBIC_CALL(TricubicBsplineU16); break;
        case Kernel::i16: VOXRAY_TRICUBIC_CALL(TricubicBsplineI16); break;
        case Kernel::f32: VOXRAY_TRICUBIC_CALL(TricubicBsplineF32); break;
        }
    }
#undef VOXRAY_TRICUBIC_CALL
}

const char* TricubicBatch::target_name() { return HWY_DYNAMIC_DISPATCH(TricubicTargetName)(); }

}  // namespace voxray
#endif  // HWY_ONCE
