// Fresnel reflectance at a smooth interface: exact for a dielectric (real index) and for a
// conductor (complex index eta + i k, one per RGB channel), Schlick's approximation from a
// normal-incidence colour F0, and the hemispherical (diffuse) averages a coating needs.
//
// All take cos_i = cos of the angle between the incident direction and the normal on the
// incident side. eta is always relative: index of the far side / index of the incident side.
#pragma once

#include "voxray/core/math.h"

namespace voxray {

// Unpolarised reflectance of a dielectric interface, (R_s + R_p) / 2, with total internal
// reflection (1) when the transmitted sine would exceed 1. A negative cos_i means the
// incident direction is on the far side: the interface is seen with 1/eta. eta = 1 gives 0.
// cos_t (if not null) receives |cos| of the transmitted angle (0 on TIR).
float fresnel_dielectric(float cos_i, float eta, float* cos_t = nullptr);

// Unpolarised reflectance of a conductor with complex index eta + i k (relative to the outside
// medium), per channel. Exact: r_s, r_p from the complex Snell cosine. cos_i is clamped to
// [0, 1]. At normal incidence it is ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
template <class C>
C fresnel_conductor(float cos_i, const C& eta, const C& k);

// Schlick's approximation F0 + (1 - F0)(1 - cos)^5, the ray caster's and glTF's form.
template <class C>
inline C fresnel_schlick(const C& f0, float cos_i) {
    const float m = std::clamp(1.f - cos_i, 0.f, 1.f);
    const float m2 = m * m;
    return f0 + (C(1.f) - f0) * (m2 * m2 * m);
}

// The cosine-weighted hemispherical average of the dielectric reflectance seen from the side
// with relative index eta:  F_avg(eta) = integral_0^1 2 mu F(mu, eta) dmu.
float fresnel_hemispherical(float eta);

// The internal diffuse reflectance of a coating of index eta (relative to outside): the
// fraction of diffuse (cosine-distributed) light inside that the interface reflects back in,
// F_int = F_avg(1 / eta). For eta > 1 this integrand has a kink at the critical angle, so it
// is computed from the smooth outside average by energy balance across the interface,
// eta^2 (1 - F_int) = 1 - F_avg(eta). About 0.596 for eta = 1.5.
float diffuse_fresnel_internal(float eta);

}  // namespace voxray
