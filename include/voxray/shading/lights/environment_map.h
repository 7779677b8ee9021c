// A lat-long (equirectangular) HDR environment map with importance sampling: the texels as
// loaded (linear RGB, radiance up to the light's scale) and a Distribution2D over texel
// luminance x sin(theta), so bright texels are drawn often and the sphere's squeezed rows near
// the poles are not over-drawn.
//
// Convention (Blender's, which most HDRIs are authored for; docs/lights.md): world +z is up.
// A direction d in the map's frame has
//     u = 0.5 - atan2(d.y, d.x) / (2 pi)      in [0, 1), left to right across the image
//     v = atan2(d.z, hypot(d.x, d.y)) / pi + 0.5   in [0, 1], v = 1 the top row (+z)
// as in Cycles' direction_to_equirectangular (intern/cycles/kernel/camera/projection.h) and
// EEVEE's node_tex_environment_equirectangular: the image's centre column (u = 0.5) looks along
// +x, u = 0.25 along +y, u = 0.75 along -y, and the left/right edge (the seam) along -x.
//
// One reconstruction serves eval and pdf: radiance() is a nearest-texel lookup, constant over a
// texel like the sampling density (pbrt's practice), so radiance / pdf has no filtering bias
// and sample() can return both by re-reading its own direction. The solid-angle density is
// p(u, v) / (2 pi^2 sin theta); at the poles (sin theta = 0) it is 0, never NaN.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "voxray/core/distribution.h"
#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray {

// Blender's (u, v) of a unit direction, and back (the map's frame: before any rotation).
Vec2f equirect_uv(const Vec3f& d);
Vec3f equirect_direction(Vec2f uv);

class EnvironmentMap {
public:
    struct Sample {
        Vec3f direction{0.f, 0.f, 1.f};  // unit, the map's frame
        Vec3f radiance{0.f};             // texel value at direction (unscaled)
        float pdf = 0.f;                 // solid angle; 0 = no sample (a pole)
    };

    // Texels row by row from the top of the image (row 0 = +z, as images are stored), linear
    // RGB. Checks what load_environment_map's callers need (throws Error(loc, ...) naming
    // `name`): width = 2 x height, every value finite and >= 0, not black everywhere.
    EnvironmentMap(std::vector<Vec3f> texels, int width, int height, const std::string& name = "in-memory map",
                   const SourceLoc& loc = {});

    Vec3f radiance(const Vec3f& d) const;  // nearest texel
    Sample sample(Vec2f u) const;
    float pdf(const Vec3f& d) const;

    // The mean radiance over the sphere of directions, (1 / 4 pi) \int L dw, each texel weighted
    // by its exact solid angle: the ray caster's ambient term and the map's power.
    Vec3f mean_radiance() const { return m_mean; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    const Vec3f& texel(int x, int y) const { return m_texels[size_t(y) * size_t(m_width) + size_t(x)]; }
    const std::string& name() const { return m_name; }
    size_t size_bytes() const { return m_texels.size() * sizeof(Vec3f) + m_distribution.size_bytes(); }

private:
    std::vector<Vec3f> m_texels;
    int m_width, m_height;
    std::string m_name;
    Distribution2D m_distribution;  // over (u, theta / pi): rows in image order
    Vec3f m_mean{0.f};
};

// Reads a lat-long map with OpenImageIO: EXR, HDR (float, linear) or PNG, JPEG, TIFF (integer
// pixels are sRGB-encoded and linearised here; float TIFF is linear). Grey maps become RGB,
// alpha and further channels are ignored. Every failure is an Error at loc (the [[light]]
// table) that names the file: missing, not a readable image, not 2:1, a NaN/Inf/negative texel
// (the first one's x, y and value), or black everywhere.
std::shared_ptr<const EnvironmentMap> load_environment_map(const std::string& path, const SourceLoc& loc);

}  // namespace voxray
