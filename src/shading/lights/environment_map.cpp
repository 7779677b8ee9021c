// EnvironmentMap: the lat-long mapping, its checks, nearest-texel radiance and the importance
// sampling by a Distribution2D over luminance x sin(theta) (environment_map.h).
#include "voxray/shading/lights/environment_map.h"

#include <cmath>
#include <cstdio>

#include "voxray/core/sampling.h"

namespace voxray {

namespace {

constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

// The map's sampling coordinates of a unit direction: x = u (Blender's), y = theta / pi from
// +z (so y runs down the image rows like the texels), and sin(theta) from the xy-length,
// which keeps its precision at the poles where sin(acos(z)) would not.
struct MapCoords {
    Vec2f xy;
    float sin_theta;
};
MapCoords map_coords(const Vec3f& d) {
    const float r = std::hypot(d.x, d.y);
    float u = 0.5f - std::atan2(d.y, d.x) * (0.5f * kInvPiF);
    u -= std::floor(u);  // atan2 = -pi (the seam, y = -0) gives u = 1: wrap it to 0
    float y = std::atan2(r, d.z) * kInvPiF;
    if (!(u >= 0.f)) u = 0.f;  // a NaN direction (a caller's bug) reads texel 0, not UB
    if (!(y >= 0.f)) y = 0.f;
    return {Vec2f(std::min(u, kOneMinusEpsilon), std::min(y, kOneMinusEpsilon)), r};
}

Vec3f direction_from_xy(Vec2f xy) {
    const float theta = kPiF * xy.y, phi = kPiF * (1.f - 2.f * xy.x);
    const float s = std::sin(theta);
    return Vec3f(s * std::cos(phi), s * std::sin(phi), std::cos(theta));
}

std::string texel_name(int x, int y) { return "(" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

std::string value_name(float v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0.f ? "+Inf" : "-Inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", double(v));
    return buf;
}

}  // namespace

Vec2f equirect_uv(const Vec3f& d) {
    const MapCoords c = map_coords(d);
    return Vec2f(c.xy.x, 1.f - c.xy.y);
}

Vec3f equirect_direction(Vec2f uv) { return direction_from_xy(Vec2f(uv.x, 1.f - uv.y)); }

EnvironmentMap::EnvironmentMap(std::vector<Vec3f> texels, int width, int height, const std::string& name,
                               const SourceLoc& loc)
    : m_texels(std::move(texels)), m_width(width), m_height(height), m_name(name) {
    const std::string what = "environment map '" + name + "'";
    if (width <= 0 || height <= 0 || width != 2 * height)
        throw Error(loc, what + " is " + std::to_string(width) + "x" + std::to_string(height) +
                             "; a lat-long map must be twice as wide as it is tall (width = 2 x height, e.g. 2048x1024)");
    if (m_texels.size() != size_t(width) * size_t(height))
        throw Error(loc, what + " has " + std::to_string(m_texels.size()) + " texels for " + std::to_string(width) +
                             "x" + std::to_string(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = texel(x, y)[c];
                if (std::isfinite(v) && v >= 0.f) continue;
                throw Error(loc, what + " has " + value_name(v) + " in channel " + "RGB"[c] + " of texel " +
                                     texel_name(x, y) + " (x from the left, y from the top, 0-based)" +
                                     "; environment texels must be finite and >= 0");
            }

    // Importance: luminance x sin(theta) at the row's centre, the texel's share of solid angle
    // up to a constant. The mean weighs each texel by its exact solid angle instead.
    std::vector<float> weights(m_texels.size());
    double mean[3] = {0.0, 0.0, 0.0};
    for (int y = 0; y < height; ++y) {
        const double t0 = kPi * y / height, t1 = kPi * (y + 1) / height;
        const double solid_angle = 2.0 * kPi / width * (std::cos(t0) - std::cos(t1));
        const float sin_c = float(std::sin(0.5 * (t0 + t1)));
        for (int x = 0; x < width; ++x) {
            const Vec3f& L = texel(x, y);
            weights[size_t(y) * size_t(width) + size_t(x)] = luminance(L) * sin_c;
            for (int c = 0; c < 3; ++c) mean[c] += double(L[c]) * solid_angle;
        }
    }
    m_mean = Vec3f(float(mean[0] / (4.0 * kPi)), float(mean[1] / (4.0 * kPi)), float(mean[2] / (4.0 * kPi)));
    m_distribution = Distribution2D(weights, width, height);
    if (m_distribution.integral() <= 0.f)
        throw Error(loc, what + " is black everywhere, so it emits no light; use a map with some non-zero texels, "
                                "or drop the light");
}

Vec3f EnvironmentMap::radiance(const Vec3f& d) const {
    const MapCoords c = map_coords(d);
    const int x = std::min(int(c.xy.x * float(m_width)), m_width - 1);
    const int y = std::min(int(c.xy.y * float(m_height)), m_height - 1);
    return texel(x, y);
}

float EnvironmentMap::pdf(const Vec3f& d) const {
    const MapCoords c = map_coords(d);
    if (!(c.sin_theta > 0.f)) return 0.f;  // a pole: a set of measure zero with no density
    // dw = sin(theta) dtheta dphi = 2 pi^2 sin(theta) dx dy.
    return m_distribution.pdf(c.xy) / (2.f * kPiF * kPiF * c.sin_theta);
}

EnvironmentMap::Sample EnvironmentMap::sample(Vec2f u) const {
    const Distribution2D::Sample s = m_distribution.sample(u);
    Sample out;
    out.direction = direction_from_xy(s.p);
    // Radiance and pdf re-read at the direction itself: a direction that rounds onto the next
    // texel then still gets a matching pair (the density is that texel's, equally valid: the
    // two differ only on the texel edge, a set of measure zero).
    out.radiance = radiance(out.direction);
    out.pdf = pdf(out.direction);
    return out;
}

}  // namespace voxray
