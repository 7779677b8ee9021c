// Direct volume rendering by ray casting (seed 003 §4.5): front-to-back compositing of
// classified, shaded samples at a fixed step, with opacity correction, early ray termination,
// empty-space skipping over the macrocell grid (ray_march.h) and optional depth cueing.
#include "dvr.h"

#include <cmath>

#include "ray_march.h"
#include "voxray/integrator/depth_cue.h"
#include "voxray/integrator/opacity_correction.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class DvrIntegrator final : public Integrator {
public:
    DvrIntegrator(const VolumeObject& obj, const RenderScene& scene, const Vec3f& camera_forward)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_aov_threshold(scene.desc.render.aov_threshold), m_classifier_needs_gradient(obj.opacity.needs_gradient()),
          m_lights(resolve_lights(scene.lights, camera_forward)), m_cue(scene.desc.render.depth_cue),
          m_background(scene.desc.film.background) {}

    const char* name() const override { return "dvr"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return out;

        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        // Counted in registers, stored once per ray.
        uint64_t samples = 0, shaded = 0;
        ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
        Vec3f color(0.f);
        float alpha = 0.f;
        bool aov_set = false;
        const bool cue = m_cue.mode != DepthCueMode::none;

        auto visit = [&](size_t cell, float, float) { return m_obj.occupied[cell] != 0; };
        auto sample = [&](float t, const Vec3f& p) {
            const float f = m_sampler.value(p);
            ++samples;
            // Gradient-dependent classifiers need |grad f| first; the others get it only when
            // the sample turns out visible.
            Vec3f gradient(0.f);
            bool have_gradient = false;
            float a;
            if (m_classifier_needs_gradient) {
                gradient = m_frame.gradient_to_world * m_sampler.gradient(p);
                have_gradient = true;
                a = m_obj.opacity(f, glm::length(gradient) * m_obj.gradient_normalisation);
            } else {
                a = m_obj.opacity(f, 0.f);
            }
            if (a <= 0.f) return true;
            a = correct_opacity(a, m_obj.step_voxels);
            const Material m = m_obj.material(f);
            Vec3f c = m.color;
            const bool need_gradient = m_obj.shading || (!aov_set && alpha + (1.f - alpha) * a >= m_aov_threshold);
            if (need_gradient && !have_gradient) gradient = m_frame.gradient_to_world * m_sampler.gradient(p);
            if (m_obj.shading) {
                ++shaded;
                c = shade_blinn_phong(m, gradient, m_obj.zero_gradient, ray.at(t), ctx);
            }
            if (cue) c = apply_depth_cue(m_cue, m_background, c, t);
            color += (1.f - alpha) * a * c;
            alpha += (1.f - alpha) * a;
            if (!aov_set && alpha >= m_aov_threshold) {
                aov_set = true;
                out.depth = t;
                const float g = glm::length(gradient);
                out.normal = g > m_obj.zero_gradient ? -gradient / g : Vec3f(0.f);
                out.object_id = m_obj.object_id;
            }
            return alpha < m_obj.termination;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        counters.volume_samples += samples;
        counters.shaded_samples += shaded;
        out.rgba = Vec4f(color, alpha);
        return out;
    }

private:
    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    float m_aov_threshold;
    bool m_classifier_needs_gradient;
    ResolvedLights m_lights;
    DepthCueDesc m_cue;
    Vec3f m_background;
};

}  // namespace

std::unique_ptr<Integrator> make_dvr_integrator(const RenderScene& scene, const Camera& camera) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        using T = decltype(tag);
        return std::make_unique<DvrIntegrator<T>>(obj, scene, camera.forward());
    });
}

}  // namespace voxray
