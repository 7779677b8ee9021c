// Relevance-driven adaptive opacity (seed 000), two passes:
//  1. the relevance map: for every pixel of the film (or of a 1/downsample map) the sum n of the
//     relevance δ(i) of the samples on its centre ray, computed once when the integrator is
//     made (the scene and camera fix it), optionally blurred with a Gaussian (§V);
//  2. per camera ray, with n looked up at the ray's raster position (bilinearly when the map
//     is smaller than the film):
//     - adaptive_dvr (eq. 3, 7, 8): C = Σ δ(i) c(i) T₀ (1 - T₀)^(Σ_{j<i} δ(j)), T₀ = min(1/n, T_max);
//     - adaptive_additive (eq. 11, 12): C = Σ δ(i) c(i) / n; where the ray's own sum S exceeds
//       the map's n (a blurred or upsampled map), by S, so the weights never pass 1.
// The colour c(i) is the volume material, Blinn-Phong shaded when the volume shades (§V's
// local shading), scaled by 1 - k·depth (§V's depth-based colouring, depth normalised over the
// volume's extent seen from the camera). There is no opacity function: the classification
// serves only as the binary relevance (§VIII) and for empty-space skipping under it.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "modes.h"
#include "ray_march.h"
#include "voxray/integrator/relevance.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/volume/gradient_statistics.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

// Inverts Camera::generate: a camera ray's raster position, from three rays of the camera.
class RasterFromRay {
public:
    RasterFromRay(const Camera& camera, int width, int height) : m_w(float(width)), m_h(float(height)) {
        const Ray c = camera.generate(0.5f * m_w, 0.5f * m_h);
        const Ray r = camera.generate(m_w, 0.5f * m_h);
        const Ray u = camera.generate(0.5f * m_w, 0.f);
        m_origin = c.origin;
        m_forward = c.dir;
        m_ortho = glm::length(r.origin - c.origin) > 0.f;
        m_right = m_ortho ? r.origin - c.origin : r.dir / glm::dot(r.dir, m_forward) - m_forward;
        m_up = m_ortho ? u.origin - c.origin : u.dir / glm::dot(u.dir, m_forward) - m_forward;
    }

    Vec2f operator()(const Ray& ray) const {
        const Vec3f q = m_ortho ? ray.origin - m_origin : ray.dir / glm::dot(ray.dir, m_forward) - m_forward;
        const float u = glm::dot(q, m_right) / glm::dot(m_right, m_right);
        const float v = glm::dot(q, m_up) / glm::dot(m_up, m_up);
        return Vec2f(0.5f * (u + 1.f) * m_w, 0.5f * (1.f - v) * m_h);
    }

private:
    float m_w, m_h;
    bool m_ortho = false;
    Vec3f m_origin, m_forward, m_right, m_up;
};

// The largest |Laplacian| (world units) over the interior voxels, for normalising it to [0, 1].
template <class T>
double max_laplacian(const Sampler<T>& s, const Vec3i& d, const Vec3f& inv_spacing2) {
    return tbb::parallel_reduce(
        tbb::blocked_range<int>(1, std::max(1, d.z - 1)), 0.0,
        [&](const tbb::blocked_range<int>& r, double best) {
            for (int k = r.begin(); k != r.end(); ++k)
                for (int j = 1; j + 1 < d.y; ++j)
                    for (int i = 1; i + 1 < d.x; ++i) {
                        const float c = 2.f * s.voxel(i, j, k);
                        const double l = std::abs((s.voxel(i + 1, j, k) - c + s.voxel(i - 1, j, k)) * inv_spacing2.x +
                                                  (s.voxel(i, j + 1, k) - c + s.voxel(i, j - 1, k)) * inv_spacing2.y +
                                                  (s.voxel(i, j, k + 1) - c + s.voxel(i, j, k - 1)) * inv_spacing2.z);
                        if (l > best) best = l;
                    }
            return best;
        },
        [](double a, double b) { return std::max(a, b); });
}

template <class T, RelevanceFunction F>
class AdaptiveIntegrator final : public Integrator {
    static constexpr bool kNeedsGradient = relevance_needs_gradient(F);
    static constexpr bool kNeedsLaplacian = relevance_needs_laplacian(F);

public:
    AdaptiveIntegrator(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette, const Camera& camera,
                       bool additive)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_material(palette.volume_materials.at(0)), m_desc(scene.desc.render.relevance), m_additive(additive),
          m_aov_threshold(scene.desc.render.aov_threshold), m_lights(resolve_lights(palette.lights, camera.forward())),
          m_white(palette.white), m_raster(camera, scene.desc.film.width, scene.desc.film.height) {
        const Vec3d sp = obj.volume.geometry().spacing;
        m_inv_spacing2 = Vec3f(float(1.0 / (sp.x * sp.x)), float(1.0 / (sp.y * sp.y)), float(1.0 / (sp.z * sp.z)));
        if (kNeedsGradient) {
            const double g = obj.gradient_normalisation > 0.f ? 1.0 / obj.gradient_normalisation
                                                              : max_gradient_magnitude(obj.volume, obj.sampling, obj.sampling_data.get());
            m_gradient_norm = g > 0.0 ? float(1.0 / g) : 0.f;
        }
        if (kNeedsLaplacian) {
            const double l = max_laplacian(m_sampler, obj.volume.dims(), m_inv_spacing2);
            m_laplacian_norm = l > 0.0 ? float(1.0 / l) : 0.f;
        }
        depth_range(camera);
        build_map(camera, scene.desc.film.width, scene.desc.film.height);
    }

    const char* name() const override { return m_additive ? "adaptive_additive" : "adaptive_dvr"; }

    const RelevanceMap& map() const { return m_map; }

    PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const override {
        PixelSample out;
        ++counters.rays;
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return out;
        const float n = lookup(m_raster(ray));
        const float t0 = adaptive_t0(n, m_desc.t_max);
        const float keep = std::log1p(-std::min(t0, 0.999999f));  // log(1 - T₀)
        const float jitter = m_obj.jitter ? rng.uniform() : 0.f;
        ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
        ctx.white = m_white;
        Vec3f color(0.f);
        float weight_sum = 0.f, before = 0.f;  // before: Σ_{j<i} δ(j)
        bool aov_set = false;
        uint64_t samples = 0, shaded = 0;
        auto visit = [&](size_t cell, float, float) { return F != RelevanceFunction::binary || m_obj.occupied[cell] != 0; };
        auto sample = [&](float t, const Vec3f& p) {
            ++samples;
            Vec3f gradient(0.f);
            bool have_gradient = false;
            const float f = m_sampler.value(p);
            const float delta = sample_relevance(p, f, gradient, have_gradient);
            if (!(delta > 0.f)) return true;
            const Material m = m_material(f);
            const bool need_gradient = m_obj.shading || !aov_set;
            if (need_gradient && !have_gradient) gradient = m_frame.gradient_to_world * m_sampler.gradient(p);
            Vec3f c;
            if (m_obj.shading) {
                ++shaded;
                c = shade_blinn_phong(m, gradient, m_obj.zero_gradient, ray.at(t), ctx);
            } else {
                c = m.color * m_white;
            }
            if (m_desc.depth_colouring > 0.f)
                c *= 1.f - m_desc.depth_colouring * std::clamp((t - m_depth_near) / m_depth_span, 0.f, 1.f);
            const float w = m_additive ? delta : delta * t0 * std::exp(keep * before);
            color += w * c;
            weight_sum += w;
            before += delta;
            if (!aov_set && (m_additive || weight_sum >= m_aov_threshold)) {
                aov_set = true;
                out.depth = t;
                const float g = glm::length(gradient);
                out.normal = g > m_obj.zero_gradient ? -gradient / g : Vec3f(0.f);
                out.object_id = m_obj.object_id;
            }
            // Early termination once what is left to composite is below 1 - termination.
            return m_additive || std::exp(keep * before) > 1.f - m_obj.termination;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, r, m_frame.dt, jitter, visit, sample);
        counters.volume_samples += samples;
        counters.shaded_samples += shaded;
        if (m_additive) {
            const float denom = std::max(n, weight_sum);  // weight_sum is S here
            if (denom > 0.f) out.rgba = Vec4f(color / denom, weight_sum / denom);
        } else {
            out.rgba = Vec4f(color, std::min(weight_sum, 1.f));
        }
        return out;
    }

    // Pass 1 for one ray: Σ δ(i) over the samples (no jitter: the map is deterministic).
    double relevance_sum(const Ray& ray) const {
        const IndexRay r = to_index_ray(m_obj, m_frame, ray);
        if (r.iv.empty()) return 0.0;
        double sum = 0.0;
        auto visit = [&](size_t cell, float, float) { return F != RelevanceFunction::binary || m_obj.occupied[cell] != 0; };
        auto sample = [&](float, const Vec3f& p) {
            Vec3f g;
            bool have = false;
            sum += double(sample_relevance(p, m_sampler.value(p), g, have));
            return true;
        };
        march_ray(m_obj.macrocells, r, m_frame.dt, 0.f, visit, sample);
        return sum;
    }

private:
    float sample_relevance(const Vec3f& p, float f, Vec3f& gradient, bool& have_gradient) const {
        RelevanceInputs in;
        const bool classifier_gradient = F == RelevanceFunction::binary && m_obj.opacity.needs_gradient();
        if (kNeedsGradient || classifier_gradient) {
            gradient = m_frame.gradient_to_world * m_sampler.gradient(p);
            have_gradient = true;
        }
        if constexpr (F == RelevanceFunction::binary)
            in.opacity = m_obj.opacity(f, classifier_gradient ? glm::length(gradient) * m_obj.gradient_normalisation : 0.f);
        if constexpr (kNeedsGradient) in.gradient = glm::length(gradient) * m_gradient_norm;
        if constexpr (kNeedsLaplacian) in.laplacian = std::abs(laplacian_at(m_sampler, p, m_inv_spacing2)) * m_laplacian_norm;
        return relevance(RelevanceTag<F>{}, m_desc, in);
    }

    // n at a camera ray's raster position: the pixel's own sum on a full-size map, bilinear on
    // a smaller one (map raster = film raster / downsample).
    float lookup(const Vec2f& raster) const {
        if (m_desc.downsample <= 1) return m_map.at(int(std::floor(raster.x)), int(std::floor(raster.y)));
        const float s = float(m_desc.downsample);
        return m_map.bilinear(raster.x / s, raster.y / s);
    }

    void build_map(const Camera& camera, int width, int height) {
        const int s = std::max(1, m_desc.downsample);
        m_map.width = relevance_map_size(width, s);
        m_map.height = relevance_map_size(height, s);
        m_map.sums.assign(size_t(m_map.width) * size_t(m_map.height), 0.f);
        tbb::parallel_for(tbb::blocked_range<int>(0, m_map.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y != rows.end(); ++y)
                for (int x = 0; x < m_map.width; ++x) {
                    const Ray ray = camera.generate((float(x) + 0.5f) * float(s), (float(y) + 0.5f) * float(s));
                    m_map.sums[size_t(y) * size_t(m_map.width) + size_t(x)] = float(relevance_sum(ray));
                }
        });
        if (m_desc.filter == RelevanceFilter::gaussian) m_map = gaussian_blur(m_map, m_desc.sigma / float(s));
    }

    // The distances from the camera to the nearest and farthest corners of the volume's box.
    void depth_range(const Camera& camera) {
        const Bounds3f b = m_obj.volume.geometry().world_bounds();
        const Ray c = camera.generate(0.f, 0.f);
        float lo = kInfinity, hi = 0.f;
        for (int i = 0; i < 8; ++i) {
            const Vec3f corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
            const float d = glm::length(corner - c.origin);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        m_depth_near = lo;
        m_depth_span = std::max(hi - lo, 1e-6f);
    }

    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    LinearMaterial m_material;
    RelevanceDesc m_desc;
    bool m_additive;
    float m_aov_threshold;
    ResolvedLights m_lights;
    Vec3f m_white;
    RasterFromRay m_raster;
    Vec3f m_inv_spacing2{1.f};
    float m_gradient_norm = 0.f, m_laplacian_norm = 0.f;
    float m_depth_near = 0.f, m_depth_span = 1.f;
    RelevanceMap m_map;
};

}  // namespace

std::unique_ptr<Integrator> make_adaptive_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette) {
    const VolumeObject& obj = scene.volumes.front();
    const bool additive = scene.desc.render.mode == RayMode::adaptive_additive;
    return visit_voxel_type(obj.volume.type(), [&](auto tag) -> std::unique_ptr<Integrator> {
        using T = decltype(tag);
        return visit_relevance(scene.desc.render.relevance.function, [&](auto fn) -> std::unique_ptr<Integrator> {
            return std::make_unique<AdaptiveIntegrator<T, decltype(fn)::value>>(obj, scene, palette, camera, additive);
        });
    });
}

RelevanceMap relevance_map(const RenderScene& scene, const Camera& camera) {
    const VolumeObject& obj = scene.volumes.front();
    return visit_voxel_type(obj.volume.type(), [&](auto tag) {
        using T = decltype(tag);
        return visit_relevance(scene.desc.render.relevance.function, [&](auto fn) {
            return AdaptiveIntegrator<T, decltype(fn)::value>(obj, scene, scene_palette(scene), camera, false).map();
        });
    });
}

}  // namespace voxray
