// The path tracer's lights: a closed set dispatched by tag (STYLE habit 1), each alternative a
// small class in its own header with the interface below. World space, millimetres; radiometry
// per light.h (W/m^2, W/m^2/sr, W/sr) with lengths in metres where they matter (light_sample.h).
//
//   LightSample sample(p, u)   a direction wi from p towards the light, its radiance along -wi
//                              (not divided by pdf), the solid-angle pdf, the distance to the
//                              light (mm; kInfinity for infinite lights); for delta lights pdf 1
//                              and delta = true, radiance then being the irradiance delivered.
//   intersect(ray, tmax, t)    sphere and rect: the ray's first hit of the emitter in (0, tmax).
//   emitted(p, w)              radiance a ray from p along w receives from this light: area
//                              lights where the ray hits them (0 on a one-sided rect's back),
//                              suns and environments for a ray that escapes; 0 for delta lights.
//   pdf(p, w)                  the density sample(p, .) has at w (0 for delta lights); for a
//                              sample s, pdf(p, s.wi) == s.pdf and emitted(p, s.wi) == s.radiance.
//   is_delta()                 point lights, and suns narrower than 1e-4 rad: no MIS, and never
//                              hit by a BSDF sample.
//   is_infinite()              directional and environment: seen by rays that leave the scene.
//   power(scene_radius_mm)     an estimate of the emitted power (W) for LightSampler.
//
// MIS (the integrator's side): a light sample's weight is power_heuristic(pmf * s.pdf,
// bsdf_pdf); a BSDF-sampled ray that hits (or escapes to) light i weighs its emitted() by
// power_heuristic(bsdf_pdf, LightSampler::pmf(i) * pdf(p, w)). The selection pmf belongs in
// both, or the weights do not sum to one.
//
// To add a light: its header in shading/lights/, a line in the variant, a case in
// make_path_lights.cpp, a section in docs/lights.md.
#pragma once

#include <type_traits>
#include <variant>

#include "voxray/shading/lights/directional_light.h"
#include "voxray/shading/lights/environment_light.h"
#include "voxray/shading/lights/point_light.h"
#include "voxray/shading/lights/rect_light.h"
#include "voxray/shading/lights/sphere_light.h"

namespace voxray {

class PathLight {
public:
    using Variant = std::variant<DirectionalLight, PointLight, SphereLight, RectLight, EnvironmentLight>;

    template <class L>
        requires(!std::is_same_v<std::decay_t<L>, PathLight>)
    PathLight(L light) : m_impl(std::move(light)) {}

    LightSample sample(const Vec3f& p, Vec2f u) const {
        return std::visit([&](const auto& l) { return l.sample(p, u); }, m_impl);
    }
    bool intersect(const Ray& ray, float tmax, float& t) const {
        return std::visit([&](const auto& l) { return l.intersect(ray, tmax, t); }, m_impl);
    }
    Vec3f emitted(const Vec3f& p, const Vec3f& w) const {
        return std::visit([&](const auto& l) { return l.emitted(p, w); }, m_impl);
    }
    float pdf(const Vec3f& p, const Vec3f& w) const {
        return std::visit([&](const auto& l) { return l.pdf(p, w); }, m_impl);
    }
    bool is_delta() const {
        return std::visit([](const auto& l) { return l.is_delta(); }, m_impl);
    }
    bool is_infinite() const {
        return std::visit([](const auto& l) { return l.is_infinite(); }, m_impl);
    }
    float power(float scene_radius_mm) const {
        return std::visit([&](const auto& l) { return l.power(scene_radius_mm); }, m_impl);
    }
    // Bytes held beyond the object itself (an environment map's texels and distribution).
    size_t size_bytes() const {
        if (const auto* e = std::get_if<EnvironmentLight>(&m_impl)) return e->size_bytes();
        return 0;
    }

    const Variant& variant() const { return m_impl; }
    template <class L> const L* get() const { return std::get_if<L>(&m_impl); }

private:
    Variant m_impl;
};

}  // namespace voxray
