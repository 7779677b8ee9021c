// The classified volume as a participating medium, for one voxel type T: sigma_t, albedo and
// the gradient at an index-space point, plus the majorants the trackers walk (tracking.h). It
// reads what the ray caster reads -- the same reconstruction, gradient estimator, multifield
// probes, clip planes and classification -- so one scene describes both integrators
// (classify/medium.h for the two forms of the medium).
#pragma once

#include <optional>

#include "../field_probe.h"
#include "../ray_march.h"
#include "voxray/classify/medium.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/sampler.h"

namespace voxray {

// Trilinear reconstruction of an f32 grid at index point p (clamped to the grid): the hot path of
// the pre-classified sigma_t, which the trackers read at every tentative collision. The same
// interpolant as Sampler's trilinear, without its dispatch and one-voxel-axis cases (every axis
// here has at least two voxels).
class TrilinearF32 {
public:
    explicit TrilinearF32(const Volume& v)
        : m_data(v.data<float>()), m_n(v.dims()), m_sy(size_t(v.dims().x)), m_sz(size_t(v.dims().x) * size_t(v.dims().y)),
          m_hi(Vec3f(v.dims() - 1)) {}
    static bool applies(const Volume& v) { return v.dims().x >= 2 && v.dims().y >= 2 && v.dims().z >= 2; }

    // The lattice cells [i, i+1] x [j, j+1] x [k, k+1] (one fewer than voxels per axis), and the
    // eight values at the corners of cell c as v[z][y][x].
    Vec3i cells() const { return m_n - 1; }
    // Returns whether any of them is non-zero.
    bool corners(const Vec3i& c, float v[2][2][2]) const {
        const float* d = m_data + size_t(c.z) * m_sz + size_t(c.y) * m_sy + size_t(c.x);
        v[0][0][0] = d[0], v[0][0][1] = d[1], v[0][1][0] = d[m_sy], v[0][1][1] = d[m_sy + 1];
        v[1][0][0] = d[m_sz], v[1][0][1] = d[m_sz + 1], v[1][1][0] = d[m_sz + m_sy], v[1][1][1] = d[m_sz + m_sy + 1];
        const float* f = &v[0][0][0];
        return std::max({f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]}) > 0.f;
    }

    [[gnu::always_inline]] float operator()(Vec3f p) const {
        p = glm::clamp(p, Vec3f(0.f), m_hi);
        const int i = std::min(int(p.x), m_n.x - 2), j = std::min(int(p.y), m_n.y - 2), k = std::min(int(p.z), m_n.z - 2);
        const float fx = p.x - float(i), fy = p.y - float(j), fz = p.z - float(k);
        const float* d = m_data + size_t(k) * m_sz + size_t(j) * m_sy + size_t(i);
        auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
        const float c00 = lerp(d[0], d[1], fx), c10 = lerp(d[m_sy], d[m_sy + 1], fx);
        const float c01 = lerp(d[m_sz], d[m_sz + 1], fx), c11 = lerp(d[m_sz + m_sy], d[m_sz + m_sy + 1], fx);
        return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
    }

private:
    const float* m_data;
    Vec3i m_n;
    size_t m_sy, m_sz;
    Vec3f m_hi;
};

template <class T>
class VolumeMedium {
public:
    VolumeMedium(const VolumeObject& obj, const MediumDesc& desc, const LinearMaterial& material)
        : m_obj(obj), m_grids(*obj.medium), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_material(material), m_albedo(desc.albedo), m_classifier(m_grids.classifier),
          m_needs_gradient(m_grids.classifier.needs_gradient()), m_gradient_normalisation(obj.gradient_normalisation),
          m_zero_gradient(obj.zero_gradient) {
        if (m_grids.sigma_volume) {
            if (obj.sampling.reconstruction == Reconstruction::trilinear && TrilinearF32::applies(*m_grids.sigma_volume))
                m_sigma_trilinear.emplace(*m_grids.sigma_volume);
            else
                m_sigma_sampler.emplace(*m_grids.sigma_volume, obj.sampling, m_grids.sigma_sampling_data.get());
        }
        // A constant albedo needs no lookup.
        if (m_albedo && m_albedo->points().size() == 1) m_constant_albedo = glm::clamp(m_albedo->points()[0].y, Vec3f(0.f), Vec3f(1.f));
    }

    // Set up by the integrator when the classifiers read [[field]]s (multifield, seed 004).
    void set_fields(const RenderScene& scene) {
        if (m_obj.opacity_field >= 0) {
            const SceneField& f = scene.fields.at(size_t(m_obj.opacity_field));
            m_opacity_probe.emplace(f, m_obj.volume.geometry());
            m_gradient_normalisation = f.gradient_normalisation;
            m_zero_gradient = f.zero_gradient;
        }
        if (m_obj.material_field >= 0) m_material_probe.emplace(scene.fields.at(size_t(m_obj.material_field)), m_obj.volume.geometry());
    }

    const VolumeObject& object() const { return m_obj; }
    const MajorantGrid& majorants() const { return m_grids.majorants; }
    // The pre-classified sigma_t grid when it is reconstructed trilinearly (analytic tracking
    // applies), else null.
    const TrilinearF32* sigma_trilinear() const { return m_sigma_trilinear ? &*m_sigma_trilinear : nullptr; }
    IndexRay index_ray(const Ray& ray) const { return to_index_ray(m_obj, m_frame, ray); }

    // sigma_t (per mm) at index point p.
    [[gnu::always_inline]] float sigma_t(const Vec3f& p) const {
        if (m_sigma_trilinear) return (*m_sigma_trilinear)(p);
        if (m_sigma_sampler) return std::max(0.f, m_sigma_sampler->value(p));
        const float f = opacity_value(p);
        if (!m_needs_gradient) return m_classifier.sigma_t(f);
        return m_classifier.sigma_t(f, glm::length(opacity_gradient(p)) * m_gradient_normalisation);
    }

    // Single-scattering albedo at p: the physical curve, or the material colour, in [0, 1].
    Vec3f albedo(const Vec3f& p) const {
        if (m_constant_albedo) return *m_constant_albedo;
        const float f = material_value(p);
        const Vec3f a = m_albedo ? (*m_albedo)(f) : m_material(f).color;
        return glm::clamp(a, Vec3f(0.f), Vec3f(1.f));
    }
    // Four-wavelength paths: the material colour at the fourth wavelength (the first three are
    // the material's own). A physical albedo curve is RGB, which spectral paths refuse
    // (build_scene.cpp); so is it here.
    void set_fourth_lane(const LinearMaterial& fourth) {
        if (m_albedo) throw Error("a spectral path cannot read an RGB [volume.medium] albedo");
        m_fourth = fourth;
    }
    // The albedo in the lanes a path carries: three (as albedo()) or four.
    template <class C>
    C albedo_lanes(const Vec3f& p) const {
        if constexpr (C::length() == 3) {
            return albedo(p);
        } else {
            const float f = material_value(p);
            return glm::clamp(Vec4f(m_material(f).color, m_fourth->operator()(f).color.x), Vec4f(0.f), Vec4f(1.f));
        }
    }
    // The material at p (its specular coefficient shapes the surface-like lobe).
    Material material(const Vec3f& p) const { return m_material(material_value(p)); }

    // grad f in world units (value per mm) of the field the opacity reads, and its magnitude
    // normalised as the classifiers see it (in [0, 1]).
    Vec3f gradient_world(const Vec3f& p) const { return opacity_gradient(p); }
    float normalised(const Vec3f& gradient) const { return glm::length(gradient) * m_gradient_normalisation; }
    float zero_gradient() const { return m_zero_gradient; }

private:
    float opacity_value(const Vec3f& p) const { return m_opacity_probe ? m_opacity_probe->value(p) : m_sampler.value(p); }
    Vec3f opacity_gradient(const Vec3f& p) const {
        return m_opacity_probe ? m_opacity_probe->gradient(p) : m_frame.gradient_to_world * m_sampler.gradient(p);
    }
    float material_value(const Vec3f& p) const { return m_material_probe ? m_material_probe->value(p) : m_sampler.value(p); }

    const VolumeObject& m_obj;
    const MediumGrids& m_grids;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    std::optional<TrilinearF32> m_sigma_trilinear;  // classification = "pre", trilinear
    std::optional<Sampler<float>> m_sigma_sampler;  // classification = "pre", the other filters
    std::optional<Vec3f> m_constant_albedo;
    LinearMaterial m_material;
    std::optional<LinearMaterial> m_fourth;  // four-wavelength paths: the fourth lane's colours
    std::optional<PiecewiseLinear<Vec3f>> m_albedo;
    const MediumClassifier& m_classifier;
    bool m_needs_gradient;
    float m_gradient_normalisation;
    float m_zero_gradient;
    std::optional<FieldProbe> m_opacity_probe, m_material_probe;
};

}  // namespace voxray
