// The hybrid integrator: volume samples and Embree-traced surfaces along one ray (seed 003
// §4.13). Surface hits cut the ray into segments; the volume is composited over each segment,
// then the surface at its end is shaded and composited with its opacity, front to back, until
// an opaque surface or saturated opacity stops the ray. So a surface inside the volume is seen
// through the volume in front of it, and a translucent surface shows the volume behind it --
// which a depth-buffer merge (VTK's mappers) cannot do.
//
// Shadows: surfaces shadow volume samples and other surfaces; the volume attenuates light on
// its way to surfaces. Scene clips cut camera and shadow rays alike, so what is clipped away
// casts no shadow.
#include "hybrid.h"

#include <array>

#include "dvr_marcher.h"
#include "voxray/shading/surface_material.h"
#include "voxray/surface/surface_colour.h"

namespace voxray {

namespace {

constexpr int kMaxShadowLights = 16;

// A step past a surface just hit, relative to the distance so it holds at any scene scale.
float past(float t) { return t + std::max(1e-4f, 1e-6f * std::abs(t)); }

Vec3f to_light(const Light& light, const Vec3f& p, float& distance) {
    if (light.type == LightType::point) {
        const Vec3f d = light.position - p;
        distance = glm::length(d);
        return distance > 0.f ? d / distance : Vec3f(0.f, 0.f, 1.f);
    }
    distance = kInfinity;
    return -light.direction;
}

// The volume half of the hybrid integrator, with its voxel type erased at this coarse grain
// (one call per segment).
class VolumePart {
public:
    virtual ~VolumePart() = default;
    virtual IndexRay index_ray(const Ray& ray) const = 0;
    virtual bool jitter() const = 0;
    virtual float termination() const = 0;
    virtual const ResolvedLights& lights() const = 0;
    // Composites [seg.t0, seg.t1]; shadows from `surfaces` when it is not null.
    virtual bool integrate(const Ray& ray, const IndexRay& r, Interval seg, float jitter, CompositeState& st,
                           PixelSample& out, SampleCounters& counters, const SurfaceScene* shadows) const = 0;
    virtual float transmittance(const Ray& ray, float tmin, float tmax, SampleCounters& counters) const = 0;
};

// Per-light transmittance from the surfaces at a volume sample.
struct SurfaceShadows {
    const SurfaceScene& surfaces;
    const ResolvedLights& lights;
    mutable std::array<float, kMaxShadowLights> vis{};

    const float* operator()(const Vec3f& p) const {
        const int n = std::min(int(lights.lights.size()), kMaxShadowLights);
        for (int i = 0; i < n; ++i) {
            float distance;
            const Vec3f l = to_light(lights.lights[i], p, distance);
            vis[size_t(i)] = surfaces.transmittance(Ray{p, l}, 0.f, distance);
        }
        return vis.data();
    }

    // The same for n <= 16 points at once (the ray caster's queue of visible samples): per
    // light, one packet of shadow rays (SurfaceScene::transmittances). vis_out[l][m] is light
    // l's transmittance at point m.
    template <int Capacity>
    void batch(const float* px, const float* py, const float* pz, int n, float (*vis_out)[Capacity]) const {
        static_assert(Capacity <= SurfaceScene::kMaxPacket);
        const int lights_n = std::min(int(lights.lights.size()), kMaxShadowLights);
        Ray rays[Capacity];
        float distance[Capacity];
        for (int l = 0; l < lights_n; ++l) {
            for (int m = 0; m < n; ++m) {
                const Vec3f p(px[m], py[m], pz[m]);
                rays[m] = Ray{p, to_light(lights.lights[size_t(l)], p, distance[m])};
            }
            surfaces.transmittances(rays, 0.f, distance, n, vis_out[l]);
        }
    }
};

template <class T>
class DvrVolumePart final : public VolumePart {
public:
    DvrVolumePart(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette, const Vec3f& forward)
        : m_marcher(obj, scene, palette, forward) {}

    IndexRay index_ray(const Ray& ray) const override { return m_marcher.index_ray(ray); }
    bool jitter() const override { return m_marcher.object().jitter; }
    float termination() const override { return m_marcher.termination(); }
    const ResolvedLights& lights() const override { return m_marcher.lights(); }

    bool integrate(const Ray& ray, const IndexRay& r, Interval seg, float jitter, CompositeState& st, PixelSample& out,
                   SampleCounters& counters, const SurfaceScene* shadows) const override {
        if (shadows) return m_marcher.integrate(ray, r, seg, jitter, st, out, counters, SurfaceShadows{*shadows, lights()});
        return m_marcher.integrate(ray, r, seg, jitter, st, out, counters, NoShadows{});
    }

    float transmittance(const Ray& ray, float tmin, float tmax, SampleCounters& counters) const override {
        const IndexRay r = m_marcher.index_ray(ray);
        return m_marcher.transmittance(r, Interval{tmin, tmax}, counters);
    }

private:
    DvrMarcher<T> m_marcher;
};

class HybridIntegrator final : public Integrator {
public:
    HybridIntegrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette)
        : m_scene(scene), m_surfaces(scene.surfaces), m_clips(scene.desc.clips),
          m_shadows(scene.desc.render.shadows && !scene.surfaces.empty()),
          m_aov_threshold(scene.desc.render.aov_threshold), m_lights(resolve_lights(palette.lights, camera.forward())),
          m_materials(palette.surface_materials), m_white(palette.white) {
        for (size_t i = 0; i < m_surfaces.objects().size(); ++i) {
            m_color_by.push_back(m_surfaces.objects()[i].color_by);
            m_color_by.back().to_film = palette.color_by_to_film.at(i);
        }
        if (!scene.volumes.empty()) {
            const VolumeObject& obj = scene.volumes.front();
            m_volume = visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<VolumePart> {
                return std::make_unique<DvrVolumePart<decltype(tag)>>(obj, scene, palette, camera.forward());
            });
            m_termination = m_volume->termination();
        }
        if (m_lights.lights.size() > size_t(kMaxShadowLights))
            throw Error("the hybrid integrator shades with at most 16 lights (the scene has " +
                        std::to_string(m_lights.lights.size()) + ")");
    }

    const char* name() const override { return "hybrid"; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        return trace_from(ray, rng, counters, nullptr);
    }

    void trace_packet(const RayPacket& packet, PixelSample* out, SampleCounters& counters) const override {
        SurfaceHit hits[RayPacket::kSize];
        bool found[RayPacket::kSize];
        m_surfaces.first_hits(packet.rays, packet.count, hits, found);
        for (int i = 0; i < packet.count; ++i)
            out[i] = trace_from(packet.rays[i], *packet.rngs[i], counters, found[i] ? &hits[i] : &kNoHit);
    }

private:
    static inline const SurfaceHit kNoHit{kInfinity, Vec3f(0.f), ~0u, 0};

    // `first`: the ray's first surface hit when already traced (kNoHit: none), else null.
    PixelSample trace_from(const Ray& ray, Rng& rng, SampleCounters& counters, const SurfaceHit* first) const {
        PixelSample out;
        ++counters.rays;
        CompositeState st;
        IndexRay vr;
        bool volume_hit = false;
        float jitter = 0.f;
        if (m_volume) {
            vr = m_volume->index_ray(ray);
            volume_hit = !vr.iv.empty();
            jitter = m_volume->jitter() ? rng.uniform() : 0.f;
        }
        const SurfaceScene* shadows = m_shadows ? &m_surfaces : nullptr;
        float t = 0.f;
        for (;;) {
            SurfaceHit hit;
            bool surface;
            if (first) {
                surface = first != &kNoHit;
                if (surface) hit = *first;
                first = nullptr;
            } else {
                surface = m_surfaces.next_hit(ray, t, kInfinity, hit);
            }
            const float seg_end = surface ? hit.t : kInfinity;
            if (volume_hit && !composite_volume(ray, vr, Interval{t, seg_end}, jitter, st, out, counters, shadows)) break;
            if (!surface) break;
            composite_surface(ray, hit, st, out, counters);
            if (st.alpha >= m_termination) break;
            t = past(hit.t);
        }
        out.rgba = Vec4f(st.color, st.alpha);
        return out;
    }

    // The volume over one segment, cut by the scene's clips.
    bool composite_volume(const Ray& ray, const IndexRay& vr, Interval seg, float jitter, CompositeState& st,
                          PixelSample& out, SampleCounters& counters, const SurfaceScene* shadows) const {
        if (m_clips.empty()) return m_volume->integrate(ray, vr, seg, jitter, st, out, counters, shadows);
        const ClipIntervals kept = kept_intervals(m_clips, ray, std::max(seg.t0, vr.iv.t0), std::min(seg.t1, vr.iv.t1), false);
        for (int i = 0; i < kept.count; ++i)
            if (!m_volume->integrate(ray, vr, kept.kept[i], jitter, st, out, counters, shadows)) return false;
        return true;
    }

    // Transmittance from p towards light i: surfaces, then (if any light is left) the volume.
    float light_visibility(const Vec3f& p, const Light& light, SampleCounters& counters) const {
        float distance;
        const Vec3f l = to_light(light, p, distance);
        const Ray shadow{p, l};
        float vis = m_surfaces.transmittance(shadow, 0.f, distance);
        if (vis > 0.f && m_volume) {
            if (m_clips.empty()) {
                vis *= m_volume->transmittance(shadow, 0.f, distance, counters);
            } else {
                const ClipIntervals kept = kept_intervals(m_clips, shadow, 0.f, distance, false);
                for (int i = 0; i < kept.count && vis > 0.f; ++i)
                    vis *= m_volume->transmittance(shadow, kept.kept[i].t0, kept.kept[i].t1, counters);
            }
        }
        return vis;
    }

    void composite_surface(const Ray& ray, const SurfaceHit& hit, CompositeState& st, PixelSample& out,
                           SampleCounters& counters) const {
        const SurfaceObject& obj = m_surfaces.objects()[hit.object];
        // Lit from the side it is seen from: open and inconsistently wound meshes shade too.
        const Vec3f n = glm::dot(hit.normal, ray.dir) > 0.f ? -hit.normal : hit.normal;
        const Vec3f p = ray.at(hit.t);
        ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
        ctx.white = m_white;
        std::array<float, kMaxShadowLights> vis{};
        const float* visibility = nullptr;
        if (m_shadows) {
            // Off the surface along its facing normal, so the shadow ray does not hit it again.
            const Vec3f origin = p + n * (1e-4f * (1.f + glm::length(p)) * 1e-1f);
            for (size_t i = 0; i < m_lights.lights.size(); ++i)
                vis[i] = light_visibility(origin, m_lights.lights[i], counters);
            visibility = vis.data();
        }
        const SurfaceMaterial& material = m_materials[hit.object];
        const Vec3f c = shade_surface(
            obj.vertex_scalar ? with_vertex_color(obj, material, m_color_by[hit.object], hit) : material, n, p,
            ctx, visibility);
        const float a = material.opacity;
        st.color += (1.f - st.alpha) * a * c;
        st.alpha += (1.f - st.alpha) * a;
        if (!st.aov_set && st.alpha >= m_aov_threshold) {
            st.aov_set = true;
            out.depth = hit.t;
            out.normal = hit.normal;
            out.object_id = obj.object_id;
        }
    }

    const RenderScene& m_scene;
    const SurfaceScene& m_surfaces;
    const std::vector<ClipDesc>& m_clips;
    bool m_shadows;
    float m_aov_threshold;
    ResolvedLights m_lights;
    std::vector<SurfaceMaterial> m_materials;  // the palette's, per surface object
    std::vector<ColorByDesc> m_color_by;       // the objects' maps with the palette's to_film
    Vec3f m_white;
    std::unique_ptr<VolumePart> m_volume;
    float m_termination = 0.999f;
};

}  // namespace

bool needs_hybrid_integrator(const RenderScene& scene) {
    return !scene.surfaces.empty() || !scene.desc.clips.empty();
}

std::unique_ptr<Integrator> make_hybrid_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette) {
    if (scene.desc.render.mode != RayMode::dvr)
        throw Error("scenes with surfaces or [[clip]]s render with [render] mode = \"dvr\" (the hybrid integrator)");
    return std::make_unique<HybridIntegrator>(scene, camera, palette);
}

}  // namespace voxray
