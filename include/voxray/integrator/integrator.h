// Integrators turn a camera ray into a pixel sample. The hierarchy is virtual at this coarse
// grain (one call per ray); inside, each integrator is a template over the voxel type and its
// stage choices so the per-sample loop has no dispatch (STYLE habit 1).
//
// To add an integrator: a new src/integrator/<name>.cpp deriving from Integrator, and one line
// in make_integrator (src/integrator/make_integrator.cpp).
#pragma once

#include <cstdint>
#include <memory>

#include "voxray/core/math.h"
#include "voxray/core/rng.h"

namespace voxray {

struct RenderScene;

struct PixelSample {
    Vec4f rgba{0.f};       // premultiplied scene-linear RGB + alpha
    float depth = kInfinity;
    Vec3f normal{0.f};
    uint32_t object_id = 0;
    // The denoiser's features (the path tracer only; film.h AovSet): albedo and shading normal at
    // the first non-specular event, 0 where the path has none.
    Vec3f albedo{0.f};
    Vec3f feature_normal{0.f};
};

// Per-thread counters, summed after the frame (STYLE habit 13: nothing shared per sample).
struct SampleCounters {
    uint64_t rays = 0;
    uint64_t volume_samples = 0;     // reconstructions + classifications
    uint64_t shaded_samples = 0;     // of those, samples that were shaded (gradient computed)
    uint64_t skipped_cells = 0;      // empty space: cells the walks skip, or points the DVR scan passes over
    // The path tracer: scattering events (volume and surface), shadow rays, and tentative
    // collisions where sigma_t exceeded its majorant (a broken bound; must stay 0).
    uint64_t scatter_events = 0;
    uint64_t shadow_rays = 0;
    uint64_t majorant_violations = 0;

    void add(const SampleCounters& o) {
        rays += o.rays;
        volume_samples += o.volume_samples;
        shaded_samples += o.shaded_samples;
        skipped_cells += o.skipped_cells;
        scatter_events += o.scatter_events;
        shadow_rays += o.shadow_rays;
        majorant_violations += o.majorant_violations;
    }

    // The counts as words, in a fixed order, and back (a distributed pass sums them over ranks).
    static constexpr int kWords = 7;
    void to_words(uint64_t* w) const {
        const uint64_t v[kWords] = {rays, volume_samples, shaded_samples, skipped_cells,
                                    scatter_events, shadow_rays, majorant_violations};
        for (int i = 0; i < kWords; ++i) w[i] = v[i];
    }
    static SampleCounters from_words(const uint64_t* w) {
        SampleCounters c;
        c.rays = w[0], c.volume_samples = w[1], c.shaded_samples = w[2], c.skipped_cells = w[3];
        c.scatter_events = w[4], c.shadow_rays = w[5], c.majorant_violations = w[6];
        return c;
    }
};

// Up to 16 coherent camera rays (a 4x4 pixel block, one sample each), each with its own Rng.
struct RayPacket {
    static constexpr int kSize = 16;
    int count = 0;
    Ray rays[kSize];
    Rng* rngs[kSize];
};

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual const char* name() const = 0;
    virtual PixelSample trace(const Ray& ray, Rng& rng, SampleCounters& counters) const = 0;
    // True when trace() already puts what escaping camera rays see into the colour (the path
    // tracer's environment); otherwise the frame loop composites the background behind alpha.
    virtual bool includes_background() const { return false; }
    // A packet of camera rays; integrators that trace surfaces use Embree's packet traversal
    // for the first hit. The default traces each ray alone (same result, same Rng use).
    virtual void trace_packet(const RayPacket& packet, PixelSample* out, SampleCounters& counters) const {
        for (int i = 0; i < packet.count; ++i) out[i] = trace(packet.rays[i], *packet.rngs[i], counters);
    }
};

// The integrator the scene's [render] mode names, built for this scene and camera.
// Integrators copy the colours they use from `palette` (scene/scene_palette.h); the first form
// takes the scene's own.
class Camera;
struct ScenePalette;
std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera, const ScenePalette& palette);
std::unique_ptr<Integrator> make_integrator(const RenderScene& scene, const Camera& camera);

}  // namespace voxray
