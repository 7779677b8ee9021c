// Direct volume rendering by ray casting (seed 003 §4.5): front-to-back compositing of
// classified, shaded samples at a fixed step, with opacity correction, early ray termination,
// empty-space skipping over the macrocell grid (ray_march.h) and optional depth cueing. The
// loop itself is DvrMarcher (dvr_marcher.h); this integrator runs it over the whole ray.
#include "dvr.h"

#include "dvr_marcher.h"

namespace voxray {

namespace {

template <class T>
class DvrIntegrator final : public Integrator {
public:
    DvrIntegrator(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette, const Vec3f& camera_forward)
        : m_marcher(obj, scene, palette, camera_forward) {}

    const char* name() const override { return "dvr"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        const IndexRay r = m_marcher.index_ray(ray);
        if (r.iv.empty()) return out;
        const float jitter = m_marcher.object().jitter ? rng.uniform() : 0.f;
        CompositeState st;
        m_marcher.integrate(ray, r, r.iv, jitter, st, out, counters, NoShadows{});
        out.rgba = Vec4f(st.color, st.alpha);
        return out;
    }

private:
    DvrMarcher<T> m_marcher;
};

}  // namespace

std::unique_ptr<Integrator> make_dvr_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        using T = decltype(tag);
        return std::make_unique<DvrIntegrator<T>>(obj, scene, palette, camera.forward());
    });
}

}  // namespace voxray
