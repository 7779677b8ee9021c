// Sum projection (seed 003 §4.9), the X-ray look: S = integral of f ds along the ray through
// the volume, in value x world mm, by the trapezoid rule over the sample grid plus the two
// partial segments from the entry point and to the exit point -- exact wherever f is linear
// along the ray. normalisation: "none" shows S, "length" S / (t1 - t0) (the mean along the
// path), "max" S / the grid diagonal (same scale for every ray). Segments with a NaN end add
// nothing. Every cell is sampled: zero is not "empty" to a sum over a grid whose ends matter.
#include "modes.h"
#include "projection.h"
#include "ray_march.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class SumIntegrator final : public Integrator {
public:
    SumIntegrator(const VolumeObject& obj, const RenderDesc& render, ProjectionColours colours)
        : m_obj(obj), m_render(render), m_colours(std::move(colours)), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_longest(longest_path(obj)),
          m_window(projection_window(render, obj, render.normalisation == SumNormalisation::none ? m_longest : 1.f)) {}

    const char* name() const override { return "sum"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return {};
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        double integral = 0.0;
        float t_prev = r.iv.t0, f_prev = m_sampler.value(r.at(r.iv.t0));
        uint64_t samples = 2;
        auto segment = [&](float t, float f) {
            if (std::isfinite(f) && std::isfinite(f_prev)) integral += 0.5 * (double(f) + f_prev) * double(t - t_prev);
            t_prev = t;
            f_prev = f;
        };
        auto visit = [](size_t, float, float) { return true; };
        auto sample = [&](float t, const Vec3f& p) {
            ++samples;
            segment(t, m_sampler.value(p));
            return true;
        };
        march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        segment(r.iv.t1, m_sampler.value(r.at(r.iv.t1)));
        counters.volume_samples += samples;
        const double length = double(r.iv.t1 - r.iv.t0);
        double s = integral;
        if (m_render.normalisation == SumNormalisation::length) s = length > 0.0 ? integral / length : 0.0;
        else if (m_render.normalisation == SumNormalisation::max) s = integral / m_longest;
        PixelSample out = projection_pixel(m_render, m_obj, m_colours, m_window, float(s));
        out.depth = r.iv.t0;
        return out;
    }

private:
    const VolumeObject& m_obj;
    const RenderDesc& m_render;
    ProjectionColours m_colours;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    float m_longest;
    ValueWindow m_window;
};

}  // namespace

std::unique_ptr<Integrator> make_sum_integrator(const RenderScene& scene, const Camera&, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<SumIntegrator<decltype(tag)>>(obj, scene.desc.render, projection_colours(palette));
    });
}

}  // namespace voxray
