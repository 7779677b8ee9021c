// A coloured absorber for the path tracer ([volume.medium] absorption_length = L): the volume
// absorbs per channel -- per wavelength in spectral passes -- and never scatters, with the
// extinction of render.mode = "absorption" (integrator/absorption.cpp):
//     sigma_c(x) = a(f) * (-ln tau_c(f)) / L,
// a the opacity classification, tau the material colour read as the transmittance of a layer L
// thick. A path segment crossing it is attenuated by T_c = exp(-integral sigma_c), estimated by
// ratio tracking (unbiased) against one majorant for the whole volume -- the classifier's
// largest alpha over the volume's values times the material's largest -ln tau over L -- the
// tentative collisions shared by the channels. Directions do not depend on the colour, so
// spectral paths carry their four wavelengths through it together (the fourth lane's material
// colours beside the first three's).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "../ray_march.h"
#include "tracking.h"
#include "voxray/core/rng.h"
#include "voxray/core/sampling.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/sampler.h"

namespace voxray {

template <class T>
class ColouredAbsorber {
public:
    // `fourth`: a four-wavelength path's fourth lane (its colour's first channel), else null.
    ColouredAbsorber(const VolumeObject& obj, const LinearMaterial& material, float length, const LinearMaterial* fourth = nullptr)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()), m_material(material),
          m_inv_length(1.f / length), m_needs_gradient(obj.opacity.needs_gradient()),
          m_gradient_normalisation(obj.gradient_normalisation) {
        float tau_min = 1.f;
        for (const MaterialPoint& p : material.points())
            tau_min = std::min({tau_min, p.material.color.r, p.material.color.g, p.material.color.b});
        if (fourth) {
            m_fourth = *fourth;
            for (const MaterialPoint& p : fourth->points()) tau_min = std::min(tau_min, p.material.color.r);
        }
        const float alpha_max = obj.opacity.max_alpha(float(obj.volume.min_value()), float(obj.volume.max_value()));
        m_sigma_bar = alpha_max * -std::log(std::clamp(tau_min, 1e-30f, 1.f)) * m_inv_length;
    }

    IndexRay index_ray(const Ray& ray) const { return to_index_ray(m_obj, m_frame, ray); }

    // Extinction per mm at index point p in the lanes C (three, or four with the fourth lane's
    // colours); NaN values absorb nothing.
    template <class C = Vec3f>
    C sigma(const Vec3f& p) const {
        const float f = m_sampler.value(p);
        if (!std::isfinite(f)) return C(0.f);
        const Vec3f grad = m_needs_gradient ? m_frame.gradient_to_world * m_sampler.gradient(p) : Vec3f(0.f);
        const float a = m_obj.opacity(f, glm::length(grad) * m_gradient_normalisation);
        if (!(a > 0.f)) return C(0.f);
        C tau;
        if constexpr (C::length() == 3) tau = m_material(f).color;
        else tau = C(m_material(f).color, (*m_fourth)(f).color.r);
        tau = glm::clamp(tau, C(1e-30f), C(1.f));
        C s;
        for (int k = 0; k < C::length(); ++k) s[k] = -a * m_inv_length * std::log(tau[k]);
        return s;
    }

    // T_c over the index ray's [t0, t1) (world mm), clipped to the grid.
    template <class C = Vec3f>
    C transmittance(const IndexRay& ir, float t0, float t1, Rng& rng, TrackingCounters& tc) const {
        t0 = std::max(t0, ir.iv.t0);
        t1 = std::min(t1, ir.iv.t1);
        C tr(1.f);
        if (!(t1 > t0) || !(m_sigma_bar > 0.f)) return tr;
        for (float t = t0;;) {
            t -= std::log(1.f - rng.uniform()) / m_sigma_bar;
            if (t >= t1) break;
            ++tc.tentative;
            const C s = sigma<C>(ir.at(t));
            if (max_component(s) > m_sigma_bar * (1.f + 1e-5f)) ++tc.bound_violations;
            tr *= glm::max(C(0.f), C(1.f) - s / m_sigma_bar);
            if (max_component(tr) <= 0.f) break;
        }
        return tr;
    }

private:
    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    LinearMaterial m_material;
    std::optional<LinearMaterial> m_fourth;
    float m_inv_length;
    bool m_needs_gradient;
    float m_gradient_normalisation;
    float m_sigma_bar = 0.f;
};

}  // namespace voxray
