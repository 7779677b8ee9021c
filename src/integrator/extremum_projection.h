// Maximum / minimum intensity projection (seed 003 §4.8): the ray shows only its largest
// (smallest) sample. A macrocell whose max is <= the current maximum (min >= the current
// minimum) cannot change the result and is skipped, and the ray stops once the extremum
// equals the volume's own. NaN samples never compare greater or smaller, so they are ignored;
// a ray with no finite sample shows the background. Depth AOV: distance of the extremum sample.
#pragma once

#include "projection.h"
#include "ray_march.h"
#include "voxray/volume/sampler.h"

namespace voxray {

template <class T, bool kMax>
class ExtremumIntegrator final : public Integrator {
public:
    ExtremumIntegrator(const VolumeObject& obj, const RenderDesc& render, ProjectionColours colours)
        : m_obj(obj), m_render(render), m_colours(std::move(colours)), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_window(projection_window(render, obj)),
          m_bound(float(kMax ? obj.volume.max_value() : obj.volume.min_value())) {}

    const char* name() const override { return kMax ? "mip" : "minip"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return {};
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        float best = kMax ? -kInfinity : kInfinity;
        float best_t = kInfinity;
        uint64_t samples = 0;
        auto visit = [&](size_t cell, float, float) {
            return kMax ? m_obj.macrocells.max(cell) > best : m_obj.macrocells.min(cell) < best;
        };
        auto sample = [&](float t, const Vec3f& p) {
            const float f = m_sampler.value(p);
            ++samples;
            if (kMax ? f > best : f < best) { best = f; best_t = t; }
            return kMax ? best < m_bound : best > m_bound;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        counters.volume_samples += samples;
        if (best_t == kInfinity) return {};
        PixelSample out = projection_pixel(m_render, m_obj, m_colours, m_window, best);
        out.depth = best_t;
        return out;
    }

private:
    const VolumeObject& m_obj;
    const RenderDesc& m_render;
    ProjectionColours m_colours;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    ValueWindow m_window;
    float m_bound;
};

template <bool kMax>
std::unique_ptr<Integrator> make_extremum_integrator(const RenderScene& scene, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<ExtremumIntegrator<decltype(tag), kMax>>(obj, scene.desc.render, projection_colours(palette));
    });
}

}  // namespace voxray
