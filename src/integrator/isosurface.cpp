// First-hit isosurface ray casting with root refinement (seed 002 §2 after Hadwiger et al.,
// "Real-time ray-casting and advanced shading of discrete isosurfaces", 2005). The ray
// samples g = f - iso on the step grid and stops at the first sign change of g (either way,
// so a camera inside the material sees the surface from inside; g >= 0 counts as inside, NaN
// samples are ignored). The crossing in [ta, tb] is then refined:
//   none       the second sample, tb (the unrefined first hit, error up to one step);
//   bisection  refine_steps halvings of the bracket, then its midpoint;
//   secant     refine_steps regula-falsi steps (secant keeping the bracket), then one more
//              linear interpolation without an evaluation (refine_steps = 0: plain
//              interpolation between the two samples).
// The hit is shaded by Blinn-Phong from the gradient there, with the material at iso, and
// depth-cued; the depth AOV is the refined distance. A feature thinner than the step can lie
// between two samples of equal sign and is missed (pinned in ray_mode_failure_test.cpp).
#include <optional>

#include "modes.h"
#include "field_probe.h"
#include "ray_march.h"
#include "voxray/integrator/depth_cue.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class IsosurfaceIntegrator final : public Integrator {
public:
    IsosurfaceIntegrator(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette,
                         const Vec3f& camera_forward)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_lights(resolve_lights(palette.lights, camera_forward)), m_cue(scene.desc.render.depth_cue),
          m_background(palette.background), m_white(palette.white), m_refinement(scene.desc.render.refinement),
          m_steps(scene.desc.render.refine_steps) {
        const RenderDesc& r = scene.desc.render;
        m_iso = r.iso_set ? r.iso : float(0.5 * (obj.volume.min_value() + obj.volume.max_value()));
        m_materials = palette.volume_materials.at(size_t(&obj - scene.volumes.data()));
        m_material = m_materials(m_iso);
        // Multifield: the surface is found on the volume's values and coloured by another field's.
        if (obj.material_field >= 0) m_material_probe.emplace(scene.fields.at(size_t(obj.material_field)), obj.volume.geometry());
    }

    const char* name() const override { return "isosurface"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return out;
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        uint64_t samples = 0;
        bool have_prev = false, gap = false, found = false;
        float t_prev = 0.f, g_prev = 0.f, ta = 0.f, ga = 0.f, tb = 0.f, gb = 0.f;
        auto g_at = [&](float t) { ++samples; return m_sampler.value(r.at(t)) - m_iso; };

        // A cell all on one side of iso is skipped unless it lies on the other side from the
        // last sample (then the crossing is between them). After a skip the bracket restarts
        // at the cell's entry point, which shares the skipped cells' side.
        auto visit = [&](size_t cell, float t_enter, float) {
            const float lo = m_obj.macrocells.min(cell), hi = m_obj.macrocells.max(cell);
            bool v;
            if (!(lo <= hi)) v = false;
            else if (lo < m_iso && hi >= m_iso) v = true;
            else v = have_prev && (g_prev >= 0.f) != (lo >= m_iso);
            if (!v) gap = true;
            else if (gap && have_prev) {
                const float g = g_at(t_enter);
                if (std::isfinite(g)) { t_prev = t_enter; g_prev = g; }
                gap = false;
            }
            return v;
        };
        auto sample = [&](float t, const Vec3f& p) {
            const float g = m_sampler.value(p) - m_iso;
            ++samples;
            if (!std::isfinite(g)) return true;
            if (have_prev && (g_prev >= 0.f) != (g >= 0.f)) {
                ta = t_prev; ga = g_prev; tb = t; gb = g;
                found = true;
                return false;
            }
            have_prev = true; gap = false;
            t_prev = t; g_prev = g;
            return true;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        if (found) {
            const float t = refine(ta, ga, tb, gb, g_at);
            const Vec3f p = r.at(t);
            const Vec3f gradient = m_frame.gradient_to_world * m_sampler.gradient(p);
            ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
            ctx.white = m_white;
            const Material m = m_material_probe ? m_materials(m_material_probe->value(p)) : m_material;
            Vec3f c = shade_blinn_phong(m, gradient, m_obj.zero_gradient, ray.at(t), ctx);
            if (m_cue.mode != DepthCueMode::none) c = apply_depth_cue(m_cue, m_background, c, t);
            out.rgba = Vec4f(c, 1.f);
            out.depth = t;
            const float gl = glm::length(gradient);
            out.normal = gl > m_obj.zero_gradient ? -gradient / gl : Vec3f(0.f);
            out.object_id = m_obj.object_id;
            ++counters.shaded_samples;
        }
        counters.volume_samples += samples;
        return out;
    }

private:
    template <class G>
    float refine(float ta, float ga, float tb, float gb, G&& g_at) const {
        auto keep = [&](float tm, float gm) {
            if ((gm >= 0.f) == (ga >= 0.f)) { ta = tm; ga = gm; } else { tb = tm; gb = gm; }
        };
        auto interpolate = [&] { return ga == gb ? tb : ta + (tb - ta) * ga / (ga - gb); };
        switch (m_refinement) {
            case Refinement::none: return tb;
            case Refinement::bisection:
                for (int i = 0; i < m_steps; ++i) { const float tm = 0.5f * (ta + tb); keep(tm, g_at(tm)); }
                return 0.5f * (ta + tb);
            case Refinement::secant:
                for (int i = 0; i < m_steps; ++i) {
                    const float tm = interpolate();
                    if (!(tm > ta && tm < tb)) break;  // converged to float precision
                    keep(tm, g_at(tm));
                }
                return interpolate();
        }
        return tb;
    }

    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    ResolvedLights m_lights;
    DepthCueDesc m_cue;
    Vec3f m_background;
    Vec3f m_white;
    Refinement m_refinement;
    int m_steps;
    float m_iso = 0.f;
    LinearMaterial m_materials;
    Material m_material;  // at iso, when the colour comes from the volume itself
    std::optional<FieldProbe> m_material_probe;
};

}  // namespace

std::unique_ptr<Integrator> make_isosurface_integrator(const RenderScene& scene, const Camera& camera,
                                                       const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<IsosurfaceIntegrator<decltype(tag)>>(obj, scene, palette, camera.forward());
    });
}

}  // namespace voxray
