// The BSDF of a mesh or CSG surface point for the path tracer, from the scene's SurfaceMaterial
// (shading/surface_material.h). `color` is the colour at the hit: the material's colour or a
// per-vertex colour map's value. roughness r maps to GGX alpha = r^2 throughout.
//
//   lambertian   Lambertian(color)
//   conductor    RoughConductor(r^2, metal named ? its complex IOR (metals.h) : Schlick F0 = color)
//   dielectric   RoughDielectric(eta = ior, r^2, tint = color)
//   plastic      RoughPlastic(color, eta = ior, r^2)
//   blinn_phong  DiffuseSpecular(rho_d = color diffuse, F0 = grey specular,
//                alpha = sqrt(2 / (shininess + 2)))
//   pbr          metallic 1: RoughConductor(r^2, Schlick F0 = color)
//                otherwise DiffuseSpecular(color (1 - metallic), F0 = mix(0.04, color, metallic), r^2)
//
// The Blinn-Phong alpha is the usual Phong-to-Beckmann match (alpha^2 = 2 / (n + 2), the
// Beckmann width whose lobe has the Phong exponent's spread); it is used as the GGX alpha,
// which has the same core and longer tails. The ray caster's ambient term has no counterpart:
// the path tracer's ambient light is a uniform environment. Wherever rho_d + F0 exceeds 1 in a
// channel both are divided by that sum so the BSDF cannot create energy. Surface opacity is
// the integrator's business (a stochastic pass-through), not the BSDF's.
#pragma once

#include "voxray/shading/bsdf/bsdf.h"
#include "voxray/shading/surface_material.h"

namespace voxray {

// Throws voxray::Error for a conductor whose metal name conductor_ior does not know (the scene
// parser rejects those first, with a did-you-mean).
Bsdf make_surface_bsdf(const SurfaceMaterial& m, const Vec3f& color);
// The same in C lanes: `color` in place of m.color, and a named metal's complex index per lane
// (eta, k; read only for a conductor with m.metal set).
template <class C>
BsdfT<C> make_surface_bsdf(const SurfaceMaterial& m, const C& color, const C& metal_eta, const C& metal_k);

// GGX alpha standing in for a Blinn-Phong exponent: sqrt(2 / (shininess + 2)).
float blinn_phong_alpha(float shininess);

// DiffuseSpecular with rho_d and F0 scaled down together where rho_d + F0 > 1 in a channel.
template <class C>
DiffuseSpecularT<C> make_diffuse_specular(const C& diffuse, const C& f0, float alpha);

}  // namespace voxray
