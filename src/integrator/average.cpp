// Average projection: the mean of the ray's samples on the step grid (seed 003 §4.9's sum
// divided by the sample count rather than integrated). NaN samples are left out of both the
// sum and the count; a ray with no finite sample shows the background. Every cell is sampled
// (each sample counts towards the mean, zero or not).
#include "modes.h"
#include "projection.h"
#include "ray_march.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

template <class T>
class AverageIntegrator final : public Integrator {
public:
    AverageIntegrator(const VolumeObject& obj, const RenderDesc& render, ProjectionColours colours)
        : m_obj(obj), m_render(render), m_colours(std::move(colours)), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_window(projection_window(render, obj)) {}

    const char* name() const override { return "average"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return {};
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        double sum = 0.0;
        uint64_t samples = 0, finite = 0;
        auto visit = [](size_t, float, float) { return true; };
        auto sample = [&](float, const Vec3f& p) {
            const float f = m_sampler.value(p);
            ++samples;
            if (std::isfinite(f)) { sum += f; ++finite; }
            return true;
        };
        march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        counters.volume_samples += samples;
        if (finite == 0) return {};
        PixelSample out = projection_pixel(m_render, m_obj, m_colours, m_window, float(sum / double(finite)));
        out.depth = r.iv.t0;
        return out;
    }

private:
    const VolumeObject& m_obj;
    const RenderDesc& m_render;
    ProjectionColours m_colours;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    ValueWindow m_window;
};

}  // namespace

std::unique_ptr<Integrator> make_average_integrator(const RenderScene& scene, const Camera&, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        return std::make_unique<AverageIntegrator<decltype(tag)>>(obj, scene.desc.render, projection_colours(palette));
    });
}

}  // namespace voxray
