// Two-level volume rendering (Hauser et al., seed 001 §III), in image order: the ray samples
// the volume on the global step grid of ray_march.h and looks up each sample's object (nearest
// voxel of VolumeObject::objects); the ray is cut into segments where the object -- or, under a
// per-object clipping plane, its clipped part -- changes. Local level: each segment is reduced
// to one representative (premultiplied colour, alpha) by its object's mode:
//   dvr         front-to-back compositing with the object's transfer function and material;
//   mip         g = window(max f) over the segment;
//   xray        g = window(S), S = sum of f dt over the segment's samples (each sample stands
//               for one step: exact for a constant slab of whole steps);
//   isosurface  the first sample with f >= iso (refined linearly between it and the previous
//               sample of the segment), Blinn-Phong shaded in the object's colour, alpha 1;
//   contour     g = max over the segment of |grad f|n (1 - |v . n|)^sharpness (silhouettes:
//               the normal n perpendicular to the view v), |grad f|n the normalised magnitude;
// mip, xray and contour show g times the object's colour with alpha g. Modulation multiplies
// each dvr sample's (step-corrected) alpha, the xray integrand, and the mip/contour/isosurface
// representative by m at its sample. Global level: each representative, times the object's
// opacity, is composited front to back ("dvr"), or the one with the largest alpha is shown
// ("mip": MIP of MIP). Samples in no object are empty; macrocells where no sample can contribute
// (build_scene: no object voxel, or only DVR objects transparent over the cell's values) are
// skipped; the global composite stops once its opacity, with the open segment's, reaches the
// volume's termination opacity.
#include <cmath>

#include "modes.h"
#include "ray_march.h"
#include "voxray/integrator/opacity_correction.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

struct Representative {
    Vec3f color{0.f};  // premultiplied
    float alpha = 0.f;
    float depth = kInfinity;
};

// One segment's running reduction.
struct Segment {
    int key = -1;  // 2 * object + (clipped part ? 1 : 0); -1: none open
    size_t object = 0;
    LocalMode mode = LocalMode::dvr;
    Vec3f color{0.f};
    float alpha = 0.f;
    float value = -kInfinity;  // mip, contour: the maximum; xray: the integral
    float modulation = 1.f;    // mip, contour: m at the maximum
    float t_first = kInfinity, t_best = kInfinity;
    bool have_prev = false, hit = false;
    float t_prev = 0.f, g_prev = 0.f;
};

template <class T>
class TwoLevelIntegrator final : public Integrator {
public:
    TwoLevelIntegrator(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette, const Vec3f& camera_forward)
        : m_obj(obj), m_set(*obj.objects), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_global(scene.desc.render.two_level_global), m_lights(resolve_lights(palette.lights, camera_forward)),
          m_white(palette.white), m_step_ratio(obj.opacity_step_ratio()) {
        const size_t v = size_t(&obj - scene.volumes.data());
        m_materials = palette.object_materials.at(v);
        m_colors = palette.object_colors.at(v);
    }

    const char* name() const override { return "two_level"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return out;
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
        ctx.white = m_white;
        uint64_t samples = 0;
        Vec3f color(0.f);
        float alpha = 0.f;
        Segment seg;

        auto close = [&] {
            if (seg.key < 0) return;
            const Representative rep = finish(seg);
            const float w = m_set.objects[seg.object].opacity;
            seg = Segment{};
            if (!(rep.alpha > 0.f) || w <= 0.f) return;
            if (out.depth == kInfinity) { out.depth = rep.depth; out.object_id = m_obj.object_id; }
            if (m_global == TwoLevelGlobal::dvr) {
                color += (1.f - alpha) * w * rep.color;
                alpha += (1.f - alpha) * w * rep.alpha;
            } else if (w * rep.alpha > alpha) {
                color = w * rep.color;
                alpha = w * rep.alpha;
                out.depth = rep.depth;
            }
        };
        // A skipped cell contributes nothing; it ends the segment unless all of it is the
        // segment's own object (a transparent stretch inside a DVR object).
        auto visit = [&](size_t cell, float, float) {
            if (m_obj.occupied[cell]) return true;
            if (seg.key < 0 || m_set.cell_object[cell] != seg.object + 1 || (seg.key & 1)) close();
            return false;
        };
        auto sample = [&](float t, const Vec3f& p) {
            const uint16_t id = m_set.id_at(p);
            if (id == 0) { close(); return true; }
            const size_t o = id - 1u;
            const ObjectDesc& od = m_set.objects[o];
            const Vec3f world = ray.at(t);
            bool cut = false;
            LocalMode mode = od.mode;
            for (const ObjectClip& c : od.clips)
                if (glm::dot(c.normal, world - c.point) > 0.f) {
                    cut = true;
                    if (!c.mode) { close(); return true; }  // cut away and not drawn
                    mode = *c.mode;
                    break;
                }
            const int key = int(2 * o) + (cut ? 1 : 0);
            if (key != seg.key) {
                close();
                seg.key = key;
                seg.object = o;
                seg.mode = mode;
                seg.t_first = t;
            }
            ++samples;
            add(seg, t, p, ray, ctx, counters);
            // Early ray termination counts the open segment's opacity too (dvr, isosurface).
            if (m_global != TwoLevelGlobal::dvr) return true;
            const float open = seg.mode == LocalMode::dvr || seg.mode == LocalMode::isosurface ? od.opacity * seg.alpha : 0.f;
            return alpha + (1.f - alpha) * open < m_obj.termination;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        close();
        counters.volume_samples += samples;
        out.rgba = Vec4f(color, alpha);
        return out;
    }

private:
    float modulation(const ObjectDesc& od, size_t o, float f, const Vec3f& p, const Vec3f& gradient) const {
        switch (od.modulate.by) {
            case ModulateBy::none: return 1.f;
            case ModulateBy::value: return od.modulate(f);
            case ModulateBy::gradient: return od.modulate(glm::length(gradient) * m_obj.gradient_normalisation);
            case ModulateBy::distance: return od.modulate(m_set.distance_at(o, p));
        }
        return 1.f;
    }

    bool needs_gradient(const ObjectDesc& od, LocalMode mode) const {
        return od.modulate.by == ModulateBy::gradient || mode == LocalMode::contour ||
               (mode == LocalMode::dvr && (m_obj.shading || (od.classifier ? od.classifier->needs_gradient() : m_obj.opacity.needs_gradient())));
    }

    void add(Segment& s, float t, const Vec3f& p, const Ray& ray, const ShadingContext& ctx, SampleCounters& counters) const {
        const ObjectDesc& od = m_set.objects[s.object];
        if ((s.mode == LocalMode::dvr && s.alpha >= m_obj.termination) || (s.mode == LocalMode::isosurface && s.hit)) return;
        const float f = m_sampler.value(p);
        if (!std::isfinite(f)) return;
        const Vec3f gradient = needs_gradient(od, s.mode) ? m_frame.gradient_to_world * m_sampler.gradient(p) : Vec3f(0.f);
        switch (s.mode) {
            case LocalMode::dvr: {
                const OpacityClassifier& tf = od.classifier ? *od.classifier : m_obj.opacity;
                float a = tf(f, glm::length(gradient) * m_obj.gradient_normalisation);
                if (!(a > 0.f)) return;
                a = correct_opacity(a, m_step_ratio) * modulation(od, s.object, f, p, gradient);
                const Material m = m_materials[s.object](f);
                Vec3f c;
                if (m_obj.shading) {
                    ++counters.shaded_samples;
                    c = shade_blinn_phong(m, gradient, m_obj.zero_gradient, ray.at(t), ctx);
                } else {
                    c = m.color * m_white;
                }
                s.color += (1.f - s.alpha) * a * c;
                s.alpha += (1.f - s.alpha) * a;
                if (s.t_best == kInfinity) s.t_best = t;
                return;
            }
            case LocalMode::mip:
            case LocalMode::contour: {
                float v = f;
                if (s.mode == LocalMode::contour) {
                    const float g = glm::length(gradient);
                    const float facing = g > m_obj.zero_gradient ? std::abs(glm::dot(ray.dir, gradient / g)) : 1.f;
                    v = std::min(g * m_obj.gradient_normalisation, 1.f) * std::pow(1.f - facing, od.sharpness);
                }
                if (v > s.value) {
                    s.value = v;
                    s.t_best = t;
                    s.modulation = modulation(od, s.object, f, p, gradient);
                }
                return;
            }
            case LocalMode::xray:
                if (s.value == -kInfinity) s.value = 0.f;
                s.value += f * m_frame.dt * modulation(od, s.object, f, p, gradient);
                return;
            case LocalMode::isosurface: {
                const float g = f - m_set.isos[s.object];
                if (g >= 0.f) {
                    s.hit = true;
                    s.t_best = s.have_prev ? s.t_prev + (t - s.t_prev) * s.g_prev / (s.g_prev - g) : t;
                    const Vec3f q = s.have_prev ? index_point(ray, s.t_best) : p;
                    const Vec3f gq = m_frame.gradient_to_world * m_sampler.gradient(q);
                    Material m = m_materials[s.object](m_set.isos[s.object]);
                    m.color = m_colors[s.object];
                    ++counters.shaded_samples;
                    s.color = shade_blinn_phong(m, gq, m_obj.zero_gradient, ray.at(s.t_best), ctx) *
                              modulation(od, s.object, m_sampler.value(q), q, gq);
                    s.alpha = 1.f;
                }
                s.have_prev = true;
                s.t_prev = t;
                s.g_prev = g;
                return;
            }
        }
    }

    Vec3f index_point(const Ray& ray, float t) const {
        return m_frame.index_from_world * (ray.at(t) - m_frame.world_origin);
    }

    Representative finish(const Segment& s) const {
        Representative rep;
        rep.depth = s.t_best;
        if (s.mode == LocalMode::dvr || s.mode == LocalMode::isosurface) {
            rep.color = s.color;
            rep.alpha = s.alpha;
            return rep;
        }
        if (s.value == -kInfinity) return rep;
        float g = s.value;
        if (s.mode != LocalMode::contour) {
            const auto [lo, hi] = m_set.windows[s.object];
            g = std::clamp((g - lo) / (hi - lo), 0.f, 1.f);
        }
        if (s.mode != LocalMode::xray) g *= s.modulation;
        if (s.mode == LocalMode::xray) rep.depth = s.t_first;
        rep.color = g * m_colors[s.object] * m_white;
        rep.alpha = g;
        return rep;
    }

    const VolumeObject& m_obj;
    const ObjectSet& m_set;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    TwoLevelGlobal m_global;
    ResolvedLights m_lights;
    Vec3f m_white;
    float m_step_ratio;  // step / opacity unit distance
    std::vector<LinearMaterial> m_materials;
    std::vector<Vec3f> m_colors;
};

}  // namespace

std::unique_ptr<Integrator> make_two_level_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    if (!obj.objects) throw Error("[render] mode = \"two_level\" needs [[volume.object]] tables in the [[volume]]");
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<TwoLevelIntegrator<decltype(tag)>>(obj, scene, palette, camera.forward());
    });
}

}  // namespace voxray
