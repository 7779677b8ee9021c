// The vocabulary every BSDF shares: what eval and sample return, the lobe flags, the transport
// mode, and the local-frame helpers (reflection about z, refraction through a normal).
//
// Local shading frame: z is the shading normal. wo points towards the viewer (the previous
// path vertex), wi towards the light (the next vertex); both point away from the surface and
// are unit length. A direction with z = 0 lies in the surface: every BSDF returns zero (eval)
// or an invalid sample for it, never a NaN, because a volume's gradient frame can put the
// viewer exactly there.
#pragma once

#include <cmath>
#include <cstdint>

#include "voxray/core/math.h"
#include "voxray/core/sampling.h"

namespace voxray {

// Camera paths carry radiance, light paths importance. Refraction compresses radiance into the
// denser side's smaller solid angle, so in radiance mode the refracted value is scaled by
// 1/eta^2 (eta = eta_wi_side / eta_wo_side, pbrt-v4's convention); importance is not scaled.
enum class TransportMode { radiance, importance };

// One flags word for the lobes (pbrt-v4's BxDFFlags). specular means a Dirac delta: its
// direction is fixed by wo, eval() cannot see it and its pdf is not a density.
namespace BsdfLobe {
constexpr uint32_t none = 0;
constexpr uint32_t reflection = 1u << 0;
constexpr uint32_t transmission = 1u << 1;
constexpr uint32_t diffuse = 1u << 2;
constexpr uint32_t glossy = 1u << 3;
constexpr uint32_t specular = 1u << 4;
}  // namespace BsdfLobe

// eval(): f_cos = f(wo, wi) |cos theta_i| (the cosine included, as Mitsuba does) and the
// solid-angle density with which sample() produces wi (delta lobes excluded: their eval is 0).
//
// The colour C a path carries is Vec3f (RGB, or the spectral bins' three) or Vec4f (four wavelengths:
// spectral paths, Wilkie et al.'s hero and three companions); every BSDF is a template on it,
// its Vec3f instantiation under the plain name (BsdfEval, Lambertian, ...).
template <class C>
struct BsdfEvalT {
    C f_cos{0.f};
    float pdf = 0.f;
};
using BsdfEval = BsdfEvalT<Vec3f>;

// sample(): weight = f |cos theta_i| / pdf. For a delta lobe, weight = its reflectance or
// transmittance / the probability of choosing it, and pdf = that probability. eta is the
// relative index crossed (eta_t / eta_i for a refraction, 1 otherwise). pdf = 0 and weight 0
// mark an invalid sample (the path ends).
template <class C>
struct BsdfSampleT {
    Vec3f wi{0.f, 0.f, 1.f};
    C weight{0.f};
    float pdf = 0.f;
    uint32_t lobe = BsdfLobe::none;
    float eta = 1.f;
    bool valid() const { return pdf > 0.f; }
    bool is_delta() const { return (lobe & BsdfLobe::specular) != 0; }
};
using BsdfSample = BsdfSampleT<Vec3f>;

// Below this GGX alpha a lobe is treated as a perfect mirror or refractor: the microfacet
// density would be too sharp for float (D peaks at 1/(pi alpha^2)) and sampling it is pointless.
constexpr float kSmoothAlpha = 1e-3f;

// A viewer closer to the surface plane than this (|wo.z|) sees nothing of a microfacet lobe:
// its 1 / cos factors would overflow float (1e-40 is a denormal) and its masking is 0 anyway.
// Lambertian needs no such cut.
constexpr float kMinCosTheta = 1e-12f;
inline bool grazing(const Vec3f& wo) { return !(std::abs(wo.z) >= kMinCosTheta); }  // NaN too

// |eta - 1| below this is an index-matched interface: nothing reflects (F < 3e-7) and the
// generalized half vector of a rough refraction degenerates, so it passes light straight on.
constexpr float kIndexMatched = 1e-3f;

// Mirror a local direction into the upper hemisphere's frame (z -> -z). A two-sided BSDF
// evaluates (flip_z(wo), flip_z(wi)) when wo.z < 0; for an isotropic lobe that is the same
// configuration seen from the other side.
inline Vec3f flip_z(const Vec3f& w) { return Vec3f(w.x, w.y, -w.z); }

// Both directions strictly on the same side of the surface; false if either lies in it. Signs,
// not the product of the z's, which underflows to 0 for tiny cosines.
inline bool same_hemisphere(const Vec3f& a, const Vec3f& b) {
    return (a.z > 0.f && b.z > 0.f) || (a.z < 0.f && b.z < 0.f);
}

// The mirror direction of w about the local normal z.
inline Vec3f reflect_z(const Vec3f& w) { return Vec3f(-w.x, -w.y, w.z); }

// Reflection of w about the unit normal m (both away from the surface).
inline Vec3f reflect(const Vec3f& w, const Vec3f& m) { return 2.f * glm::dot(w, m) * m - w; }

// Refraction of w (on m's side, dot(w, m) > 0) through the unit normal m into the medium
// with relative index eta = eta_other_side / eta_w_side. Returns false on total internal
// reflection. The result points away from the surface on the far side.
inline bool refract(const Vec3f& w, const Vec3f& m, float eta, Vec3f& wt) {
    const float cos_i = glm::dot(w, m);
    const float sin2_t = (1.f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.f) return false;
    const float cos_t = std::sqrt(1.f - sin2_t);
    wt = -w / eta + (cos_i / eta - cos_t) * m;
    return true;
}

// Average of a colour, the weight lobe selection uses (the lobes' albedos are colours).
inline float average(const Vec3f& c) { return (c.x + c.y + c.z) * (1.f / 3.f); }
inline float average(const Vec4f& c) { return (c.x + c.y + c.z + c.w) * 0.25f; }

}  // namespace voxray
