// The BSDF configurations every bsdf test runs over: each model x roughness (0.05, 0.3, 0.8,
// i.e. alpha = 0.0025, 0.09, 0.64, and smooth where it has lobes left to test) x relative index
// (1.5, 1/1.5, 1.33) x viewer (near normal, 45 degrees, grazing 85 degrees, below the surface /
// inside). Each case also says where the chi-square grid should put its pole and how tightly to
// warp it (chi2.h), so a sharp lobe is resolved.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "voxray/shading/bsdf/bsdf.h"

namespace voxray::test {

struct BsdfCase {
    std::string name;
    Bsdf bsdf;
    Vec3f wo;
    Vec3f axis{0.f, 0.f, 1.f};  // chi-square grid pole
    double scale = 1.0;         // chi-square theta warp
    // Which directions the chi-square test histograms: 0 all, +1 those on wo's side of the
    // surface, -1 those across it (the rest count as "elsewhere").
    int side = 0;
    bool on_side(const Vec3f& wi) const { return side == 0 || (wi.z * wo.z > 0.f) == (side > 0); }
};

// The unit direction at polar angle theta from +z (above 90: below the surface), azimuth 30
// degrees so nothing lines up with the frame's axes.
inline Vec3f direction_at(float theta_deg, float phi_deg = 30.f) {
    const float t = theta_deg * kPiF / 180.f, p = phi_deg * kPiF / 180.f;
    return Vec3f(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
}

// The grid warp for a lobe of GGX width alpha: a sharp lobe needs cells of a fraction of alpha.
inline double lobe_scale(float alpha) { return alpha >= 0.3f ? 1.0 : std::clamp(4.0 * alpha, 0.01, 1.0); }

inline std::string case_name(const char* model, float alpha, float theta, const std::string& extra = "") {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s alpha=%g theta_o=%g%s", model, alpha, theta, extra.c_str());
    return buf;
}

inline const float kAlphas[] = {0.0025f, 0.09f, 0.64f};  // roughness 0.05, 0.3, 0.8

inline std::vector<BsdfCase> lambertian_cases() {
    std::vector<BsdfCase> v;
    for (float th : {10.f, 60.f, 85.f, 135.f})
        v.push_back({case_name("lambertian", 0.f, th), Lambertian(Vec3f(0.7f, 0.5f, 0.3f)), direction_at(th)});
    return v;
}

// Glossy reflection cases pole the grid on the mirror direction when the lobe is narrow.
inline void add_reflection_case(std::vector<BsdfCase>& v, const std::string& name, const Bsdf& b, float alpha,
                                float theta) {
    const Vec3f wo = direction_at(theta);
    const bool narrow = alpha < 0.3f;
    v.push_back({name, b, wo, narrow ? reflect_z(wo) : Vec3f(0.f, 0.f, 1.f), lobe_scale(alpha)});
}

inline std::vector<BsdfCase> conductor_cases() {
    std::vector<BsdfCase> v;
    for (float a : kAlphas)
        for (float th : {10.f, 45.f, 85.f, 120.f})
            add_reflection_case(v, case_name("conductor", a, th),
                                RoughConductor(a, ConductorFresnel::schlick(Vec3f(0.9f, 0.6f, 0.3f))), a, th);
    return v;
}

inline std::vector<BsdfCase> dielectric_cases() {
    std::vector<BsdfCase> v;
    for (float eta : {1.5f, 1.f / 1.5f, 1.33f})
        for (float a : kAlphas)
            for (float th : {30.f, 85.f, 135.f}) {
                const RoughDielectric b(eta, a, Vec3f(1.f, 0.9f, 0.8f));
                const Vec3f wo = direction_at(th);
                char extra[32];
                std::snprintf(extra, sizeof extra, " eta=%.4g", eta);
                const std::string name = case_name("dielectric", a, th, extra);
                if (a >= 0.3f) {
                    v.push_back({name, b, wo});
                    continue;
                }
                // Two sharp peaks that no one grid resolves: one case per side, poled on its peak;
                // the other side's samples and mass go to the harness's "elsewhere" cell.
                v.push_back({name + " [reflection side]", b, wo, reflect_z(wo), lobe_scale(a), +1});
                const float eta_rel = wo.z > 0.f ? eta : 1.f / eta;
                const Vec3f o = wo.z > 0.f ? wo : flip_z(wo);
                Vec3f t;
                if (refract(o, Vec3f(0.f, 0.f, 1.f), eta_rel, t))
                    v.push_back({name + " [refraction side]", b, wo, wo.z > 0.f ? t : flip_z(t), lobe_scale(a), -1});
                else  // total internal reflection: only rough microfacets let a little through
                    v.push_back({name + " [refraction side]", b, wo, Vec3f(0.f, 0.f, wo.z > 0.f ? -1.f : 1.f), 1.0,
                                 -1});
            }
    return v;
}

inline std::vector<BsdfCase> plastic_cases() {
    std::vector<BsdfCase> v;
    for (float a : {0.f, 0.0025f, 0.09f, 0.64f})
        for (float th : {30.f, 85.f, 135.f}) {
            const RoughPlastic b(Vec3f(0.6f, 0.4f, 0.2f), 1.5f, a);
            if (a == 0.f)
                v.push_back({case_name("plastic", a, th), b, direction_at(th)});
            else
                add_reflection_case(v, case_name("plastic", a, th), b, a, th);
        }
    return v;
}

inline std::vector<BsdfCase> diffuse_specular_cases() {
    std::vector<BsdfCase> v;
    for (float a : {0.f, 0.0025f, 0.09f, 0.64f})
        for (float th : {30.f, 85.f, 135.f}) {
            const DiffuseSpecular b(Vec3f(0.5f, 0.4f, 0.3f), Vec3f(0.3f), a);
            if (a == 0.f)
                v.push_back({case_name("diffuse-specular", a, th), b, direction_at(th)});
            else
                add_reflection_case(v, case_name("diffuse-specular", a, th), b, a, th);
        }
    return v;
}

inline std::vector<BsdfCase> all_cases() {
    std::vector<BsdfCase> v;
    for (auto&& part : {lambertian_cases(), conductor_cases(), dielectric_cases(), plastic_cases(),
                        diffuse_specular_cases()})
        v.insert(v.end(), part.begin(), part.end());
    return v;
}

}  // namespace voxray::test
