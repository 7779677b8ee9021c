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
        return trace_from(ray, m_marcher.index_ray(ray), nullptr, rng, counters);
    }

    // A tile's rays scan only where one scan for the tile finds cells any of them may see
    // (DvrMarcher::tile_spans): the same image, without each ray scanning the empty space before
    // and between them alone.
    void trace_packet(const RayPacket& packet, PixelSample* out, SampleCounters& counters) const override {
        IndexRay r[RayPacket::kSize];
        for (int i = 0; i < packet.count; ++i) r[i] = m_marcher.index_ray(packet.rays[i]);
        TileSpans spans = m_marcher.tile_spans(r, packet.count);
        for (int i = 0; i < packet.count; ++i) out[i] = trace_from(packet.rays[i], r[i], &spans, *packet.rngs[i], counters);
    }

private:
    PixelSample trace_from(const Ray& ray, const IndexRay& r, TileSpans* spans, Rng& rng, SampleCounters& counters) const {
        PixelSample out;
        ++counters.rays;
        if (r.iv.empty()) return out;
        const float jitter = m_marcher.object().jitter ? rng.uniform() : 0.f;
        CompositeState st;
        m_marcher.integrate(ray, r, r.iv, jitter, st, out, counters, NoShadows{}, spans);
        out.rgba = Vec4f(st.color, st.alpha);
        return out;
    }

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
