// Direct volume rendering by ray casting (seed 003 §4.5): front-to-back compositing of
// classified, shaded samples at a fixed step, with opacity correction, early ray termination
// and empty-space skipping over the macrocell grid.
#include "dvr.h"

#include <cmath>

#include "voxray/integrator/opacity_correction.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class DvrIntegrator final : public Integrator {
public:
    DvrIntegrator(const VolumeObject& obj, const std::vector<Light>& lights, const Vec3f& camera_forward, float aov_threshold)
        : m_obj(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()), m_aov_threshold(aov_threshold),
          m_classifier_needs_gradient(obj.opacity.needs_gradient()) {
        const GridGeometry& g = obj.volume.geometry();
        const Mat3d a = g.world_from_index_linear();
        m_index_from_world = glm::mat3(glm::inverse(a));
        m_world_origin = Vec3f(g.origin);
        // grad_world = A^-T grad_index (the gradient is a covector).
        m_gradient_to_world = glm::mat3(glm::transpose(glm::inverse(a)));
        m_dt = float(obj.step_voxels * g.min_spacing());
        m_box = Bounds3f{Vec3f(0.f), Vec3f(g.dims - 1)};
        for (const Light& l : lights) {
            if (l.type == LightType::ambient) { m_ambient += l.radiance(); continue; }
            Light resolved = l;
            if (l.headlight) { resolved.type = LightType::directional; resolved.direction = camera_forward; }
            m_lights.push_back(resolved);
        }
    }

    const char* name() const override { return "dvr"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        // The ray in continuous index space; t stays in world millimetres because the world
        // direction is unit length.
        const Vec3f o = m_index_from_world * (ray.origin - m_world_origin);
        const Vec3f d = m_index_from_world * ray.dir;
        Interval iv = intersect(m_box, Ray{o, d}, 0.f, kInfinity);
        for (const ClipPlane& plane : m_obj.clip_planes) clip(iv, ray, plane);
        if (iv.empty()) return out;

        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        // Counted in registers, stored once per ray.
        uint64_t samples = 0, shaded = 0, skipped = 0;
        ShadingContext ctx{-ray.dir, m_lights.data(), int(m_lights.size()), m_ambient};
        Vec3f color(0.f);
        float alpha = 0.f;
        bool aov_set = false;

        // Amanatides-Woo walk over macrocells; samples sit on the global grid t_k = (k + jitter) dt
        // so that skipping a cell never shifts the samples of the next one.
        const float C = float(MacrocellGrid::kCellSize);
        const Vec3i cells = m_obj.macrocells.cells();
        const Vec3f p0 = o + iv.t0 * d;
        Vec3i cell, step;
        Vec3f t_max, t_delta;
        for (int a = 0; a < 3; ++a) {
            cell[a] = std::clamp(int(std::floor(p0[a] / C)), 0, cells[a] - 1);
            if (d[a] > 0.f) {
                step[a] = 1; t_max[a] = (float(cell[a] + 1) * C - o[a]) / d[a]; t_delta[a] = C / d[a];
            } else if (d[a] < 0.f) {
                step[a] = -1; t_max[a] = (float(cell[a]) * C - o[a]) / d[a]; t_delta[a] = -C / d[a];
            } else {
                step[a] = 0; t_max[a] = kInfinity; t_delta[a] = kInfinity;
            }
        }
        long long k_next = (long long)std::ceil(iv.t0 / m_dt - jitter);
        float t_enter = iv.t0;
        while (t_enter <= iv.t1) {
            const int axis = t_max.x < t_max.y ? (t_max.x < t_max.z ? 0 : 2) : (t_max.y < t_max.z ? 1 : 2);
            const float t_exit = std::min(t_max[axis], iv.t1);
            const bool last = t_max[axis] >= iv.t1;
            if (m_obj.occupied[m_obj.macrocells.cell_index(cell.x, cell.y, cell.z)]) {
                long long k = std::max(k_next, (long long)std::ceil(t_enter / m_dt - jitter));
                for (;; ++k) {
                    const float t = (float(k) + jitter) * m_dt;
                    if (t > t_exit || (!last && t == t_exit)) break;
                    k_next = k + 1;
                    const Vec3f p = o + t * d;
                    const float f = m_sampler.value(p);
                    ++samples;
                    // Gradient-dependent classifiers need |grad f| first; the others get it
                    // only when the sample turns out visible.
                    Vec3f gradient(0.f);
                    bool have_gradient = false;
                    float a;
                    if (m_classifier_needs_gradient) {
                        gradient = m_gradient_to_world * m_sampler.gradient(p);
                        have_gradient = true;
                        a = m_obj.opacity(f, glm::length(gradient) * m_obj.gradient_normalisation);
                    } else {
                        a = m_obj.opacity(f, 0.f);
                    }
                    if (a <= 0.f) continue;
                    a = correct_opacity(a, m_obj.step_voxels);
                    const Material m = m_obj.material(f);
                    Vec3f c = m.color;
                    const bool need_gradient = m_obj.shading || (!aov_set && alpha + (1.f - alpha) * a >= m_aov_threshold);
                    if (need_gradient && !have_gradient) gradient = m_gradient_to_world * m_sampler.gradient(p);
                    if (m_obj.shading) {
                        ++shaded;
                        c = shade_blinn_phong(m, gradient, m_obj.zero_gradient, ray.at(t), ctx);
                    }
                    color += (1.f - alpha) * a * c;
                    alpha += (1.f - alpha) * a;
                    if (!aov_set && alpha >= m_aov_threshold) {
                        aov_set = true;
                        out.depth = t;
                        const float g = glm::length(gradient);
                        out.normal = g > m_obj.zero_gradient ? -gradient / g : Vec3f(0.f);
                        out.object_id = m_obj.object_id;
                    }
                    if (alpha >= m_obj.termination) goto done;
                }
            } else {
                ++skipped;
            }
            if (last) break;
            cell[axis] += step[axis];
            if (cell[axis] < 0 || cell[axis] >= cells[axis]) break;
            t_enter = t_exit;
            t_max[axis] += t_delta[axis];
        }
    done:
        counters.volume_samples += samples;
        counters.shaded_samples += shaded;
        counters.skipped_cells += skipped;
        out.rgba = Vec4f(color, alpha);
        return out;
    }

private:
    // Keeps the part of iv on the plane's kept side (normal . (x - point) <= 0).
    static void clip(Interval& iv, const Ray& ray, const ClipPlane& plane) {
        const float dist = glm::dot(plane.normal, ray.origin - plane.point);
        const float denom = glm::dot(plane.normal, ray.dir);
        if (denom == 0.f) {
            if (dist > 0.f) iv = Interval{};
            return;
        }
        const float t = -dist / denom;
        if (denom > 0.f) iv.t1 = std::min(iv.t1, t);  // heading into the cut-away side
        else iv.t0 = std::max(iv.t0, t);
    }

    const VolumeObject& m_obj;
    Sampler<T> m_sampler;
    float m_aov_threshold;
    bool m_classifier_needs_gradient;
    glm::mat3 m_index_from_world, m_gradient_to_world;
    Vec3f m_world_origin;
    float m_dt;
    Bounds3f m_box;
    std::vector<Light> m_lights;
    Vec3f m_ambient{0.f};
};

}  // namespace

std::unique_ptr<Integrator> make_dvr_integrator(const RenderScene& scene, const Camera& camera) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        using T = decltype(tag);
        return std::make_unique<DvrIntegrator<T>>(obj, scene.lights, camera.forward(), scene.desc.render.aov_threshold);
    });
}

}  // namespace voxray
