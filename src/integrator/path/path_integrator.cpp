// The volumetric path tracer: unbiased light transport through the classified volume (a
// null-scattering participating medium, tracking.h) and the Embree surfaces (BSDFs), lit by the
// scene's lights with next-event estimation and multiple importance sampling.
//
// Per path segment: the nearest surface hit (Embree) and emitter hit (sphere and rect lights,
// analytic) bound the segment; delta tracking looks for a real collision in the medium before
// that bound. A collision scatters by the phase function -- or, with surface-like scattering,
// by a BRDF about the gradient normal (Kroes et al. 2012) -- a surface by its BSDF, an emitter
// adds its radiance, and a ray that leaves the scene sees the infinite lights. At every
// scattering event one light is sampled (power PMF), its shadow ray crossing the medium by ratio
// tracking and translucent surfaces by their opacity, and combined with the BSDF/phase sample
// by the power heuristic (PATHTRACER-ANCHORS §5). Russian roulette after rr_depth events, at
// most max_depth events.
//
// Nesting rule: the medium fills its grid everywhere (minus clips); surfaces are interfaces in
// it, never containers. A ray refracted into a closed glass mesh inside the CT still crosses
// the CT's medium inside the mesh. Surfaces with opacity < 1 are passed through with
// probability 1 - opacity (without counting an event), so they also let shadow rays through
// by that factor.
//
// Random numbers: one counter-based stream per (pixel, sample) (core/rng.h), so an image is the
// same for any thread count and sample N of a pixel is independent of how many came before. The
// numbers of the first kStratifiedEvents events -- light choice and sample, the next direction,
// the lobe, the segment's first free flight, roulette -- are Owen-scrambled Sobol points
// instead (core/sobol.h), each its own dimension, so a pixel's samples stratify them; what is
// drawn a variable number of times (tracking steps, pass-throughs) stays independent.
//
// The denoiser's features (docs/denoising.md) come from the first non-specular event: a camera
// path passes through delta lobes (mirrors, smooth glass) and records the albedo and shading
// normal where it first scatters diffusely or glossily -- a surface's BSDF albedo, or in the
// medium its scattering albedo and gradient normal -- the albedo tinted by the delta lobes'
// weights before it (clamped to [0, 1]).
//
// Colour: the class is a template on the lanes C a path carries -- Vec3f for RGB (and the
// spectral bins' three wavelengths), Vec4f for a hero path's four wavelengths (hero_lanes.h),
// whose radiance it turns into film colour before returning it.
#include "path_integrator.h"

#include <optional>

#include "analytic_tracking.h"
#include "coloured_absorber.h"
#include "hero_lanes.h"
#include "spectral_mis.h"
#include "tracking.h"
#include "volume_medium.h"
#include "voxray/core/sampling.h"
#include "voxray/core/sobol.h"
#include "voxray/shading/bsdf/metals.h"
#include "voxray/shading/bsdf/phase_function.h"
#include "voxray/shading/bsdf/surface_bsdf.h"
#include "voxray/shading/lights/light_sampler.h"
#include "voxray/shading/lights/make_path_lights.h"
#include "voxray/surface/surface_colour.h"

namespace voxray {

namespace {

// A step off a surface along its geometric normal, relative to the point's magnitude so it holds
// at any scene scale.
Vec3f offset_from(const Vec3f& p, const Vec3f& n_geo, const Vec3f& dir) {
    const float eps = 1e-5f * (1.f + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
    return p + (glm::dot(n_geo, dir) > 0.f ? eps : -eps) * n_geo;
}

PhaseFunction make_phase(const MediumDesc& m) {
    if (m.phase == PhaseKind::henyey_greenstein) return HenyeyGreenstein(m.g);
    return Isotropic();
}

// The stratified dimensions: per event, five 1-D and two 2-D ones (2-D pair 0 is the pixel
// position, render.cpp).
constexpr int kStratifiedEvents = 4;
enum Dim1 { kLightPick, kLobe, kFlight, kRoulette, kScatterKind, kDims1 };
enum Dim2 { kLightSample, kDirection, kDims2 };

// What a path carries from one event to the next.
template <class C>
struct PathState {
    C beta{1.f};              // throughput
    int depth = 0;            // scattering events so far
    int transparent = 0;      // surfaces passed through
    bool specular = true;     // the last event was a delta lobe (or the camera): emitters count whole
    float prev_pdf = 0.f;     // solid-angle density of the direction that led here (for MIS)
    Vec3f prev_p{0.f};        // where that direction was drawn
    float camera_t = 0.f;     // distance travelled along the camera ray (depth AOV)
    bool fresh_segment = true;  // the segment's first free flight has not drawn its number yet
    bool features_open = true;  // no non-specular event yet: the denoiser's features are unrecorded
    // Spectral passes (spectral_mis.h): each wavelength's path density over the hero's, and,
    // right after a rough dispersive glass, sum(ratio) after and before it (else 0).
    C wl_ratio{1.f};
    Vec2f glass_sums{0.f};
};

// Event `depth`'s number of dimension d: stratified for the first events, else independent.
inline float sample_1d(Rng& rng, int depth, Dim1 d) {
    if (depth >= kStratifiedEvents) return rng.uniform();
    return sobol_1d(rng.pixel_key(), rng.sample_index(), uint32_t(depth * kDims1 + d));
}
inline Vec2f sample_2d(Rng& rng, int depth, Dim2 d) {
    if (depth >= kStratifiedEvents) return Vec2f(rng.uniform(), rng.uniform());
    return sobol_2d(rng.pixel_key(), rng.sample_index(), uint32_t(1 + depth * kDims2 + d));
}

template <class T, class C>
class PathIntegrator final : public Integrator {
    using BsdfC = BsdfT<C>;
    using BsdfEvalC = BsdfEvalT<C>;
    using BsdfSampleC = BsdfSampleT<C>;
    using Glass = DispersiveGlassT<C>;
    using State = PathState<C>;
    static constexpr bool kFourLanes = C::length() == 4;

public:
    // `lanes`: a four-wavelength path's fourth lane (C = Vec4f), else null.
    PathIntegrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette, const HeroLanes* lanes)
        : m_scene(scene), m_surfaces(scene.surfaces), m_clips(scene.desc.clips), m_desc(scene.desc.render.path),
          m_materials(palette.surface_materials),
          m_fourth_materials(lanes ? lanes->fourth.surface_materials : palette.surface_materials),
          m_background(lanes_of<C>(palette.background, lanes ? lanes->fourth.background : palette.background)),
          m_transparent_film(scene.desc.film.transparent) {
        if (kFourLanes != (lanes != nullptr)) throw Error("internal: a four-lane path needs its fourth lane, and only it");
        if (lanes) m_to_output = lanes->to_output, m_white = lanes->white;
        const ScenePalette& fourth = lanes ? lanes->fourth : palette;
        for (size_t i = 0; i < m_surfaces.objects().size(); ++i) {
            m_color_by.push_back(m_surfaces.objects()[i].color_by);
            m_color_by.back().to_film = palette.color_by_to_film.at(i);
            m_fourth_color_by.push_back(m_surfaces.objects()[i].color_by);
            m_fourth_color_by.back().to_film = fourth.color_by_to_film.at(i);
            // One BSDF per object, made here (a named metal's table lookup included); objects
            // coloured per vertex get theirs at each hit.
            m_bsdfs.push_back(bsdf_of(m_materials[i], m_fourth_materials[i]));
            m_glass.push_back(glass_of(m_materials[i], m_fourth_materials[i]));  // none outside spectral paths
        }
        if (!scene.volumes.empty() && scene.desc.volumes.front().medium.absorption_length > 0.f) {
            const VolumeObject& obj = scene.volumes.front();
            if (obj.opacity_field >= 0 || obj.material_field >= 0)
                throw Error(scene.desc.volumes.front().medium.loc, "a coloured absorber (absorption_length) reads the volume's "
                                                                   "own values; multifield classification is not supported with it");
            m_absorber.emplace(obj, palette.volume_materials.at(0), scene.desc.volumes.front().medium.absorption_length,
                               lanes ? &lanes->fourth.volume_materials.at(0) : nullptr);
            m_volume_id = obj.object_id;
        } else if (!scene.volumes.empty()) {
            const VolumeObject& obj = scene.volumes.front();
            const VolumeDesc& vd = scene.desc.volumes.front();
            m_medium.emplace(obj, vd.medium, palette.volume_materials.at(0));
            m_medium->set_fields(scene);
            if (lanes) m_medium->set_fourth_lane(lanes->fourth.volume_materials.at(0));
            m_phase = make_phase(vd.medium);
            m_surface_scattering = vd.medium.surface_scattering;
            m_surface_lobe = surface_lobe(vd.medium);
            if (vd.medium.tracking != MediumTracking::delta) m_analytic = m_medium->sigma_trilinear();
            if (vd.medium.tracking == MediumTracking::analytic && !m_analytic)
                throw Error(vd.medium.loc, "[volume.medium] tracking = \"analytic\" needs the volume reconstructed trilinearly "
                                           "(reconstruction = \"trilinear\"); use tracking = \"delta\" for the other filters");
            m_volume_id = obj.object_id;
        }
        m_lights = make_path_lights(palette.lights, camera.forward(), scene.environment_maps.get());
        // The fourth lane's lights: the same geometry in its colours. The light sampler weighs
        // the first three lanes' power; a light dark there but not in the fourth is still found
        // by BSDF samples, whose MIS weight is then 1 (unbiased).
        if (lanes) m_fourth_lights = make_path_lights(lanes->fourth.lights, camera.forward(), scene.environment_maps.get());
        for (size_t i = 0; i < m_lights.size(); ++i) {
            if (m_lights[i].is_infinite()) m_infinite.push_back(int(i));
            else if (!m_lights[i].is_delta()) m_area.push_back(int(i));
        }
        const float radius = scene.bounds.empty() ? 1.f : 0.5f * glm::length(scene.bounds.extent());
        m_light_sampler = LightSampler(m_lights, std::max(radius, 1e-3f));
        for (const Light& l : scene.lights) m_environment_visible = m_environment_visible || l.type == LightType::environment;
    }

    const char* name() const override { return "path"; }
    bool includes_background() const override { return true; }

    PixelSample trace(const Ray& camera_ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        TrackingCounters tc;
        State s;
        C L(0.f);
        Ray ray = camera_ray;
        bool first = true;  // no event yet: the camera ray's AOVs and alpha are still open
        for (;;) {
            SurfaceHit hit;
            const bool surface = !m_surfaces.empty() && m_surfaces.next_hit(ray, 0.f, kInfinity, hit);
            float t_end = surface ? hit.t : kInfinity;
            int emitter = -1;
            for (int i : m_area) {
                float t;
                if (m_lights[size_t(i)].intersect(ray, t_end, t)) { t_end = t; emitter = i; }
            }

            if (m_absorber) s.beta *= absorbed(ray, t_end, rng, tc);
            // The medium before whatever bounds the segment.
            if (m_medium) {
                const IndexRay ir = m_medium->index_ray(ray);
                // The segment's first free flight is stratified; after a pass-through (the same
                // event count) it is not, or two flights would share their number.
                const float first_u = s.fresh_segment ? sample_1d(rng, s.depth, kFlight) : -1.f;
                s.fresh_segment = false;
                const float t = ir.iv.empty() ? kInfinity : collide(ray, ir, t_end, first_u, rng, tc);
                if (t < kInfinity) {
                    if (first || s.features_open) {
                        const Vec3f n = volume_normal(ir.at(t));
                        if (first) open_event(out, s.camera_t + t, n, m_volume_id, first);
                        if (s.features_open) record_features(out, s, m_medium->template albedo_lanes<C>(ir.at(t)), n);
                    }
                    if (s.depth >= m_desc.max_depth) break;
                    L += scatter_in_medium(ray, ir.at(t), ray.at(t), s, rng, counters, tc);
                    if (!continue_path(s, rng)) break;
                    continue;
                }
            }

            if (emitter >= 0) {
                const PathLight& light = m_lights[size_t(emitter)];
                const float w = emission_weight(s, m_light_sampler.pmf(emitter) * light.pdf(s.prev_p, ray.dir));
                L += s.beta * emitted(emitter, ray.origin, ray.dir) * w;
                if (first) open_event(out, s.camera_t + t_end, Vec3f(0.f), 0, first);
                break;
            }

            if (!surface) {
                L += escaped(ray, s, first);
                break;
            }

            // A surface.
            const SurfaceObject& obj = m_surfaces.objects()[hit.object];
            const SurfaceMaterial material =
                obj.vertex_scalar ? with_vertex_color(obj, m_materials[hit.object], m_color_by[hit.object], hit)
                                  : m_materials[hit.object];
            const SurfaceMaterial& material4 = m_fourth_materials[hit.object];
            const Vec3f p = ray.at(hit.t);
            if (material.opacity < 1.f && rng.uniform() >= material.opacity) {
                // Passed through: the same direction goes on, no event.
                if (++s.transparent > m_desc.max_transparent) break;
                if (first) s.camera_t += hit.t;
                ray.origin = offset_from(p, hit.normal, ray.dir);
                continue;
            }
            if (first) open_event(out, s.camera_t + hit.t, hit.normal, obj.object_id, first);
            const BsdfC bsdf = obj.vertex_scalar ? bsdf_of(material, vertex_fourth(obj, material4, hit)) : m_bsdfs[hit.object];
            const Vec3f n = shading_normal(hit, material, ray.dir);
            if (s.features_open && !bsdf.is_delta()) record_features(out, s, bsdf.albedo(), n);
            if (s.depth >= m_desc.max_depth) break;
            // A dispersive glass in a spectral pass has its own event (its features are its
            // d-line BSDF's, as above).
            const std::optional<Glass> glass =
                obj.vertex_scalar ? glass_of(material, vertex_fourth(obj, material4, hit)) : m_glass[hit.object];
            L += glass ? scatter_in_glass(ray, hit, *glass, p, s, rng, counters, tc)
                       : scatter_at_surface(ray, hit, bsdf, n, p, s, rng, counters, tc);
            if (!continue_path(s, rng)) break;
        }
        counters.volume_samples += tc.tentative;
        counters.majorant_violations += tc.bound_violations;
        const Vec3f colour = output(L);
        out.rgba = Vec4f(colour, first ? 0.f : 1.f);
        if (!std::isfinite(colour.x + colour.y + colour.z)) out.rgba = Vec4f(0.f, 0.f, 0.f, out.rgba.a);  // never a NaN pixel
        return out;
    }

private:
    // The camera ray's first event: alpha 1 and the AOVs.
    static void open_event(PixelSample& out, float t, const Vec3f& normal, uint32_t id, bool& first) {
        out.depth = t;
        out.normal = normal;
        out.object_id = id;
        first = false;
    }

    // The first non-specular event's albedo (tinted by the delta lobes before it) and normal.
    // Four lanes: the albedo is a reflectance; in film colour it is what it makes of white light.
    void record_features(PixelSample& out, State& s, const C& albedo, const Vec3f& normal) const {
        const C a = glm::clamp(s.beta * albedo, C(0.f), C(1.f));
        if constexpr (kFourLanes) out.albedo = m_to_output * (a * m_white);
        else out.albedo = a;
        out.feature_normal = normal;
        s.features_open = false;
    }

    // The path's radiance in film colour.
    Vec3f output(const C& L) const {
        if constexpr (kFourLanes) return m_to_output * L;
        else return L;
    }

    // The BSDF of material m, m4 its fourth lane's (the same material but its colours).
    BsdfC bsdf_of(const SurfaceMaterial& m, const SurfaceMaterial& m4) const {
        if constexpr (!kFourLanes) {
            return make_surface_bsdf(m, m.color);
        } else {
            C eta(1.f), k(0.f);
            if (m.model == SurfaceModel::conductor && !m.metal.empty()) {
                // The spectral palette sets each lane's index at its wavelength.
                if (!(m.channel_metal_eta.x > 0.f)) throw Error("unknown metal '" + m.metal + "'");
                eta = C(m.channel_metal_eta, m4.channel_metal_eta.x);
                k = C(m.channel_metal_k, m4.channel_metal_k.x);
            }
            return make_surface_bsdf<C>(m, lanes_of<C>(m.color, m4.color), eta, k);
        }
    }
    // A dielectric that disperses in this path's wavelengths, as its lanes' lobes.
    std::optional<Glass> glass_of(const SurfaceMaterial& m, const SurfaceMaterial& m4) const {
        return Glass::of(m, lanes_of<C>(m.channel_ior, m4.channel_ior), lanes_of<C>(m.color, m4.color));
    }
    // The fourth lane's material at a hit of an object coloured per vertex (m4 before the map).
    SurfaceMaterial vertex_fourth(const SurfaceObject& obj, const SurfaceMaterial& m4, const SurfaceHit& hit) const {
        if constexpr (!kFourLanes) return m4;
        else return with_vertex_color(obj, m4, m_fourth_color_by[hit.object], hit);
    }

    // Light i's radiance in the lanes: a sample's (the fourth lane's light sampled alike lands
    // on the same point), and what a ray from p along w receives.
    C sample_radiance(int i, const LightSample& ls, const Vec3f& p, Vec2f u) const {
        if constexpr (kFourLanes) return C(ls.radiance, m_fourth_lights[size_t(i)].sample(p, u).radiance.x);
        else return ls.radiance;
    }
    C emitted(int i, const Vec3f& p, const Vec3f& w) const {
        return lanes_of<C>(m_lights[size_t(i)].emitted(p, w), kFourLanes ? m_fourth_lights[size_t(i)].emitted(p, w) : Vec3f(0.f));
    }

    // The normal the BSDF shades with. A dielectric keeps the outward normal (its inside differs
    // from its outside); the other models are two-sided and shade the side they are seen from.
    static Vec3f shading_normal(const SurfaceHit& hit, const SurfaceMaterial& material, const Vec3f& dir) {
        if (material.model != SurfaceModel::dielectric && glm::dot(hit.normal, dir) > 0.f) return -hit.normal;
        return hit.normal;
    }

    // The surface-like lobe; its colour is the medium's albedo (in beta at the event), so the
    // base is white. Without a specular part it is a plain Lambertian: the diffuse+specular
    // model's coupling (1 - (1 - cos)^5 on both sides) only pays for a specular lobe.
    static BsdfC surface_lobe(const MediumDesc& m) {
        if (m.surface_specular <= 0.f) return LambertianT<C>(C(1.f));
        const float alpha = m.surface_roughness * m.surface_roughness;
        return make_diffuse_specular<C>(C(1.f - m.surface_specular), C(m.surface_specular), alpha);
    }

    Vec3f volume_normal(const Vec3f& p) const {
        const Vec3f g = m_medium->gradient_world(p);
        const float len = glm::length(g);
        return len > m_medium->zero_gradient() ? -g / len : Vec3f(0.f);
    }

    // The first real collision in [0, tmax) within the medium's kept parts, or +inf.
    float collide(const Ray& ray, const IndexRay& ir, float tmax, float first_u, Rng& rng, TrackingCounters& tc) const {
        if (m_analytic) return collide_analytic(ray, ir, tmax, first_u >= 0.f ? first_u : rng.uniform(), tc);
        if (m_clips.empty()) return sample_collision(*m_medium, ir, 0.f, tmax, rng, tc, first_u);
        const ClipIntervals kept = kept_intervals(m_clips, ray, std::max(0.f, ir.iv.t0), std::min(tmax, ir.iv.t1), false);
        for (int i = 0; i < kept.count; ++i) {
            const float t = sample_collision(*m_medium, ir, kept.kept[i].t0, kept.kept[i].t1, rng, tc, i == 0 ? first_u : -1.f);
            if (t < kInfinity) return t;
        }
        return kInfinity;
    }

    // The same by exact optical depth: one number u for the whole flight, its optical depth
    // spent across the clip planes' kept intervals in turn.
    float collide_analytic(const Ray& ray, const IndexRay& ir, float tmax, float u, TrackingCounters& tc) const {
        const MajorantGrid& maj = m_medium->majorants();
        float left = -std::log(1.f - u);
        if (m_clips.empty()) return analytic_collision(*m_analytic, maj, ir, 0.f, tmax, left, tc);
        const ClipIntervals kept = kept_intervals(m_clips, ray, std::max(0.f, ir.iv.t0), std::min(tmax, ir.iv.t1), false);
        for (int i = 0; i < kept.count; ++i) {
            const float t = analytic_collision(*m_analytic, maj, ir, kept.kept[i].t0, kept.kept[i].t1, left, tc);
            if (t < kInfinity) return t;
        }
        return kInfinity;
    }

    // Transmittance from ray.origin over [0, distance): surfaces (opaque ones block, translucent
    // ones pass their 1 - opacity), other emitters (block), and the medium by ratio tracking.
    float shadow_grey(const Ray& ray, float distance, int target, Rng& rng, SampleCounters& counters, TrackingCounters& tc) const {
        ++counters.shadow_rays;
        const float reach = distance < kInfinity ? distance * (1.f - 1e-4f) : kInfinity;
        float tr = m_surfaces.empty() ? 1.f : m_surfaces.transmittance(ray, 0.f, reach);
        if (tr <= 0.f) return 0.f;
        for (int i : m_area) {
            float t;
            if (i != target && m_lights[size_t(i)].intersect(ray, reach, t)) return 0.f;
        }
        if (!m_medium) return tr;
        const IndexRay ir = m_medium->index_ray(ray);
        if (ir.iv.empty()) return tr;
        if (m_analytic && m_clips.empty()) return tr * analytic_transmittance(*m_analytic, m_medium->majorants(), ir, 0.f, reach, rng, tc);
        if (m_clips.empty()) return tr * ratio_transmittance(*m_medium, ir, 0.f, reach, rng, tc);
        const ClipIntervals kept = kept_intervals(m_clips, ray, std::max(0.f, ir.iv.t0), std::min(reach, ir.iv.t1), false);
        for (int i = 0; i < kept.count && tr > 0.f; ++i)
            tr *= m_analytic ? analytic_transmittance(*m_analytic, m_medium->majorants(), ir, kept.kept[i].t0, kept.kept[i].t1, rng, tc)
                             : ratio_transmittance(*m_medium, ir, kept.kept[i].t0, kept.kept[i].t1, rng, tc);
        return tr;
    }

    // The same with a coloured absorber's per-channel transmittance.
    C shadow(const Ray& ray, float distance, int target, Rng& rng, SampleCounters& counters, TrackingCounters& tc) const {
        const float grey = shadow_grey(ray, distance, target, rng, counters, tc);
        if (!m_absorber || grey <= 0.f) return C(grey);
        return grey * absorbed(ray, distance < kInfinity ? distance * (1.f - 1e-4f) : kInfinity, rng, tc);
    }

    // A coloured absorber's transmittance from ray.origin over [0, tmax), within the clips' kept parts.
    C absorbed(const Ray& ray, float tmax, Rng& rng, TrackingCounters& tc) const {
        const IndexRay ir = m_absorber->index_ray(ray);
        if (ir.iv.empty()) return C(1.f);
        if (m_clips.empty()) return m_absorber->template transmittance<C>(ir, 0.f, tmax, rng, tc);
        const ClipIntervals kept = kept_intervals(m_clips, ray, std::max(0.f, ir.iv.t0), std::min(tmax, ir.iv.t1), false);
        C tr(1.f);
        for (int i = 0; i < kept.count; ++i)
            tr *= m_absorber->template transmittance<C>(ir, kept.kept[i].t0, kept.kept[i].t1, rng, tc);
        return tr;
    }

    // Next-event estimation from p: one light by the power PMF, MIS-weighted against the
    // scattering function `eval(wi) -> {f_cos, pdf}`. `origin(wi)` is where its shadow ray starts.
    // `weight(light_pdf, bsdf_pdf)` is the MIS weight of a non-delta light's sample.
    template <class Eval, class Origin, class Weight = float (*)(float, float)>
    C direct_light(const Vec3f& p, int depth, Eval&& eval, Origin&& origin, Rng& rng, SampleCounters& counters,
                   TrackingCounters& tc, Weight&& weight = power_heuristic) const {
        const LightSampler::Pick pick = m_light_sampler.pick(sample_1d(rng, depth, kLightPick));
        const Vec2f u = sample_2d(rng, depth, kLightSample);
        if (pick.index < 0 || m_desc.strategy == LightStrategy::bsdf) return C(0.f);
        const PathLight& light = m_lights[size_t(pick.index)];
        const LightSample ls = light.sample(p, u);
        if (!(ls.pdf > 0.f)) return C(0.f);
        const C radiance = sample_radiance(pick.index, ls, p, u);
        if (!(max_component(radiance) > 0.f)) return C(0.f);
        const BsdfEvalC f = eval(ls.wi);
        if (f.f_cos == C(0.f)) return C(0.f);
        const C tr = shadow(Ray{origin(ls.wi), ls.wi}, ls.distance, pick.index, rng, counters, tc);
        if (max_component(tr) <= 0.f) return C(0.f);
        const float light_pdf = pick.pmf * ls.pdf;
        const float w = ls.delta || m_desc.strategy == LightStrategy::light ? 1.f : weight(light_pdf, f.pdf);
        return f.f_cos * radiance * tr * (w / light_pdf);
    }

    // A real collision at p (index pi, world pw): absorption by the albedo, light gathered, and
    // the next direction from the phase function or the surface-like lobe.
    C scatter_in_medium(Ray& ray, const Vec3f& pi, const Vec3f& pw, State& s, Rng& rng, SampleCounters& counters,
                        TrackingCounters& tc) const {
        ++counters.scatter_events;
        s.beta *= m_medium->template albedo_lanes<C>(pi);
        const Vec3f wo = -ray.dir;
        C L(0.f);
        // Surface-like scattering where the gradient is strong (off unless the scene asks).
        if (m_surface_scattering > 0.f) {
            const Vec3f g = m_medium->gradient_world(pi);
            const float len = glm::length(g);
            const float p_surface = 1.f - std::exp(-m_surface_scattering * m_medium->normalised(g));
            if (len > m_medium->zero_gradient() && sample_1d(rng, s.depth, kScatterKind) < p_surface) {
                Vec3f n = -g / len;
                if (glm::dot(n, wo) < 0.f) n = -n;
                const Frame frame = Frame::from_normal(n);
                const BsdfC& bsdf = m_surface_lobe;
                const Vec3f wo_l = frame.to_local(wo);
                L += s.beta * direct_light(
                                  pw, s.depth, [&](const Vec3f& wi) { return bsdf.eval(wo_l, frame.to_local(wi)); },
                                  [&](const Vec3f&) { return pw; }, rng, counters, tc);
                const BsdfSampleC bs = bsdf.sample(wo_l, sample_1d(rng, s.depth, kLobe), sample_2d(rng, s.depth, kDirection));
                if (!bs.valid()) { s.beta = C(0.f); return L; }
                s.beta *= bs.weight;
                next_segment(ray, s, pw, frame.to_world(bs.wi), bs.pdf, bs.is_delta());
                return L;
            }
        }
        L += s.beta * direct_light(
                          pw, s.depth, [&](const Vec3f& wi) { const float p = m_phase.eval(wo, wi); return BsdfEvalC{C(p), p}; },
                          [&](const Vec3f&) { return pw; }, rng, counters, tc);
        const PhaseSample ps = m_phase.sample(wo, sample_2d(rng, s.depth, kDirection));
        next_segment(ray, s, pw, ps.wi, ps.pdf, false);  // exact sampling: weight 1
        return L;
    }

    // The event at a surface hit p with `bsdf`, shading normal n (shading_normal).
    C scatter_at_surface(Ray& ray, const SurfaceHit& hit, const BsdfC& bsdf, const Vec3f& n, const Vec3f& p, State& s,
                         Rng& rng, SampleCounters& counters, TrackingCounters& tc) const {
        ++counters.scatter_events;
        const Frame frame = Frame::from_normal(n);
        const Vec3f wo = frame.to_local(-ray.dir);
        C L(0.f);
        if (!bsdf.is_delta())
            L += s.beta * direct_light(
                              p, s.depth, [&](const Vec3f& wi) { return bsdf.eval(wo, frame.to_local(wi)); },
                              [&](const Vec3f& wi) { return offset_from(p, hit.normal, wi); }, rng, counters, tc);
        const BsdfSampleC bs = bsdf.sample(wo, sample_1d(rng, s.depth, kLobe), sample_2d(rng, s.depth, kDirection));
        if (!bs.valid()) { s.beta = C(0.f); return L; }
        s.beta *= bs.weight;
        const Vec3f wi = frame.to_world(bs.wi);
        next_segment(ray, s, offset_from(p, hit.normal, wi), wi, bs.pdf, bs.is_delta());
        s.prev_p = p;
        return L;
    }

    // A dispersive glass in a spectral path (spectral_mis.h): its wavelengths' lobes, the
    // hero's sample, and the light connection weighted over the heroes.
    C scatter_in_glass(Ray& ray, const SurfaceHit& hit, const Glass& glass, const Vec3f& p, State& s, Rng& rng,
                       SampleCounters& counters, TrackingCounters& tc) const {
        ++counters.scatter_events;
        const Frame frame = Frame::from_normal(hit.normal);  // a dielectric keeps its outward normal
        const Vec3f wo = frame.to_local(-ray.dir);
        C L(0.f);
        if (!glass.is_delta()) {
            C pdfs(0.f);  // each hero's density of the light's direction
            const auto eval = [&](const Vec3f& wi) {
                const typename Glass::Eval e = glass.eval(wo, frame.to_local(wi));
                pdfs = e.pdf;
                return BsdfEvalC{e.f_cos, e.pdf.x};
            };
            const auto weight = [&](float light_pdf, float) { return glass_light_weight(s.wl_ratio, pdfs, light_pdf); };
            L += s.beta * direct_light(
                              p, s.depth, eval, [&](const Vec3f& wi) { return offset_from(p, hit.normal, wi); }, rng,
                              counters, tc, weight);
        }
        const BsdfSampleC bs = glass.hero().sample(wo, sample_1d(rng, s.depth, kLobe), sample_2d(rng, s.depth, kDirection));
        if (!bs.valid()) { s.beta = C(0.f); return L; }
        const float before = ratio_sum(s.wl_ratio);
        disperse(glass, wo, bs, s.beta, s.wl_ratio);
        const Vec3f wi = frame.to_world(bs.wi);
        next_segment(ray, s, offset_from(p, hit.normal, wi), wi, bs.pdf, bs.is_delta());
        s.prev_p = p;
        if (!bs.is_delta()) s.glass_sums = Vec2f(ratio_sum(s.wl_ratio), before);
        return L;
    }

    // The MIS weight of emission found by the BSDF/phase sample that led here; light_pdf is the
    // light strategy's density of the same direction (selection pmf included).
    float emission_weight(const State& s, float light_pdf) const {
        if (s.specular) return 1.f;  // the camera, or a delta lobe: no light sample could have found it
        switch (m_desc.strategy) {
            case LightStrategy::bsdf: return 1.f;
            case LightStrategy::light: return light_pdf > 0.f ? 0.f : 1.f;  // unreachable by light sampling: keep
            case LightStrategy::mis: break;
        }
        if (s.glass_sums.x > 0.f) return glass_emission_weight(s.glass_sums.x, s.glass_sums.y, s.prev_pdf, light_pdf);
        return power_heuristic(s.prev_pdf, light_pdf);
    }

    static void next_segment(Ray& ray, State& s, const Vec3f& origin, const Vec3f& dir, float pdf, bool delta) {
        s.prev_p = origin;
        s.prev_pdf = pdf;
        s.specular = delta;
        s.fresh_segment = true;
        s.glass_sums = Vec2f(0.f);
        ++s.depth;
        ray = Ray{origin, glm::normalize(dir)};
    }

    // Russian roulette once the path has made rr_depth events (pbrt's rule: survive with the
    // throughput's largest component when below 1, reweighted by the survival probability).
    bool continue_path(State& s, Rng& rng) const {
        const float m = max_component(s.beta);
        if (!(m > 0.f)) return false;
        if (s.depth < m_desc.rr_depth) return true;
        if (m >= 1.f) return true;
        // The roulette of the event just made (depth counts it already).
        if (sample_1d(rng, s.depth - 1, kRoulette) >= m) return false;
        s.beta /= m;
        return true;
    }

    // Radiance a ray leaving the scene brings: the infinite lights, MIS-weighted after a
    // non-delta event. A camera ray sees the environment if the scene has one (ambient lights
    // light the scene but stay unseen, as in the ray caster), else the background; a
    // transparent film shows neither.
    C escaped(const Ray& ray, const State& s, bool camera) const {
        if (camera) {
            if (m_transparent_film) return C(0.f);
            if (!m_environment_visible) return s.beta * m_background;  // beta: a coloured absorber on the way
        }
        C L(0.f);
        for (int i : m_infinite) {
            const PathLight& light = m_lights[size_t(i)];
            if (camera && !light.get<EnvironmentLight>()) continue;  // suns are not seen directly
            const C le = emitted(i, ray.origin, ray.dir);
            if (le == C(0.f)) continue;
            L += le * emission_weight(s, m_light_sampler.pmf(i) * light.pdf(s.prev_p, ray.dir));
        }
        return s.beta * L;
    }

    const RenderScene& m_scene;
    const SurfaceScene& m_surfaces;
    const std::vector<ClipDesc>& m_clips;
    PathDesc m_desc;
    std::vector<SurfaceMaterial> m_materials;
    std::vector<SurfaceMaterial> m_fourth_materials;  // four lanes: the fourth's colours (else the same)
    std::vector<BsdfC> m_bsdfs;  // per surface object (from its material colour)
    std::vector<std::optional<Glass>> m_glass;  // per surface object: dispersive in this path's wavelengths
    std::vector<ColorByDesc> m_color_by, m_fourth_color_by;
    glm::mat4x3 m_to_output{0.f};  // four lanes -> film colour (hero_lanes.h)
    Vec4f m_white{0.f};
    C m_background;
    bool m_transparent_film;
    bool m_environment_visible = false;
    std::optional<VolumeMedium<T>> m_medium;
    std::optional<ColouredAbsorber<T>> m_absorber;  // instead of m_medium: [volume.medium] absorption_length
    PhaseFunction m_phase;
    const TrilinearF32* m_analytic = nullptr;  // exact optical depth instead of null collisions
    float m_surface_scattering = 0.f;
    BsdfC m_surface_lobe;
    uint32_t m_volume_id = 0;
    std::vector<PathLight> m_lights;
    std::vector<PathLight> m_fourth_lights;  // four lanes: m_lights in the fourth lane's colours
    std::vector<int> m_infinite, m_area;  // indices into m_lights
    LightSampler m_light_sampler;
};

}  // namespace

std::unique_ptr<Integrator> make_path_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette,
                                                 const HeroLanes* lanes) {
    auto make = [&](auto tag) -> std::unique_ptr<Integrator> {
        using T = decltype(tag);
        if (lanes) return std::make_unique<PathIntegrator<T, Vec4f>>(scene, camera, palette, lanes);
        return std::make_unique<PathIntegrator<T, Vec3f>>(scene, camera, palette, nullptr);
    };
    if (scene.volumes.empty()) return make(uint8_t{});
    return visit_voxel_type(scene.volumes.front().volume.type(), make);
}

}  // namespace voxray
