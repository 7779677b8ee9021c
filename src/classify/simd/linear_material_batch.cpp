// The SIMD kernel of LinearMaterialBatch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL only when asked for: see volume/simd/trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "classify/simd/linear_material_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "voxray/classify/linear_material_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// values[index] per lane: by selects among a few control points (cheaper than a gather, and
// the common transfer functions have 2 to 4), by gather otherwise.
template <class DF, class VI>
HWY_INLINE hn::Vec<DF> Pick(DF df, const std::vector<float>& values, VI index) {
    const hn::RebindToSigned<DF> di;
    const int count = int(values.size());
    if (count > 4) return hn::GatherIndex(df, values.data(), index);
    auto v = hn::Set(df, values[0]);
    for (int k = 1; k < count; ++k) v = hn::IfThenElse(hn::RebindMask(df, hn::Eq(index, hn::Set(di, k))), hn::Set(df, values[size_t(k)]), v);
    return v;
}

void ClassifyMaterials(const LinearMaterialBatch::Points& p, int count, const float* HWY_RESTRICT f, int n,
                       MaterialLanes& out) {
    const hn::CappedTag<float, MaterialLanes::kCapacity> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = int(hn::Lanes(df));
    const auto last = hn::Set(di, count - 1);
    const auto lo = hn::Set(df, p.value.front()), hi = hn::Set(df, p.value.back());
    for (int s = 0; s < n; s += lanes) {
        const auto v = hn::LoadU(df, f + s);
        // LinearMaterial: outside [f_1, f_N] (or NaN) the zero material.
        const auto in = hn::And(hn::Ge(v, lo), hn::Le(v, hi));
        // The segment: the points at or below f, less one (the values increase strictly).
        auto i = hn::Zero(di);
        for (int k = 1; k < count; ++k) i = hn::Sub(i, hn::VecFromMask(di, hn::RebindMask(di, hn::Ge(v, hn::Set(df, p.value[size_t(k)])))));
        const auto a = hn::Min(i, last), b = hn::Min(i + hn::Set(di, 1), last);
        const auto t = Pick(df, p.transition, a);
        const auto next = Pick(df, p.value, b);
        // The last point's own material, or the segment's first below its transition.
        const auto hold = hn::Or(hn::RebindMask(df, hn::Eq(a, last)), hn::Or(hn::Lt(v, t), hn::Le(next, t)));
        const auto w = (v - t) / Pick(df, p.span, a);
        auto field = [&](const std::vector<float>& values, float outside, float* dst) {
            const auto A = Pick(df, values, a), B = Pick(df, values, b);
            const auto mixed = hn::IfThenElse(hold, A, hn::MulAdd(w, B - A, A));
            hn::StoreU(hn::IfThenElse(in, mixed, hn::Set(df, outside)), df, dst + s);
        };
        const Material zero{};
        field(p.red, zero.color.r, out.red);
        field(p.green, zero.color.g, out.green);
        field(p.blue, zero.color.b, out.blue);
        field(p.ambient, zero.ambient, out.ambient);
        field(p.diffuse, zero.diffuse, out.diffuse);
        field(p.specular, zero.specular, out.specular);
        field(p.shininess, zero.shininess, out.shininess);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(ClassifyMaterials);

LinearMaterialBatch::LinearMaterialBatch(const LinearMaterial& material) {
    const std::vector<MaterialPoint>& points = material.points();
    if (material.colour_in_luv() || points.size() < 2) return;
    const size_t n = points.size();
    for (size_t i = 0; i < n; ++i) {
        const MaterialPoint& a = points[i];
        const Material& m = a.material;
        m_points.value.push_back(a.value);
        if (i + 1 < n) {
            const MaterialPoint& b = points[i + 1];
            const float t = a.value + a.p * (b.value - a.value);  // LinearMaterial's transition
            m_points.transition.push_back(t);
            m_points.span.push_back(b.value - t);
        } else {
            m_points.transition.push_back(a.value);
            m_points.span.push_back(1.f);
        }
        m_points.red.push_back(m.color.r);
        m_points.green.push_back(m.color.g);
        m_points.blue.push_back(m.color.b);
        m_points.ambient.push_back(m.ambient);
        m_points.diffuse.push_back(m.diffuse);
        m_points.specular.push_back(m.specular);
        m_points.shininess.push_back(m.shininess);
    }
    m_count = int(n);
}

void LinearMaterialBatch::operator()(const float* f, int n, MaterialLanes& out) const {
    HWY_DYNAMIC_DISPATCH(ClassifyMaterials)(m_points, m_count, f, n, out);
}

}  // namespace voxray
#endif  // HWY_ONCE
