// The isotropic GGX (Trowbridge-Reitz) microfacet distribution shared by the rough BSDFs: the
// normal density D, Smith's masking Lambda / G1, the height-correlated masking-shadowing G2,
// and sampling of the normals visible from a direction (Heitz 2018, "Sampling the GGX
// distribution of visible normals") with its density.
//
// alpha is the GGX width (the scene's roughness squared). Everything works in the local frame
// (z = the macro normal) and takes directions with w.z > 0: the BSDFs mirror a viewer below the
// surface into the upper hemisphere first.
//
// G2 is the height-correlated form 1 / (1 + Lambda(wo) + Lambda(wi)) (Heitz 2014, "Understanding
// the masking-shadowing function"): more accurate than the separable G1(wo) G1(wi) and just as
// reciprocal. pbrt-v4 uses it for reflection and transmission alike, as we do.
#pragma once

#include <cmath>

#include "voxray/core/math.h"
#include "voxray/core/sampling.h"
#include "voxray/shading/bsdf/bsdf_types.h"

namespace voxray {

class GgxDistribution {
public:
    explicit GgxDistribution(float alpha) : m_alpha(std::max(alpha, 0.f)) {}

    float alpha() const { return m_alpha; }
    bool effectively_smooth() const { return m_alpha < kSmoothAlpha; }

    // D(m) for a unit normal m; 0 below the surface. Written with sin^2 = m.x^2 + m.y^2 rather
    // than 1 - cos^2: near the peak of a sharp lobe 1 - cos^2 cancels to the size of alpha^2.
    float d(const Vec3f& m) const {
        if (m.z <= 0.f) return 0.f;
        const float a2 = m_alpha * m_alpha;
        const float t = m.x * m.x + m.y * m.y + m.z * m.z * a2;
        return a2 / (kPiF * t * t);
    }

    // Smith's Lambda(w) = (sqrt(1 + alpha^2 tan^2) - 1) / 2, written without the cancellation
    // for small alpha tan; infinite for a direction in the surface (G1 = 0 there).
    float lambda(const Vec3f& w) const {
        const float z2 = w.z * w.z;
        if (z2 == 0.f) return kInfinity;
        const float a2t2 = m_alpha * m_alpha * (w.x * w.x + w.y * w.y) / z2;
        if (std::isinf(a2t2)) return kInfinity;
        return a2t2 / (2.f * (1.f + std::sqrt(1.f + a2t2)));
    }
    float g1(const Vec3f& w) const { return 1.f / (1.f + lambda(w)); }
    float g2(const Vec3f& wo, const Vec3f& wi) const { return 1.f / (1.f + lambda(wo) + lambda(wi)); }

    // Density of the normals visible from w (w.z > 0), per solid angle of m:
    //   D_w(m) = G1(w) max(0, w.m) D(m) / w.z.
    float visible_pdf(const Vec3f& w, const Vec3f& m) const {
        if (!(w.z > 0.f)) return 0.f;
        const float cos_wm = glm::dot(w, m);
        if (!(cos_wm > 0.f)) return 0.f;
        return g1(w) * cos_wm * d(m) / w.z;
    }

    // A normal drawn from D_w (w.z > 0): stretch w to the alpha = 1 configuration, where the
    // visible normals are uniform on the projected hemisphere, sample that as a disk whose
    // far half is foreshortened by the hemisphere's tilt, and unstretch.
    Vec3f sample_visible(const Vec3f& w, Vec2f u) const {
        const Vec3f wh = glm::normalize(Vec3f(m_alpha * w.x, m_alpha * w.y, w.z));
        const float len2 = wh.x * wh.x + wh.y * wh.y;
        const Vec3f t1 = len2 > 0.f ? Vec3f(-wh.y, wh.x, 0.f) / std::sqrt(len2) : Vec3f(1.f, 0.f, 0.f);
        const Vec3f t2 = glm::cross(wh, t1);
        Vec2f p = sample_concentric_disk(u);  // any area-uniform disk map will do
        const float h = safe_sqrt(1.f - p.x * p.x);
        const float s = 0.5f * (1.f + wh.z);
        p.y = (1.f - s) * h + s * p.y;
        const float pz = safe_sqrt(1.f - p.x * p.x - p.y * p.y);
        const Vec3f nh = p.x * t1 + p.y * t2 + pz * wh;
        return glm::normalize(Vec3f(m_alpha * nh.x, m_alpha * nh.y, std::max(0.f, nh.z)));
    }

private:
    float m_alpha;
};

}  // namespace voxray
