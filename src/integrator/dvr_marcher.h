// The DVR compositing loop (seed 003 §4.5) over one segment of a ray, shared by the volume-only
// DVR integrator (the whole ray is one segment) and the hybrid integrator (the ray is cut into
// segments at surface hits). Samples lie on the global grid of ray_march.h, so cutting a ray at
// a surface never moves a sample. `Visibility` gives per-light transmittance at a sample (shadows
// from surfaces) or nothing; it is a template parameter so the volume-only path pays nothing.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

#include "field_probe.h"
#include "ray_march.h"
#include "tile_spans.h"
#include "visible_samples.h"
#include "voxray/classify/linear_material_batch.h"
#include "voxray/classify/opacity_table.h"
#include "voxray/integrator/depth_cue.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/opacity_correction.h"
#include "voxray/scene/scene_palette.h"
#include "voxray/shading/blinn_phong.h"
#include "voxray/shading/blinn_phong_batch.h"
#include "voxray/volume/cell_prefetch.h"
#include "voxray/volume/gradient_batch.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/value_batch.h"

namespace voxray {

// What a ray has accumulated so far, front to back (premultiplied colour).
struct CompositeState {
    Vec3f color{0.f};
    float alpha = 0.f;
    bool aov_set = false;
};

// Visibility policy of the volume-only path: no shadows.
struct NoShadows {
    const float* operator()(const Vec3f&) const { return nullptr; }
};

template <class T>
class DvrMarcher {
public:
    DvrMarcher(const VolumeObject& obj, const RenderScene& scene, const ScenePalette& palette, const Vec3f& camera_forward)
        : m_obj(obj), m_frame(obj), m_sampler(obj.volume, obj.sampling, obj.sampling_data.get()),
          m_material(palette.volume_materials.at(size_t(&obj - scene.volumes.data()))),
          m_aov_threshold(scene.desc.render.aov_threshold), m_classifier_needs_gradient(obj.opacity.needs_gradient()),
          m_lights(resolve_lights(palette.lights, camera_forward)), m_cue(scene.desc.render.depth_cue),
          m_background(palette.background), m_white(palette.white),
          m_gradient_normalisation(obj.gradient_normalisation), m_zero_gradient(obj.zero_gradient),
          m_step_ratio(obj.opacity_step_ratio()) {
        // Multifield classification: opacity (and the shading gradient, which follows the
        // opacity) and colour may come from other fields.
        if (obj.opacity_field >= 0) {
            const SceneField& f = scene.fields.at(size_t(obj.opacity_field));
            m_opacity_probe.emplace(f, obj.volume.geometry());
            m_gradient_normalisation = f.gradient_normalisation;
            m_zero_gradient = f.zero_gradient;
        }
        if (obj.material_field >= 0) m_material_probe.emplace(scene.fields.at(size_t(obj.material_field)), obj.volume.geometry());
        // The volume's own values span its range (a field's may not: those stay exact).
        // SIMD batches reconstruct what the sampler would, values of the volume itself, with
        // whichever filter has a kernel (volume/value_batch.h).
        if (!m_opacity_probe) m_values = ValueBatch(obj.volume, obj.sampling, obj.sampling_data.get());
        // Hints for the voxels themselves (the prefiltered B-spline reads its coefficients instead).
        if (m_values.supported() && !obj.sampling.prefilter) m_prefetch = CellPrefetch(obj.volume);
        // Shaded batches take their gradients from SIMD too when a kernel computes the
        // estimator on the fly (volume/gradient_batch.h) and everything reads the volume's own values.
        if (m_values.supported() && obj.shading && !m_classifier_needs_gradient && !m_material_probe) {
            m_gradients_batch = GradientBatch(obj.volume, obj.sampling);
            m_shaded_batches = m_gradients_batch.supported() && m_lights.lights.size() <= size_t(BlinnPhongBatch::kMaxLights);
        }
        // Unshaded batches queue the visible samples too: the material of a whole queue at once,
        // and a gradient only where the AOV needs one.
        m_unshaded_batches = m_values.supported() && !obj.shading && !m_classifier_needs_gradient && !m_material_probe;
        if (m_shaded_batches || m_unshaded_batches) m_materials_batch = LinearMaterialBatch(m_material);
        m_occupied_box = occupied_box(obj);
        if (!obj.fine_occupied.empty()) {
            m_fine_full = fully_occupied(obj);
            m_fine = FineCells{&obj.fine_cells, obj.fine_occupied.data(), m_fine_full.data()};
        }
        if (!m_classifier_needs_gradient && !m_opacity_probe)
            m_table = OpacityTable(obj.opacity, m_step_ratio, float(obj.volume.min_value()), float(obj.volume.max_value()));
        // Trilinear values through the table straight into the queue, in one kernel.
        if (const TrilinearBatch* trilinear = m_values.trilinear(); trilinear && !m_table.empty()) {
            m_fused_grid = trilinear->grid();
            m_fused_table = m_table.view();
        }
    }

    // m_fine points into m_fine_full: the marcher stays where it was built.
    DvrMarcher(const DvrMarcher&) = delete;
    DvrMarcher& operator=(const DvrMarcher&) = delete;

    const ResolvedLights& lights() const { return m_lights; }
    const VolumeObject& object() const { return m_obj; }
    float termination() const { return m_obj.termination; }

    // The ray in the volume's index space, clipped to the grid and the volume's own clip planes.
    IndexRay index_ray(const Ray& ray) const { return to_index_ray(m_obj, m_frame, ray); }

    // Composites the samples with t in [seg.t0, seg.t1] (and inside r.iv) into `st`. Returns
    // false once the ray is terminated (accumulated opacity reached the termination threshold).
    // With a reconstruction a SIMD kernel takes (trilinear, the cubic filters) of the volume's own
    // values, samples are reconstructed in batches (volume/value_batch.h) and then composited
    // one by one, in order; a batch's samples beyond the termination are reconstructed and
    // dropped. Shaded batches go further: the visible samples queue up across value batches for
    // SIMD gradients (volume/gradient_batch.h) and shading. `spans`: the ray's camera tile's
    // (tile_spans), outside which its samples are known to be transparent; the batched scan
    // then looks at the points inside them only. Null: none.
    template <class Visibility>
    bool integrate(const Ray& ray, const IndexRay& r, Interval seg, float jitter, CompositeState& st, PixelSample& out,
                   SampleCounters& counters, const Visibility& visibility, TileSpans* spans = nullptr) const {
        IndexRay part = r;
        part.iv.t0 = std::max(r.iv.t0, seg.t0);
        part.iv.t1 = std::min(r.iv.t1, seg.t1);
        part.iv = clip_to_occupied(part);
        if (part.iv.empty()) return st.alpha < m_obj.termination;
        uint64_t samples = 0, shaded = 0;
        ShadingContext ctx{-ray.dir, m_lights.lights.data(), int(m_lights.lights.size()), m_lights.ambient};
        ctx.white = m_white;
        bool alive = true;
        auto visit = [&](size_t cell, float, float) { return m_obj.occupied[cell] != 0; };
        if (m_values.supported() && !m_obj.occupied_samples.empty()) {
            // Occupied points come from the scan (volume/occupied_samples.h) in ray order and are
            // reconstructed a batch at a time.
            static_assert(OccupiedSamples::kBatch == ValueBatch::kCapacity, "the scan fills value batches");
            OccupiedSamples::Points b;
            alignas(64) float f[ValueBatch::kCapacity];
            VisibleQueue q;
            q.alpha = st.alpha;
            auto flush = [&](int n) {
                // The lanes past n repeat the last point: the kernel reads whole vectors.
                for (int i = n; i < ValueBatch::kCapacity; ++i) b.x[i] = b.x[n - 1], b.y[i] = b.y[n - 1], b.z[i] = b.z[n - 1];
                if (m_prefetch.enabled()) {
                    // The cells of the next batch if the ray goes on through occupied cells,
                    // fetched while this one is classified and shaded. Every other sample: at
                    // half a voxel apart, neighbours mostly share a cell.
                    const float ahead = float(ValueBatch::kCapacity) * m_frame.dt;
                    for (int i = 0; i < n; i += 2) m_prefetch(part.at(b.t[i] + ahead));
                }
                if (m_shaded_batches || m_unshaded_batches)
                    return alive = queue_visible(ray, b, n, q, ctx, st, out, samples, shaded, visibility);
                m_values(b.x, b.y, b.z, n, f);
                for (int i = 0; i < n && alive; ++i) {
                    const Vec3f p(b.x[i], b.y[i], b.z[i]);
                    alive = take_sample(ray, b.t[i], f[i], [&] { return m_sampler.locate(p); }, ctx, st, out, samples, shaded,
                                        visibility);
                }
                return alive;
            };
            // Both built from the values (a copy of one into the other would be a vector load of
            // its just-stored floats: a store-forwarding stall per ray).
            const OccupiedSamples::Ray whole{part.o, part.d, m_frame.dt, jitter, part.iv.t1};
            OccupiedSamples::Ray scan_ray{part.o, part.d, m_frame.dt, jitter, part.iv.t1};
            auto first_index = [&](float t) { return (long long)std::ceil(t / m_frame.dt - jitter); };
            const long long k_first = first_index(part.iv.t0);
            long long k = k_first, handed = 0;
            // With a tile's spans the scan runs inside them only (the samples between are
            // transparent), carrying its batch across.
            // Moves the scan to the tile's next span after t; false when none is left on the ray.
            auto enter_span_after = [&](float t) {
                const Interval s = spans->next_after(t);
                if (s.empty() || s.t0 > part.iv.t1) return false;
                k = std::max(k, first_index(s.t0));
                scan_ray.t1 = std::min(s.t1, part.iv.t1);
                return true;
            };
            const bool tiled = spans && spans->active();
            bool more = !tiled || enter_span_after(part.iv.t0);
            for (; alive;) {
                if (more) more = m_obj.occupied_samples(scan_ray, k, b);
                if (!more && tiled && scan_ray.t1 < part.iv.t1) more = enter_span_after(scan_ray.t1);
                if (b.n >= ValueBatch::kCapacity) {
                    handed += ValueBatch::kCapacity;
                    flush(ValueBatch::kCapacity);
                    b.drop_front(ValueBatch::kCapacity);
                } else if (!more) {
                    handed += b.n;
                    if (b.n > 0) flush(b.n);
                    b.n = 0;
                    break;
                }
            }
            if (!alive) handed += b.n;  // the points scanned ahead of the termination
            if (alive && q.n > 0) shade_visible(ray, q, ctx, st, out, shaded, visibility);
            const long long passed = std::min(k, OccupiedSamples::last_index(whole) + 1) - k_first;
            counters.skipped_cells += uint64_t(std::max(passed - handed, 0LL));
        } else {
            auto sample = [&](float t, const Vec3f& p) {
                const Located at = m_sampler.locate(p);
                alive = take_sample(ray, t, opacity_value(at), [&]() -> const Located& { return at; }, ctx, st, out, samples, shaded, visibility);
                return alive;
            };
            counters.skipped_cells += march_ray(m_obj.macrocells, part, m_frame.dt, jitter, visit, sample, m_fine);
        }
        counters.volume_samples += samples;
        counters.shaded_samples += shaded;
        return alive;
    }

    // The stretches where the rays r[0..n) of a camera tile may meet occupied cells of the scan
    // grid (integrator/tile_spans.h): outside them every sample of every one of them is
    // transparent, so each ray scans only inside them, with the same image (the samples left out
    // have alpha 0). One scan along one of the rays serves the tile, where every ray would
    // otherwise scan the empty space before and between the cells alone. The other rays stay
    // within R voxels of that ray's points, so the spans hold the points within
    // margin ceil((R + 1) / C) cells of an occupied one. Inactive without a scan grid or for rays
    // too far apart.
    TileSpans tile_spans(const IndexRay* r, int n) const {
        if (m_obj.occupied_samples.empty()) return {};
        Interval span[RayPacket::kSize];
        int probe = -1;
        float lo = kInfinity, hi = -kInfinity;
        for (int i = 0; i < n && i < RayPacket::kSize; ++i) {
            span[i] = r[i].iv.empty() ? Interval{} : clip_to_occupied(r[i]);
            if (span[i].empty()) continue;
            lo = std::min(lo, span[i].t0);
            hi = std::max(hi, span[i].t1);
            // A ray near the tile's middle (a 4x4 block in rows) keeps R small.
            if (probe < 0 || ((i == 5 || i == 6 || i == 9 || i == 10) && !(probe == 5 || probe == 6 || probe == 9 || probe == 10)))
                probe = i;
        }
        // No ray meets the occupied box: a probe that finds nothing.
        if (probe < 0) return TileSpans(m_obj.occupied_samples, OccupiedSamples::Ray{Vec3f(0.f), Vec3f(1.f), m_frame.dt, 0.f, -1.f}, 0, 0);
        const Vec3f o = r[probe].o, d = r[probe].d;
        auto chebyshev = [](const Vec3f& v) { return std::max(std::max(std::abs(v.x), std::abs(v.y)), std::abs(v.z)); };
        // |p_i(t) - p(t_k)| <= |o_i - o| + |t| |d_i - d| + |t - t_k| |d|, with |t - t_k| <= dt.
        const float reach = std::max(std::abs(lo), std::abs(hi));
        float R = 0.f;
        for (int i = 0; i < n && i < RayPacket::kSize; ++i)
            if (!span[i].empty()) R = std::max(R, chebyshev(r[i].o - o) + reach * chebyshev(r[i].d - d));
        R += m_frame.dt * chebyshev(d) + 1e-3f * (1.f + reach * chebyshev(d));  // and float rounding
        const float cells = std::ceil((R + 1.f) / float(m_obj.occupied_samples.cell_size()));
        if (!(cells < 64.f)) return {};  // rays this far apart: each scans alone
        const long long k0 = (long long)std::floor(lo / m_frame.dt);
        return TileSpans(m_obj.occupied_samples, OccupiedSamples::Ray{o, d, m_frame.dt, 0.f, hi}, k0, int(cells));
    }

    // Light transmitted through the classified volume along [seg.t0, seg.t1] of a shadow ray:
    // prod(1 - alpha) of the opacity-corrected samples, stopped once below 1 %.
    float transmittance(const IndexRay& r, Interval seg, SampleCounters& counters) const {
        IndexRay part = r;
        part.iv.t0 = std::max(r.iv.t0, seg.t0);
        part.iv.t1 = std::min(r.iv.t1, seg.t1);
        part.iv = clip_to_occupied(part);
        if (part.iv.empty()) return 1.f;
        float transmitted = 1.f;
        uint64_t samples = 0;
        auto visit = [&](size_t cell, float, float) { return m_obj.occupied[cell] != 0; };
        auto sample = [&](float, const Vec3f& p) {
            const Located at = m_sampler.locate(p);
            const float f = opacity_value(at);
            ++samples;
            const float a = m_classifier_needs_gradient
                                ? correct_opacity(m_obj.opacity(f, glm::length(opacity_gradient(at)) * m_gradient_normalisation), m_step_ratio)
                                : value_opacity(f);
            if (a <= 0.f) return true;
            transmitted *= 1.f - a;
            return transmitted > 0.01f;
        };
        counters.skipped_cells += march_ray(m_obj.macrocells, part, m_frame.dt, 0.f, visit, sample, m_fine);
        counters.volume_samples += samples;
        return transmitted > 0.01f ? transmitted : 0.f;
    }

private:
    using Located = typename Sampler<T>::Located;

    // The index-space box of the macrocells the classification can make visible (empty when
    // none can). Rays are clipped to it, so the walk never steps through the empty margin
    // around the data: the samples there are transparent, and the grid keeps the others in place.
    static Bounds3f occupied_box(const VolumeObject& obj) {
        const MacrocellGrid& g = obj.macrocells;
        const float C = float(MacrocellGrid::kCellSize);
        Bounds3f box{Vec3f(kInfinity), Vec3f(-kInfinity)};
        for (int z = 0; z < g.cells().z; ++z)
            for (int y = 0; y < g.cells().y; ++y)
                for (int x = 0; x < g.cells().x; ++x)
                    if (obj.occupied[g.cell_index(x, y, z)]) {
                        box.lo = glm::min(box.lo, Vec3f(float(x), float(y), float(z)) * C);
                        box.hi = glm::max(box.hi, Vec3f(float(x + 1), float(y + 1), float(z + 1)) * C);
                    }
        const Vec3f top(obj.volume.dims() - 1);
        box.hi = glm::min(box.hi, top);
        return box;
    }
    // Per macrocell: are all its fine cells occupied (FineCells::full)?
    static std::vector<uint8_t> fully_occupied(const VolumeObject& obj) {
        constexpr int R = MacrocellGrid::kCellSize / MacrocellGrid::kFineCellSize;
        const MacrocellGrid& g = obj.macrocells;
        const Vec3i fine = obj.fine_cells.cells();
        std::vector<uint8_t> full(g.cell_count(), 0);
        for (int z = 0; z < g.cells().z; ++z)
            for (int y = 0; y < g.cells().y; ++y)
                for (int x = 0; x < g.cells().x; ++x) {
                    bool all = obj.occupied[g.cell_index(x, y, z)] != 0;
                    for (int c = 0; all && c < R * R * R; ++c) {
                        const int fx = std::min(x * R + c % R, fine.x - 1), fy = std::min(y * R + c / R % R, fine.y - 1),
                                  fz = std::min(z * R + c / (R * R), fine.z - 1);
                        all = obj.fine_occupied[obj.fine_cells.cell_index(fx, fy, fz)] != 0;
                    }
                    full[g.cell_index(x, y, z)] = all ? 1 : 0;
                }
        return full;
    }
    Interval clip_to_occupied(const IndexRay& r) const {
        if (!(m_occupied_box.lo.x <= m_occupied_box.hi.x)) return Interval{};
        return intersect(m_occupied_box, Ray{r.o, r.d}, r.iv.t0, r.iv.t1);
    }

    // Everything a sample does after its opacity value f is known: classification, material,
    // shading, compositing, the AOV. `at()` gives the located sample, asked for only when the
    // sample needs it (a gradient classifier, or a visible sample). False once terminated.
    template <class Visibility, class At>
    [[gnu::always_inline]] bool take_sample(const Ray& ray, float t, float f, At&& at, ShadingContext& ctx, CompositeState& st,
                                            PixelSample& out, uint64_t& samples, uint64_t& shaded,
                                            const Visibility& visibility) const {
        ++samples;
        // Gradient-dependent classifiers need |grad f| first; the others get it only when the
        // sample turns out visible.
        Vec3f gradient(0.f);
        bool have_gradient = false;
        float a;  // step-corrected
        if (m_classifier_needs_gradient) {
            gradient = opacity_gradient(at());
            have_gradient = true;
            a = correct_opacity(m_obj.opacity(f, glm::length(gradient) * m_gradient_normalisation), m_step_ratio);
        } else {
            a = value_opacity(f);
        }
        if (a <= 0.f) return true;
        decltype(auto) l = at();  // a reference where the caller located the sample already
        return composite(ray, t, material_value(l, f), a, gradient, have_gradient, [&] { return opacity_gradient(l); }, ctx,
                         st, out, shaded, visibility);
    }

    // A visible sample of step-corrected opacity a: its material (of value mv), shading,
    // compositing and the AOV. `gradient_of()` gives the world gradient when it is needed and
    // not `have_gradient` already. False once terminated.
    template <class Visibility, class GradientOf>
    [[gnu::always_inline]] bool composite(const Ray& ray, float t, float mv, float a, Vec3f gradient, bool have_gradient,
                                          GradientOf&& gradient_of, ShadingContext& ctx, CompositeState& st,
                                          PixelSample& out, uint64_t& shaded, const Visibility& visibility) const {
        const Material m = m_material(mv);
        const bool need_gradient = m_obj.shading || (!st.aov_set && composite_alpha(st.alpha, a) >= m_aov_threshold);
        if (need_gradient && !have_gradient) gradient = gradient_of();
        Vec3f c;
        if (m_obj.shading) {
            ++shaded;
            const Vec3f world = ray.at(t);
            ctx.visibility = visibility(world);
            c = shade_blinn_phong(m, gradient, m_zero_gradient, world, ctx);
        } else {
            c = m.color * m_white;  // unshaded: the colour as seen in unit white light
        }
        return accumulate(t, a, c, gradient, st, out);
    }

    // The ray's opacity after a sample of opacity a: alpha + (1 - alpha) a, as one fused
    // multiply-add whose only input from the previous sample is alpha (the queue's termination
    // test runs along this chain, sample after sample). Every prediction of accumulate()'s
    // alpha uses it, so they agree with it exactly.
    [[gnu::always_inline]] static float composite_alpha(float alpha, float a) { return std::fma(alpha, 1.f - a, a); }

    // A visible sample's shaded colour c into the ray: depth cue, compositing, the AOV.
    [[gnu::always_inline]] bool accumulate(float t, float a, Vec3f c, const Vec3f& gradient, CompositeState& st,
                                           PixelSample& out) const {
        if (m_cue.mode != DepthCueMode::none) c = apply_depth_cue(m_cue, m_background, c, t);
        st.color += (1.f - st.alpha) * a * c;
        st.alpha = composite_alpha(st.alpha, a);
        if (!st.aov_set && st.alpha >= m_aov_threshold) {
            st.aov_set = true;
            out.depth = t;
            const float g = glm::length(gradient);
            out.normal = g > m_zero_gradient ? -gradient / g : Vec3f(0.f);
            out.object_id = m_obj.object_id;
        }
        return st.alpha < m_obj.termination;
    }

    // Visible samples of one ray waiting for their gradients and shading (or their unshaded
    // compositing), in ray order. `alpha` is the ray's opacity once they are composited: the
    // compositing's alpha needs nothing but the samples' opacities, so the termination is known
    // before they are. Room for a shading batch short of a sample and a whole value batch.
    struct VisibleQueue {
        static constexpr int kCapacity = GradientBatch::kCapacity + ValueBatch::kCapacity;
        alignas(64) float x[kCapacity], y[kCapacity], z[kCapacity];
        alignas(64) float t[kCapacity], f[kCapacity], a[kCapacity];
        int n = 0;
        float alpha = 0.f;
        // Drops the first `count` samples (composited), keeping the rest in order. A whole
        // shading batch is dropped but for the last one: the rest fits in one fixed-size copy.
        void drop_front(int count) {
            n -= count;
            if (n <= 0) {
                n = 0;
                return;
            }
            static_assert(kCapacity == 2 * GradientBatch::kCapacity, "the rest of a full batch fits below it");
            for (float* v : {x, y, z, t, f, a})
                for (int i = 0; i < GradientBatch::kCapacity; ++i) v[i] = v[i + count];
        }
    };

    // Shaded and unshaded batches: the values of a batch's points and their opacities at once
    // (the reconstruction kernel, the table's SIMD lookup, the classifier where the table does not
    // cover a value; one fused kernel where it can, integrator/visible_samples.h), the visible ones
    // appended to the queue (in order, with compress-stores), then the ray's opacity along
    // them up to the termination. The queue is composited (shaded first when the volume is)
    // whenever it holds a shading batch, so the gradient and shading kernels run on full vectors
    // across value batches. False once terminated (the queue is then composited already).
    template <class Visibility>
    bool queue_visible(const Ray& ray, const OccupiedSamples::Points& b, int n, VisibleQueue& q, ShadingContext& ctx,
                       CompositeState& st, PixelSample& out, uint64_t& samples, uint64_t& shaded,
                       const Visibility& visibility) const {
        static_assert(OpacityTable::kBatch == ValueBatch::kCapacity, "one table lookup per value batch");
        alignas(64) float f[ValueBatch::kCapacity], a[OpacityTable::kBatch];
        alignas(64) int32_t index[VisibleQueue::kCapacity];  // a visible sample's place in the batch
        auto ask_classifier = [&](uint32_t uncovered) {
            for (; uncovered != 0; uncovered &= uncovered - 1) {
                const int i = std::countr_zero(uncovered);
                a[i] = classifier_opacity(f[i]);
            }
        };
        const int first = q.n;
        static_assert(VisibleQueue::kCapacity >= GradientBatch::kCapacity + 16, "room for a whole vector's stores");
        const QueueLanes to{q.x, q.y, q.z, q.t, q.f, q.a, index};
        const BatchLanes batch{b.x, b.y, b.z, b.t, f, a};
        int m;
        if (m_fused_grid.data) {
            const ClassifiedLanes r = classify_and_append(m_fused_grid, m_fused_table, PointLanes{b.x, b.y, b.z, b.t}, n, f, a, to, first);
            m = r.end;
            if (r.first_left < n) {
                ask_classifier(r.uncovered);
                m = append_visible(batch, r.first_left, n, to, m);
            }
        } else {
            m_values(b.x, b.y, b.z, n, f);
            ask_classifier(m_table.lookup(f, n, a));
            m = append_visible(batch, 0, n, to, first);
        }
        float alpha = q.alpha;
        for (int i = first; i < m; ++i) {
            alpha = composite_alpha(alpha, q.a[i]);
            if (!(alpha < m_obj.termination)) {
                samples += uint64_t(index[i]) + 1;  // the samples up to the termination, as take_sample counts them
                q.n = i + 1;  // the samples beyond the termination are dropped
                q.alpha = alpha;
                while (q.n > 0) shade_visible(ray, q, ctx, st, out, shaded, visibility);
                return false;
            }
        }
        samples += uint64_t(n);
        q.n = m;
        q.alpha = alpha;
        while (q.n >= GradientBatch::kCapacity) shade_visible(ray, q, ctx, st, out, shaded, visibility);
        return true;
    }

    // The first shading batch of the queue (up to GradientBatch::kCapacity samples), composited
    // and dropped: their gradients at once (SIMD), their Blinn-Phong colours at once
    // (shading/blinn_phong_batch.h), and their compositing in order: the samples, values and
    // order of take_sample, gradients and colours to float rounding.
    template <class Visibility>
    void shade_visible(const Ray& ray, VisibleQueue& q, ShadingContext& ctx, CompositeState& st, PixelSample& out,
                       uint64_t& shaded, const Visibility& visibility) const {
        constexpr int N = GradientBatch::kCapacity;
        const int nv = std::min(q.n, N);
        if (nv == 0) return;
        if (!m_obj.shading) return composite_unshaded(q, nv, st, out);
        alignas(64) float gx[N], gy[N], gz[N];
        alignas(64) int32_t inside[N];
        for (int m = nv; m < N; ++m) q.x[m] = q.x[nv - 1], q.y[m] = q.y[nv - 1], q.z[m] = q.z[nv - 1];
        m_gradients_batch(q.x, q.y, q.z, nv, gx, gy, gz, inside);
        BlinnPhongBatch sb;
        // World gradients and positions lane by lane (loops the compiler vectorises); a face
        // cell's gradient from the Sampler.
        const glm::mat3& w = m_frame.gradient_to_world;
        for (int m = 0; m < nv; ++m) {
            sb.gx[m] = w[0][0] * gx[m] + w[1][0] * gy[m] + w[2][0] * gz[m];
            sb.gy[m] = w[0][1] * gx[m] + w[1][1] * gy[m] + w[2][1] * gz[m];
            sb.gz[m] = w[0][2] * gx[m] + w[1][2] * gy[m] + w[2][2] * gz[m];
            sb.px[m] = ray.origin.x + q.t[m] * ray.dir.x;
            sb.py[m] = ray.origin.y + q.t[m] * ray.dir.y;
            sb.pz[m] = ray.origin.z + q.t[m] * ray.dir.z;
        }
        for (int m = 0; m < nv; ++m)
            if (!inside[m]) {
                const Vec3f g = opacity_gradient(m_sampler.locate(Vec3f(q.x[m], q.y[m], q.z[m])));
                sb.gx[m] = g.x, sb.gy[m] = g.y, sb.gz[m] = g.z;
            }
        if (m_materials_batch.supported()) {
            m_materials_batch(q.f, nv, sb.material);
        } else {
            for (int m = 0; m < nv; ++m) sb.material.set(m, m_material(q.f[m]));
        }
        if constexpr (requires { visibility.batch(sb.px, sb.py, sb.pz, nv, sb.visibility); }) {
            // A packet of shadow rays per light from the queued samples (coherent: they lie on one ray).
            visibility.batch(sb.px, sb.py, sb.pz, nv, sb.visibility);
            sb.has_visibility = true;
        } else if constexpr (!std::is_same_v<Visibility, NoShadows>) {
            for (int m = 0; m < nv; ++m) {
                if (const float* v = visibility(Vec3f(sb.px[m], sb.py[m], sb.pz[m]))) {
                    sb.has_visibility = true;
                    for (int l = 0; l < ctx.light_count; ++l) sb.visibility[l][m] = v[l];
                } else if (sb.has_visibility) {
                    for (int l = 0; l < ctx.light_count; ++l) sb.visibility[l][m] = 1.f;
                }
            }
        }
        shade_blinn_phong_batch(sb, nv, m_zero_gradient, ctx);
        shaded += uint64_t(nv);
        // On a local copy: stored through the reference, every sample's sums would wait on the
        // last one's store.
        CompositeState local = st;
        for (int m = 0; m < nv; ++m) accumulate(q.t[m], q.a[m], sb.color(m), Vec3f(sb.gx[m], sb.gy[m], sb.gz[m]), local, out);
        st = local;
        q.drop_front(nv);
    }

    // The first nv queued samples unshaded, composited and dropped: their colours as seen in unit
    // white light (composite), the gradient only at the sample that sets the AOV.
    void composite_unshaded(VisibleQueue& q, int nv, CompositeState& st, PixelSample& out) const {
        MaterialLanes materials;
        if (m_materials_batch.supported()) {
            m_materials_batch(q.f, nv, materials);
        } else {
            for (int m = 0; m < nv; ++m) materials.set(m, m_material(q.f[m]));
        }
        CompositeState local = st;
        for (int m = 0; m < nv; ++m) {
            Vec3f gradient(0.f);
            if (!local.aov_set && composite_alpha(local.alpha, q.a[m]) >= m_aov_threshold)
                gradient = opacity_gradient(m_sampler.locate(Vec3f(q.x[m], q.y[m], q.z[m])));
            const Vec3f c = Vec3f(materials.red[m], materials.green[m], materials.blue[m]) * m_white;
            accumulate(q.t[m], q.a[m], c, gradient, local, out);
        }
        st = local;
        q.drop_front(nv);
    }

    // A value-only classifier's step-corrected alpha: from the table where it covers f.
    [[gnu::always_inline]] float value_opacity(float f) const {
        float a;
        if (m_table.lookup(f, a)) return a;
        return classifier_opacity(f);
    }
    // The same from the classifier itself, where the table does not cover f.
    float classifier_opacity(float f) const { return correct_opacity(m_obj.opacity(f, 0.f), m_step_ratio); }

    // The value the opacity classifier reads, its world gradient, and the value the material
    // reads (`own` is the opacity's value, reused when both read the volume itself).
    [[gnu::always_inline]] float opacity_value(const Located& at) const {
        return m_opacity_probe ? m_opacity_probe->value(at.p) : m_sampler.value(at);
    }
    Vec3f opacity_gradient(const Located& at) const {
        return m_opacity_probe ? m_opacity_probe->gradient(at.p) : m_frame.gradient_to_world * m_sampler.gradient(at);
    }
    float material_value(const Located& at, float own) const {
        if (m_material_probe) return m_material_probe->value(at.p);
        return m_opacity_probe ? m_sampler.value(at) : own;
    }

    const VolumeObject& m_obj;
    VolumeFrame m_frame;
    Sampler<T> m_sampler;
    LinearMaterial m_material;
    float m_aov_threshold;
    bool m_classifier_needs_gradient;
    ResolvedLights m_lights;
    DepthCueDesc m_cue;
    Vec3f m_background;
    Vec3f m_white;
    float m_gradient_normalisation;
    float m_zero_gradient;
    float m_step_ratio;  // step / opacity unit distance: the exponent of the opacity correction
    std::optional<FieldProbe> m_opacity_probe, m_material_probe;
    OpacityTable m_table;  // empty: every sample asks the classifier
    // queue_visible's values, opacities and queue in one kernel, from these (data null: not).
    TrilinearBatch::Grid m_fused_grid{};
    OpacityTable::View m_fused_table{};
    Bounds3f m_occupied_box;  // rays are clipped to it
    std::vector<uint8_t> m_fine_full;  // FineCells::full
    CellPrefetch m_prefetch;           // hints for volumes larger than the caches
    FineCells m_fine;      // the second level of empty-space skipping, when the scene built one
    ValueBatch m_values;  // unsupported: samples are reconstructed one by one
    GradientBatch m_gradients_batch;
    LinearMaterialBatch m_materials_batch;  // unsupported: shaded batches classify lane by lane
    bool m_shaded_batches = false;    // queue_visible and shade_visible for every batch
    bool m_unshaded_batches = false;  // queue_visible and composite_unshaded for every batch
};

}  // namespace voxray
