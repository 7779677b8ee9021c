// Fresnel reflectance: the exact dielectric and conductor forms and the hemispherical averages
// (shading/bsdf/fresnel.h).
#include "voxray/shading/bsdf/fresnel.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace voxray {

float fresnel_dielectric(float cos_i, float eta, float* cos_t_out) {
    if (cos_i < 0.f) {  // incident from the far side: swap the media
        eta = 1.f / eta;
        cos_i = -cos_i;
    }
    cos_i = std::min(cos_i, 1.f);
    const float sin2_t = (1.f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.f) {
        if (cos_t_out) *cos_t_out = 0.f;
        return 1.f;
    }
    const float cos_t = std::sqrt(1.f - sin2_t);
    if (cos_t_out) *cos_t_out = cos_t;
    if (eta == 1.f) return 0.f;  // also avoids 0/0 at exact grazing
    const float r_s = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    const float r_p = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return 0.5f * (r_s * r_s + r_p * r_p);
}

template <class Colour>
Colour fresnel_conductor(float cos_i, const Colour& eta, const Colour& k) {
    using C = std::complex<float>;
    cos_i = std::clamp(cos_i, 0.f, 1.f);
    const float sin2_i = 1.f - cos_i * cos_i;
    Colour r;
    for (int c = 0; c < Colour::length(); ++c) {
        const C n(eta[c], k[c]);
        // Complex Snell: sin_t = sin_i / n, so cos_t = sqrt(1 - sin_i^2 / n^2) (principal root).
        const C cos_t = std::sqrt(C(1.f) - sin2_i / (n * n));
        const C r_s = (C(cos_i) - n * cos_t) / (C(cos_i) + n * cos_t);
        const C r_p = (n * cos_i - cos_t) / (n * cos_i + cos_t);
        r[c] = 0.5f * (std::norm(r_s) + std::norm(r_p));
    }
    return r;
}
template Vec3f fresnel_conductor(float, const Vec3f&, const Vec3f&);
template Vec4f fresnel_conductor(float, const Vec4f&, const Vec4f&);

float fresnel_hemispherical(float eta) {
    // Composite Simpson over mu in [0, 1]. From the rarer side (eta >= 1) the integrand is
    // smooth and 64 intervals give ~1e-7; from the denser side the TIR kink at the critical
    // angle costs accuracy (~1e-4), so diffuse_fresnel_internal avoids that case.
    constexpr int n = 64;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double mu = double(i) / n;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * 2.0 * mu * fresnel_dielectric(float(mu), eta);
    }
    return float(sum / (3.0 * n));
}

float diffuse_fresnel_internal(float eta) {
    // One entry per thread: a scene has few coatings and make_surface_bsdf runs per hit.
    thread_local float cached_eta = -1.f, cached_value = 0.f;
    if (eta == cached_eta) return cached_value;
    const float value = eta >= 1.f ? 1.f - (1.f - fresnel_hemispherical(eta)) / (eta * eta)
                                    : fresnel_hemispherical(1.f / eta);  // inside is the rarer side: smooth
    cached_eta = eta;
    cached_value = value;
    return value;
}

}  // namespace voxray
