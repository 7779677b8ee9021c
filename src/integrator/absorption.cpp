// Coloured absorption (Beer-Lambert), the volume held against a light: every channel of the
// background is attenuated by exp(-integral of sigma ds) along the ray, with
//     sigma_c(x) = a(f) * (-ln tau_c(f)) / L,
// a the opacity classification (how much of the material is there, 0..1), tau the material's
// colour read as the transmittance of a layer `absorption_length` (L, mm) thick -- the colour
// that layer shows against white -- and f the reconstructed value. The integral is the
// trapezoid rule over the sample grid plus the partial segments at entry and exit, exact for a
// homogeneous slab; a material edge between two samples costs at most half a step of its sigma.
// Per channel is per wavelength in the spectral mode, which is where RGB and spectral rendering
// really differ: the RGB of a filter's power is not the power of its RGB (docs/colour.md).
// Cells with no opacity are skipped (they absorb nothing).
#include <cmath>
#include <optional>

#include "modes.h"
#include "field_probe.h"
#include "ray_march.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class AbsorptionIntegrator final : public Integrator {
public:
    AbsorptionIntegrator(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_material(palette.volume_materials.at(size_t(&obj - scene.volumes.data()))),
          m_background(palette.background), m_inv_length(1.f / scene.desc.render.absorption_length),
          m_needs_gradient(obj.opacity.needs_gradient()), m_gradient_normalisation(obj.gradient_normalisation) {
        // Multifield: how much material from one field, its colour from another.
        if (obj.opacity_field >= 0) {
            m_opacity_probe.emplace(scene.fields.at(size_t(obj.opacity_field)), obj.volume.geometry());
            m_gradient_normalisation = m_opacity_probe->field().gradient_normalisation;
        }
        if (obj.material_field >= 0) m_material_probe.emplace(scene.fields.at(size_t(obj.material_field)), obj.volume.geometry());
    }

    const char* name() const override { return "absorption"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        out.rgba = Vec4f(m_background, 1.f);
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return out;
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        uint64_t samples = 0;
        Vec3d depth(0.0);  // optical depth per channel
        float t_prev = r.iv.t0;
        Vec3f s_prev = sigma(r.at(r.iv.t0), samples);
        auto segment = [&](float t, const Vec3f& s) {
            depth += 0.5 * (Vec3d(s) + Vec3d(s_prev)) * double(t - t_prev);
            if (out.object_id == 0 && (s.r > 0.f || s.g > 0.f || s.b > 0.f)) {
                out.object_id = m_obj.object_id;
                out.depth = t;
            }
            t_prev = t;
            s_prev = s;
        };
        // A skipped cell has sigma = 0 throughout (its opacity bound is 0): the segment is closed
        // at its entry and reopened at its exit with zero.
        auto visit = [&](size_t cell, float t_enter, float t_exit) {
            if (m_obj.occupied[cell] != 0) return true;
            if (t_enter > t_prev) segment(t_enter, Vec3f(0.f));
            t_prev = std::max(t_prev, t_exit);
            s_prev = Vec3f(0.f);
            return false;
        };
        auto sample = [&](float t, const Vec3f& p) {
            segment(t, sigma(p, samples));
            return true;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        if (r.iv.t1 > t_prev) segment(r.iv.t1, sigma(r.at(r.iv.t1), samples));
        counters.volume_samples += samples;
        const Vec3f transmitted(float(std::exp(-depth.r)), float(std::exp(-depth.g)), float(std::exp(-depth.b)));
        out.rgba = Vec4f(m_background * transmitted, 1.f);
        return out;
    }

private:
    // Extinction per mm at index-space point p; NaN values absorb nothing.
    Vec3f sigma(const Vec3f& p, uint64_t& samples) const {
        ++samples;
        const float f = m_opacity_probe ? m_opacity_probe->value(p) : m_sampler.value(p);
        if (!std::isfinite(f)) return Vec3f(0.f);
        const Vec3f grad = !m_needs_gradient ? Vec3f(0.f)
                           : m_opacity_probe ? m_opacity_probe->gradient(p)
                                             : m_frame.gradient_to_world * m_sampler.gradient(p);
        const float a = m_obj.opacity(f, glm::length(grad) * m_gradient_normalisation);
        if (!(a > 0.f)) return Vec3f(0.f);
        const float fm = m_material_probe ? m_material_probe->value(p) : m_opacity_probe ? m_sampler.value(p) : f;
        const Vec3f tau = glm::clamp(m_material(fm).color, Vec3f(1e-30f), Vec3f(1.f));
        return -a * m_inv_length * Vec3f(std::log(tau.r), std::log(tau.g), std::log(tau.b));
    }

    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    LinearMaterial m_material;
    Vec3f m_background;
    float m_inv_length;
    bool m_needs_gradient;
    float m_gradient_normalisation;
    std::optional<FieldProbe> m_opacity_probe, m_material_probe;
};

}  // namespace

std::unique_ptr<Integrator> make_absorption_integrator(const RenderScene& scene, const Camera&, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<AbsorptionIntegrator<decltype(tag)>>(obj, scene, palette);
    });
}

}  // namespace voxray
