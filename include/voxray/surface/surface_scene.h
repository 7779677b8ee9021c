// The surfaces of one frame in one Embree scene: every mesh as an instance of its MeshBvh (a
// mesh used twice is built once), every CSG solid as user geometry whose intersector walks the
// solid's span lists. Scene-wide clips become kept intervals along each ray, so a clipped-away
// surface is skipped without re-tracing.
#pragma once

#include <bit>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "voxray/csg/csg_solid.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/shading/colormap.h"
#include "voxray/surface/mesh_bvh.h"

namespace voxray {

struct SurfaceObject {
    std::string name;
    SurfaceMaterial material;
    std::shared_ptr<const Spectrum> color_spectrum;  // material.color as a spectrum, if the scene gave one
    bool clip = true;
    uint32_t object_id = 0;
    std::shared_ptr<const MeshBvh> mesh;    // a mesh instance, or
    std::shared_ptr<const CsgSolid> solid;  // a CSG solid
    Mat4d world_from_object{1.0};           // meshes (units and transform)
    glm::mat3 normal_to_world{1.f};         // inverse transpose of world_from_object's linear part
    Bounds3f bounds;                        // world
    // A per-vertex scalar (one per mesh vertex) drawn through color_by's map instead of
    // material.color; interpolated at the hit and mapped there, so band edges stay sharp and a
    // NaN corner marks its triangle as no data. Null for plainly coloured surfaces.
    std::shared_ptr<const std::vector<float>> vertex_scalar;
    ColorByDesc color_by;
};

struct SurfaceHit {
    float t = kInfinity;
    Vec3f normal{0.f};     // world, unit, geometric (outward for well-oriented meshes and solids)
    uint32_t object = 0;   // index into SurfaceScene::objects()
    uint32_t primitive = 0;
    float u = 0.f, v = 0.f;  // meshes: barycentric coordinates of the hit in the triangle (Embree's)
};

// The kept parts of a ray after the scene's clips: at most a few intervals.
struct ClipIntervals {
    static constexpr int kMax = 8;
    Interval kept[kMax];
    int count = 0;
};

// Parts of [tmin, tmax] that `clips` keep (all clips when for_surfaces is false, else the
// ones with surfaces = true; volumes = true ones for volumes).
ClipIntervals kept_intervals(const std::vector<ClipDesc>& clips, const Ray& ray, float tmin, float tmax, bool surfaces);

// std::nextafter(x, -inf) without libm's call (8 % of the CSG plate's frame): the CSG
// intersector turns Embree's inclusive tnear into an exclusive tmin with it.
inline float next_below(float x) {
    if (!(x > -kInfinity)) return x;  // -inf, NaN
    if (x == 0.f) return -std::numeric_limits<float>::denorm_min();
    const uint32_t bits = std::bit_cast<uint32_t>(x);
    return std::bit_cast<float>(x > 0.f ? bits - 1u : bits + 1u);
}

class SurfaceScene {
public:
    SurfaceScene() = default;
    SurfaceScene(std::vector<SurfaceObject> objects, std::vector<ClipDesc> clips);
    ~SurfaceScene();
    SurfaceScene(SurfaceScene&&) noexcept;
    SurfaceScene& operator=(SurfaceScene&&) noexcept;

    bool empty() const { return m_objects.empty(); }
    const std::vector<SurfaceObject>& objects() const { return m_objects; }
    Bounds3f bounds() const { return m_bounds; }

    // The nearest surface hit with tmin <= t <= tmax that no clip removes.
    bool next_hit(const Ray& ray, float tmin, float tmax, SurfaceHit& hit) const;
    // next_hit(ray, 0, inf) for a packet of rays, with Embree's packet traversal when no clip
    // cuts surfaces (one by one otherwise).
    void first_hits(const Ray* rays, int count, SurfaceHit* hits, bool* found) const;
    // Light transmitted by the surfaces between origin and origin + tmax * dir: 0 behind an
    // opaque surface, the product of (1 - opacity) through translucent ones.
    float transmittance(const Ray& ray, float tmin, float tmax) const;
    // transmittance(rays[i], tmin, tmax[i]) for up to 16 rays at once: one Embree occlusion
    // packet when every surface is opaque and no clip cuts surfaces (the hybrid's shadow rays
    // from a ray's queued volume samples, which are coherent), one by one otherwise.
    static constexpr int kMaxPacket = 16;
    void transmittances(const Ray* rays, float tmin, const float* tmax, int count, float* out) const;
    // Every surface has opacity 1: transmittance is 0 or 1, found by occlusion queries.
    bool all_opaque() const { return m_all_opaque; }

    RTCScene embree_scene() const { return m_scene; }

private:
    bool trace(const Ray& ray, float tmin, float tmax, unsigned mask, SurfaceHit& hit) const;
    bool occluded(const Ray& ray, float tmin, float tmax, unsigned mask) const;
    bool blocked(const Ray& ray, float tmin, float tmax) const;
    void decode(const Ray& ray, float t, unsigned geom, unsigned inst, unsigned prim, const Vec3f& ng, float u, float v,
                SurfaceHit& hit) const;

    std::vector<SurfaceObject> m_objects;
    std::vector<ClipDesc> m_surface_clips;
    bool m_any_unclipped = false;  // objects with clip = false exist (traced in clipped parts too)
    bool m_all_opaque = true;
    RTCScene m_scene = nullptr;
    Bounds3f m_bounds;
};

}  // namespace voxray
