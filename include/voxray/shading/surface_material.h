// How a mesh or CSG surface looks: Blinn-Phong (the ray caster's model, seed 003 §4.4) or a
// simple physically based model (Lambert + GGX microfacet specular with Schlick Fresnel), with
// an opacity for translucent surfaces composited with the volume around them.
#pragma once

#include <optional>
#include <string>

#include "voxray/core/math.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/shading/bsdf/dispersion.h"

namespace voxray {

// blinn_phong and pbr are the ray caster's models; the path tracer maps them to BSDFs
// (shading/bsdf/surface_bsdf.h) and has four of its own: lambertian, conductor (rough metal,
// GGX), dielectric (rough glass/resin: reflection and refraction) and plastic (a dielectric
// coating over a diffuse base). The ray caster shades those four with the pbr lobe.
enum class SurfaceModel { blinn_phong, pbr, lambertian, conductor, dielectric, plastic };

struct SurfaceMaterial {
    SurfaceModel model = SurfaceModel::blinn_phong;
    Vec3f color{0.8f, 0.8f, 0.8f};  // diffuse albedo (linear RGB)
    float opacity = 1.f;            // 1: opaque; below 1 the surface is composited like a sample
    // Blinn-Phong
    float ambient = 0.15f, diffuse = 0.8f, specular = 0.25f, shininess = 40.f;
    // pbr
    float roughness = 0.4f;         // GGX alpha = roughness^2
    float metallic = 0.f;           // 0: dielectric with F0 = 0.04; 1: F0 = color
    // path tracer models
    float ior = 1.5f;               // dielectric, plastic: index of refraction inside / outside
    // A dispersive glass (material.ior = { cauchy | sellmeier | glass }): ior is its index at the
    // d line; a spectral path pass sets channel_ior to each channel's wavelength's index and
    // ior to the hero's (channel 0). channel_ior stays 0 elsewhere: no dispersion.
    std::optional<Dispersion> dispersion;
    Vec3f channel_ior{0.f};
    std::string metal;              // conductor: a named metal's complex IOR; empty: F0 = color (Schlick)
    // A spectral pass sets a named metal's index per channel, at each channel's wavelength
    // (metals.h conductor_ior_at); 0 elsewhere: the RGB triple.
    Vec3f channel_metal_eta{0.f}, channel_metal_k{0.f};
};

// Radiance leaving a surface point towards the viewer. `normal` faces the viewer (the caller
// flips it); `visibility[i]` is the light's transmittance to the point (shadows), or null.
Vec3f shade_surface(const SurfaceMaterial& m, const Vec3f& normal, const Vec3f& position,
                    const ShadingContext& ctx, const float* visibility);

}  // namespace voxray
