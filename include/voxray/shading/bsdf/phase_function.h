// Phase functions of the participating media: how a scattering event in a volume redirects
// light. A closed set dispatched by tag (STYLE habit 1), in world space (no shading frame: the
// functions only depend on the angle between the two directions).
//
// Convention, the BSDFs' one: wo points towards the viewer (the previous path vertex), wi towards
// the light (the next vertex). Light arrives travelling along -wi and leaves along wo, so the
// scattering angle theta between the two travel directions has
//     cos theta = dot(-wi, wo) = -dot(wo, wi).
// Henyey-Greenstein with g > 0 scatters forwards: theta small, wi close to -wo, and its mean
// cosine E[cos theta] = g means E[dot(wo, wi)] = -g.
//
// Both sample the density exactly, so sample().value = sample().pdf = eval(wo, wi): a phase
// sample's weight is 1 (the medium's albedo is applied by the integrator).
#pragma once

#include <algorithm>
#include <cmath>
#include <variant>

#include "voxray/core/math.h"
#include "voxray/core/sampling.h"

namespace voxray {

struct PhaseSample {
    Vec3f wi{0.f, 0.f, 1.f};
    float value = 0.f;  // p(wo, wi), per steradian
    float pdf = 0.f;    // = value
};

// 1 / (4 pi) in every direction.
class Isotropic {
public:
    float eval(const Vec3f&, const Vec3f&) const { return kInv4PiF; }
    PhaseSample sample(const Vec3f&, Vec2f u) const { return {sample_uniform_sphere(u), kInv4PiF, kInv4PiF}; }
    float mean_cosine() const { return 0.f; }
};

// p(theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^(3/2)), g in (-1, 1): forward for g > 0.
// g is clamped to [-0.999, 0.999]; below |g| = 1e-3 sampling uses the isotropic warp (the
// inverse CDF divides by g).
class HenyeyGreenstein {
public:
    explicit HenyeyGreenstein(float g) : m_g(std::clamp(g, -0.999f, 0.999f)) {}

    // The density of the scattering angle's cosine mu = cos theta, per steradian.
    float density(float mu) const {
        const float denom = 1.f + m_g * m_g - 2.f * m_g * mu;  // >= (1 - |g|)^2 > 0
        return kInv4PiF * (1.f - m_g * m_g) / (denom * std::sqrt(denom));
    }
    float eval(const Vec3f& wo, const Vec3f& wi) const { return density(-glm::dot(wo, wi)); }

    PhaseSample sample(const Vec3f& wo, Vec2f u) const {
        // Inverting the CDF of mu, P(mu) = (1 - g^2) / (2g) [1 / sqrt(1 + g^2 - 2 g mu) - 1 / (1 + g)].
        float mu;
        if (std::abs(m_g) < 1e-3f) {
            mu = 1.f - 2.f * u.x;
        } else {
            const float sq = (1.f - m_g * m_g) / (1.f - m_g + 2.f * m_g * u.x);
            mu = std::clamp((1.f + m_g * m_g - sq * sq) / (2.f * m_g), -1.f, 1.f);
        }
        const float sin_theta = safe_sqrt(1.f - mu * mu), phi = 2.f * kPiF * u.y;
        // The outgoing travel direction is wo; the incoming one, -wi, makes the angle theta with it.
        const Vec3f travel_in = Frame::from_normal(wo).to_world(
            Vec3f(sin_theta * std::cos(phi), sin_theta * std::sin(phi), mu));
        const float p = density(mu);
        return {-travel_in, p, p};
    }
    float g() const { return m_g; }
    float mean_cosine() const { return m_g; }

private:
    float m_g;
};

class PhaseFunction {
public:
    using Variant = std::variant<Isotropic, HenyeyGreenstein>;

    PhaseFunction() = default;  // isotropic
    template <class P> PhaseFunction(P phase) : m_impl(std::move(phase)) {}

    float eval(const Vec3f& wo, const Vec3f& wi) const {
        return std::visit([&](const auto& p) { return p.eval(wo, wi); }, m_impl);
    }
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return eval(wo, wi); }  // exact sampling
    PhaseSample sample(const Vec3f& wo, Vec2f u) const {
        return std::visit([&](const auto& p) { return p.sample(wo, u); }, m_impl);
    }
    float mean_cosine() const {
        return std::visit([](const auto& p) { return p.mean_cosine(); }, m_impl);
    }
    const Variant& variant() const { return m_impl; }

private:
    Variant m_impl;
};

}  // namespace voxray
