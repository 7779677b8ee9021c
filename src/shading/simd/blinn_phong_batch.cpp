// The SIMD kernel of shade_blinn_phong_batch, compiled once per instruction set by Highway's
// foreach_target (this file includes itself) and chosen at run time by HWY_DYNAMIC_DISPATCH.
// AVX3_DL only when asked for: see volume/simd/trilinear_batch.cpp.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shading/simd/blinn_phong_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "voxray/shading/blinn_phong_batch.h"

HWY_BEFORE_NAMESPACE();
namespace voxray {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// x^e by squaring, specular_power's order of products, for a whole e >= 0 the same in every lane.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF PowerBySquaring(DF df, VF x, int e) {
    VF r = hn::Set(df, 1.f), b = x;
    for (; e != 0; e >>= 1, b = b * b)
        if (e & 1) r = r * b;
    return r;
}

void ShadeBlinnPhong(BlinnPhongBatch& s, int n, float zero_gradient, const ShadingContext& ctx) {
    const hn::CappedTag<float, BlinnPhongBatch::kCapacity> df;
    using VF = decltype(hn::Zero(df));
    const int lanes = int(hn::Lanes(df));
    // specular_power squares when the shininess is a whole number up to 128: uniformly here
    // when every sample has the same one, otherwise lane by lane.
    int whole = int(s.material.shininess[0]);
    bool uniform = float(whole) == s.material.shininess[0] && whole >= 0 && whole <= 128;
    for (int i = 1; uniform && i < n; ++i) uniform = s.material.shininess[i] == s.material.shininess[0];
    const VF zero = hn::Zero(df);
    const VF vx = hn::Set(df, ctx.to_viewer.x), vy = hn::Set(df, ctx.to_viewer.y), vz = hn::Set(df, ctx.to_viewer.z);
    for (int i = 0; i < n; i += lanes) {
        const VF gx = hn::Load(df, s.gx + i), gy = hn::Load(df, s.gy + i), gz = hn::Load(df, s.gz + i);
        const VF g = hn::Sqrt(hn::MulAdd(gz, gz, hn::MulAdd(gy, gy, gx * gx)));
        const auto flat = hn::Not(hn::Gt(g, hn::Set(df, zero_gradient)));  // also NaN, as !(g > z)
        // n = -grad / |grad|, turned towards the viewer.
        VF nx = hn::Neg(gx) / g, ny = hn::Neg(gy) / g, nz = hn::Neg(gz) / g;
        const auto away = hn::Lt(hn::MulAdd(nz, vz, hn::MulAdd(ny, vy, nx * vx)), zero);
        nx = hn::IfThenElse(away, hn::Neg(nx), nx);
        ny = hn::IfThenElse(away, hn::Neg(ny), ny);
        nz = hn::IfThenElse(away, hn::Neg(nz), nz);
        const VF specular = hn::Load(df, s.material.specular + i);
        const auto has_specular = hn::Gt(specular, zero);
        VF dr = zero, dg = zero, db = zero, sr = zero, sg = zero, sb = zero;
        for (int l = 0; l < ctx.light_count; ++l) {
            const Light& light = ctx.lights[l];
            const Vec3f radiance = light.radiance();
            VF rr = hn::Set(df, radiance.r), rg = hn::Set(df, radiance.g), rb = hn::Set(df, radiance.b);
            auto lit = hn::Eq(zero, zero);  // every lane
            if (s.has_visibility) {
                const VF v = hn::Load(df, s.visibility[l] + i);
                lit = hn::Gt(v, zero);
                rr = rr * v, rg = rg * v, rb = rb * v;
            }
            VF lx, ly, lz, hx, hy, hz;
            if (light.type == LightType::point) {
                const VF dx = hn::Set(df, light.position.x) - hn::Load(df, s.px + i);
                const VF dy = hn::Set(df, light.position.y) - hn::Load(df, s.py + i);
                const VF dz = hn::Set(df, light.position.z) - hn::Load(df, s.pz + i);
                const VF dist = hn::Sqrt(hn::MulAdd(dz, dz, hn::MulAdd(dy, dy, dx * dx)));
                lx = dx / dist, ly = dy / dist, lz = dz / dist;
                // glm::normalize: v * (1 / sqrt(v . v))
                const VF ux = lx + vx, uy = ly + vy, uz = lz + vz;
                const VF inv = hn::Set(df, 1.f) / hn::Sqrt(hn::MulAdd(uz, uz, hn::MulAdd(uy, uy, ux * ux)));
                hx = ux * inv, hy = uy * inv, hz = uz * inv;
            } else {  // directional: the same light and halfway vector for every sample
                const Vec3f to_light = -light.direction;
                const Vec3f h = glm::normalize(to_light + ctx.to_viewer);
                lx = hn::Set(df, to_light.x), ly = hn::Set(df, to_light.y), lz = hn::Set(df, to_light.z);
                hx = hn::Set(df, h.x), hy = hn::Set(df, h.y), hz = hn::Set(df, h.z);
            }
            const VF ndl = hn::MulAdd(nz, lz, hn::MulAdd(ny, ly, nx * lx));
            lit = hn::AndNot(hn::Le(ndl, zero), lit);  // shade_blinn_phong: skipped when ndl <= 0
            dr = hn::IfThenElse(lit, hn::MulAdd(ndl, rr, dr), dr);
            dg = hn::IfThenElse(lit, hn::MulAdd(ndl, rg, dg), dg);
            db = hn::IfThenElse(lit, hn::MulAdd(ndl, rb, db), db);
            const VF ndh = hn::Max(zero, hn::MulAdd(nz, hz, hn::MulAdd(ny, hy, nx * hx)));
            VF p;
            if (uniform) {
                p = PowerBySquaring(df, ndh, whole);
            } else {
                alignas(64) float x[BlinnPhongBatch::kCapacity];
                hn::Store(ndh, df, x);
                for (int k = 0; k < lanes && i + k < n; ++k) x[k] = specular_power(x[k], s.material.shininess[i + k]);
                p = hn::Load(df, x);
            }
            const auto spec = hn::And(lit, has_specular);
            sr = hn::IfThenElse(spec, hn::MulAdd(p, rr, sr), sr);
            sg = hn::IfThenElse(spec, hn::MulAdd(p, rg, sg), sg);
            sb = hn::IfThenElse(spec, hn::MulAdd(p, rb, sb), sb);
        }
        // colour (ambient L_a + diffuse D) + specular S; a flat sample: colour (ambient L_a + diffuse white)
        const VF ambient = hn::Load(df, s.material.ambient + i), diffuse = hn::Load(df, s.material.diffuse + i);
        dr = hn::IfThenElse(flat, hn::Set(df, ctx.white.r), dr);
        dg = hn::IfThenElse(flat, hn::Set(df, ctx.white.g), dg);
        db = hn::IfThenElse(flat, hn::Set(df, ctx.white.b), db);
        auto shade = [&](const float* colour, float ambient_light, VF d, VF sp, float* out) {
            const VF lit_colour = hn::Load(df, colour + i) * hn::MulAdd(ambient, hn::Set(df, ambient_light), diffuse * d);
            hn::Store(hn::MulAdd(specular, hn::IfThenZeroElse(flat, sp), lit_colour), df, out + i);
        };
        shade(s.material.red, ctx.ambient_light.r, dr, sr, s.out_red);
        shade(s.material.green, ctx.ambient_light.g, dg, sg, s.out_green);
        shade(s.material.blue, ctx.ambient_light.b, db, sb, s.out_blue);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace voxray
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxray {

HWY_EXPORT(ShadeBlinnPhong);

void shade_blinn_phong_batch(BlinnPhongBatch& batch, int n, float zero_gradient, const ShadingContext& ctx) {
    HWY_DYNAMIC_DISPATCH(ShadeBlinnPhong)(batch, n, zero_gradient, ctx);
}

}  // namespace voxray
#endif  // HWY_ONCE
