#include "voxray/surface/surface_scene.h"

#include <algorithm>

#include "voxray/surface/embree_device.h"

namespace voxray {

namespace {

constexpr unsigned kMaskClipped = 1u;    // surfaces the scene's clips cut
constexpr unsigned kMaskUnclipped = 2u;  // surfaces with clip = false

unsigned object_mask(const SurfaceObject& o) { return o.clip ? kMaskClipped : kMaskUnclipped; }

// Intersects every interval in `in` with the pieces [a, b] of one clip's kept set.
void keep_only(ClipIntervals& in, const Interval* pieces, int n) {
    ClipIntervals out;
    for (int i = 0; i < in.count; ++i)
        for (int k = 0; k < n; ++k) {
            const Interval iv{std::max(in.kept[i].t0, pieces[k].t0), std::min(in.kept[i].t1, pieces[k].t1)};
            if (!iv.empty() && out.count < ClipIntervals::kMax) out.kept[out.count++] = iv;
        }
    in = out;
}

// --- CSG solids as Embree user geometry -------------------------------------------------------

struct CsgUserData {
    const CsgSolid* solid;
    unsigned mask;
};

void csg_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* data = static_cast<const CsgUserData*>(args->geometryUserPtr);
    const Bounds3f b = data->solid->bounds();
    RTCBounds* out = args->bounds_o;
    out->lower_x = b.lo.x; out->lower_y = b.lo.y; out->lower_z = b.lo.z;
    out->upper_x = b.hi.x; out->upper_y = b.hi.y; out->upper_z = b.hi.z;
}

template <bool Occlusion, class Args>
void csg_query(const Args* args) {
    const auto* data = static_cast<const CsgUserData*>(args->geometryUserPtr);
    const unsigned N = args->N;
    RTCRayN* rays;
    RTCHitN* hits = nullptr;
    if constexpr (Occlusion) {
        rays = args->ray;
    } else {
        rays = RTCRayHitN_RayN(args->rayhit, N);
        hits = RTCRayHitN_HitN(args->rayhit, N);
    }
    for (unsigned i = 0; i < N; ++i) {
        if (!args->valid[i]) continue;
        if ((RTCRayN_mask(rays, N, i) & data->mask) == 0) continue;
        const Ray ray{Vec3f(RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i)),
                      Vec3f(RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i))};
        float& tfar = RTCRayN_tfar(rays, N, i);
        // Embree's tnear is inclusive; first_boundary's tmin is exclusive, so step just below it.
        const float tmin = next_below(RTCRayN_tnear(rays, N, i));
        if constexpr (Occlusion) {
            if (data->solid->any_boundary(ray, tmin, tfar)) tfar = -kInfinity;
        } else {
            BoundaryHit b;
            if (!data->solid->first_boundary(ray, tmin, tfar, b)) continue;
            tfar = b.t;
            RTCHitN_Ng_x(hits, N, i) = b.normal.x;
            RTCHitN_Ng_y(hits, N, i) = b.normal.y;
            RTCHitN_Ng_z(hits, N, i) = b.normal.z;
            RTCHitN_u(hits, N, i) = 0.f;
            RTCHitN_v(hits, N, i) = 0.f;
            RTCHitN_primID(hits, N, i) = b.operand;
            RTCHitN_geomID(hits, N, i) = args->geomID;
            RTCHitN_instID(hits, N, i, 0) = args->context->instID[0];
        }
    }
}

void csg_intersect(const RTCIntersectFunctionNArguments* args) { csg_query<false>(args); }
void csg_occluded(const RTCOccludedFunctionNArguments* args) { csg_query<true>(args); }

}  // namespace

ClipIntervals kept_intervals(const std::vector<ClipDesc>& clips, const Ray& ray, float tmin, float tmax, bool surfaces) {
    ClipIntervals out;
    out.kept[0] = Interval{tmin, tmax};
    out.count = tmin <= tmax ? 1 : 0;
    for (const ClipDesc& c : clips) {
        if (surfaces ? !c.surfaces : !c.volumes) continue;
        Interval pieces[2];
        int n = 0;
        if (c.shape == ClipShape::plane) {
            const float dist = glm::dot(c.normal, ray.origin - c.point);
            const float denom = glm::dot(c.normal, ray.dir);
            if (denom == 0.f) {
                if (dist <= 0.f) pieces[n++] = Interval{-kInfinity, kInfinity};
            } else {
                const float t = -dist / denom;
                pieces[n++] = denom > 0.f ? Interval{-kInfinity, t} : Interval{t, kInfinity};
            }
        } else {
            const Interval box = intersect(c.box, ray, -kInfinity, kInfinity);
            if (c.keep_inside) {
                if (!box.empty()) pieces[n++] = box;
            } else if (box.empty()) {
                pieces[n++] = Interval{-kInfinity, kInfinity};
            } else {
                pieces[n++] = Interval{-kInfinity, box.t0};
                pieces[n++] = Interval{box.t1, kInfinity};
            }
        }
        keep_only(out, pieces, n);
        if (out.count == 0) break;
    }
    return out;
}

SurfaceScene::SurfaceScene(std::vector<SurfaceObject> objects, std::vector<ClipDesc> clips)
    : m_objects(std::move(objects)) {
    for (const ClipDesc& c : clips)
        if (c.surfaces) m_surface_clips.push_back(c);
    RTCDevice device = embree_device();
    m_scene = rtcNewScene(device);
    rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_ROBUST);
    for (size_t i = 0; i < m_objects.size(); ++i) {
        SurfaceObject& o = m_objects[i];
        m_any_unclipped |= !o.clip;
        m_all_opaque &= o.material.opacity >= 1.f;
        RTCGeometry g;
        if (o.mesh) {
            g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
            rtcSetGeometryInstancedScene(g, o.mesh->scene());
            const glm::mat4 m(o.world_from_object);
            rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &m[0][0]);
            o.normal_to_world = glm::mat3(glm::transpose(glm::inverse(Mat3d(o.world_from_object))));
        } else {
            g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
            // Owned by the scene object list: the pointer is stable (no reallocation after this).
            auto* data = new CsgUserData{o.solid.get(), object_mask(o)};
            rtcSetGeometryUserPrimitiveCount(g, 1);
            rtcSetGeometryUserData(g, data);
            rtcSetGeometryBoundsFunction(g, csg_bounds, nullptr);
            rtcSetGeometryIntersectFunction(g, csg_intersect);
            rtcSetGeometryOccludedFunction(g, csg_occluded);
        }
        rtcSetGeometryMask(g, object_mask(o));
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(m_scene, g, unsigned(i));
        rtcReleaseGeometry(g);
        m_bounds.expand(o.bounds.lo);
        m_bounds.expand(o.bounds.hi);
    }
    rtcCommitScene(m_scene);
    check_embree("building the surface scene");
}

SurfaceScene::~SurfaceScene() {
    if (!m_scene) return;
    for (size_t i = 0; i < m_objects.size(); ++i)
        if (m_objects[i].solid) delete static_cast<CsgUserData*>(rtcGetGeometryUserData(rtcGetGeometry(m_scene, unsigned(i))));
    rtcReleaseScene(m_scene);
}

SurfaceScene::SurfaceScene(SurfaceScene&& o) noexcept { *this = std::move(o); }

SurfaceScene& SurfaceScene::operator=(SurfaceScene&& o) noexcept {
    if (this != &o) {
        this->~SurfaceScene();
        m_objects = std::move(o.m_objects);
        m_surface_clips = std::move(o.m_surface_clips);
        m_any_unclipped = o.m_any_unclipped;
        m_all_opaque = o.m_all_opaque;
        m_scene = o.m_scene;
        m_bounds = o.m_bounds;
        o.m_scene = nullptr;
        o.m_objects.clear();
    }
    return *this;
}

// Fills a hit from Embree's answer: which object, the outward normal in world space.
void SurfaceScene::decode(const Ray& ray, float t, unsigned geom, unsigned inst, unsigned prim, const Vec3f& ng,
                          float u, float v, SurfaceHit& hit) const {
    const bool instance = inst != RTC_INVALID_GEOMETRY_ID;
    hit.object = instance ? inst : geom;
    hit.primitive = prim;
    hit.t = t;
    hit.u = u;
    hit.v = v;
    const SurfaceObject& o = m_objects[hit.object];
    if (instance) {
        // The winding gives the outward normal (Embree's Ng uses the opposite convention).
        const TriangleMesh& mesh = o.mesh->mesh();
        const Triangle& tri = mesh.triangles[prim];
        const Vec3f& a = mesh.positions[tri.x];
        const Vec3f n = glm::cross(mesh.positions[tri.y] - a, mesh.positions[tri.z] - a);
        const Vec3f w = o.normal_to_world * n;
        const float len = glm::length(w);
        hit.normal = len > 0.f ? w / len : -ray.dir;
    } else {
        hit.normal = ng;
    }
}

void SurfaceScene::first_hits(const Ray* rays, int count, SurfaceHit* hits, bool* found) const {
    if (!m_scene) {
        for (int i = 0; i < count; ++i) found[i] = false;
        return;
    }
    if (!m_surface_clips.empty() || count < 4) {
        for (int i = 0; i < count; ++i) found[i] = next_hit(rays[i], 0.f, kInfinity, hits[i]);
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        valid[i] = i < count ? -1 : 0;
        const Ray& r = rays[i < count ? i : 0];
        rh.ray.org_x[i] = r.origin.x; rh.ray.org_y[i] = r.origin.y; rh.ray.org_z[i] = r.origin.z;
        rh.ray.dir_x[i] = r.dir.x; rh.ray.dir_y[i] = r.dir.y; rh.ray.dir_z[i] = r.dir.z;
        rh.ray.tnear[i] = 0.f;
        rh.ray.tfar[i] = kInfinity;
        rh.ray.mask[i] = kMaskClipped | kMaskUnclipped;
        rh.ray.flags[i] = 0;
        rh.ray.time[i] = 0.f;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, m_scene, &ctx, &rh);
    for (int i = 0; i < count; ++i) {
        found[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        if (found[i])
            decode(rays[i], rh.ray.tfar[i], rh.hit.geomID[i], rh.hit.instID[0][i], rh.hit.primID[i],
                   Vec3f(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]), rh.hit.u[i], rh.hit.v[i], hits[i]);
    }
}

bool SurfaceScene::trace(const Ray& ray, float tmin, float tmax, unsigned mask, SurfaceHit& hit) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x; rh.ray.org_y = ray.origin.y; rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.dir.x; rh.ray.dir_y = ray.dir.y; rh.ray.dir_z = ray.dir.z;
    rh.ray.tnear = std::max(tmin, 0.f);
    rh.ray.tfar = tmax;
    rh.ray.mask = mask;
    rh.ray.flags = 0;
    rh.ray.time = 0.f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    if (rh.ray.tnear > rh.ray.tfar) return false;
    rtcIntersect1(m_scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    decode(ray, rh.ray.tfar, rh.hit.geomID, rh.hit.instID[0], rh.hit.primID, Vec3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z),
           rh.hit.u, rh.hit.v, hit);
    return true;
}

bool SurfaceScene::next_hit(const Ray& ray, float tmin, float tmax, SurfaceHit& hit) const {
    if (!m_scene) return false;
    bool found = false;
    if (m_surface_clips.empty()) return trace(ray, tmin, tmax, kMaskClipped | kMaskUnclipped, hit);
    if (m_any_unclipped) found = trace(ray, tmin, tmax, kMaskUnclipped, hit);
    const ClipIntervals kept = kept_intervals(m_surface_clips, ray, tmin, tmax, true);
    for (int i = 0; i < kept.count; ++i) {
        if (found && kept.kept[i].t0 > hit.t) break;
        SurfaceHit h;
        if (trace(ray, kept.kept[i].t0, found ? std::min(hit.t, kept.kept[i].t1) : kept.kept[i].t1, kMaskClipped, h)) {
            hit = h;
            found = true;
            break;  // intervals are in t order: the first hit is the nearest
        }
    }
    return found;
}

bool SurfaceScene::occluded(const Ray& ray, float tmin, float tmax, unsigned mask) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = ray.origin.x; r.org_y = ray.origin.y; r.org_z = ray.origin.z;
    r.dir_x = ray.dir.x; r.dir_y = ray.dir.y; r.dir_z = ray.dir.z;
    r.tnear = std::max(tmin, 0.f);
    r.tfar = tmax;
    r.mask = mask;
    r.flags = 0;
    r.time = 0.f;
    if (r.tnear > r.tfar) return false;
    rtcOccluded1(m_scene, &ctx, &r);
    return r.tfar < 0.f;  // Embree sets -inf on a hit
}

// Whether next_hit(ray, tmin, tmax) would find a hit: the same intervals and masks, any hit.
bool SurfaceScene::blocked(const Ray& ray, float tmin, float tmax) const {
    if (!m_scene) return false;
    if (m_surface_clips.empty()) return occluded(ray, tmin, tmax, kMaskClipped | kMaskUnclipped);
    if (m_any_unclipped && occluded(ray, tmin, tmax, kMaskUnclipped)) return true;
    const ClipIntervals kept = kept_intervals(m_surface_clips, ray, tmin, tmax, true);
    for (int i = 0; i < kept.count; ++i)
        if (occluded(ray, kept.kept[i].t0, kept.kept[i].t1, kMaskClipped)) return true;
    return false;
}

float SurfaceScene::transmittance(const Ray& ray, float tmin, float tmax) const {
    // Opaque surfaces only: any hit stops the light, and an occlusion query finds one sooner.
    if (m_all_opaque) return blocked(ray, tmin, tmax) ? 0.f : 1.f;
    float transmitted = 1.f;
    float t = tmin;
    SurfaceHit hit;
    // Translucent surfaces are crossed one by one; the offset steps past the surface just hit
    // (relative to the distance travelled, so it holds at any scene scale).
    while (transmitted > 1e-3f && next_hit(ray, t, tmax, hit)) {
        const float opacity = m_objects[hit.object].material.opacity;
        if (opacity >= 1.f) return 0.f;
        transmitted *= 1.f - opacity;
        t = hit.t + std::max(1e-4f, 1e-6f * std::abs(hit.t));
    }
    return transmitted;
}

void SurfaceScene::transmittances(const Ray* rays, float tmin, const float* tmax, int count, float* out) const {
    if (!m_scene) {
        for (int i = 0; i < count; ++i) out[i] = 1.f;
        return;
    }
    if (!m_all_opaque || !m_surface_clips.empty() || count < 4) {
        for (int i = 0; i < count; ++i) out[i] = transmittance(rays[i], tmin, tmax[i]);
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    // Not RTC_INTERSECT_CONTEXT_FLAG_COHERENT, though the rays are: with it, Embree 3.13's
    // occlusion packets never return on scenes/cranium-hybrid.toml (finite data in every lane,
    // finite tfar too); without it they do (the cause of the earlier attempt's hang).
    alignas(64) RTCRay16 r;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        // Unused lanes carry a copy of lane 0 (finite data), masked off.
        const int src = i < count ? i : 0;
        const Ray& ray = rays[src];
        r.org_x[i] = ray.origin.x; r.org_y[i] = ray.origin.y; r.org_z[i] = ray.origin.z;
        r.dir_x[i] = ray.dir.x; r.dir_y[i] = ray.dir.y; r.dir_z[i] = ray.dir.z;
        r.tnear[i] = std::max(tmin, 0.f);
        r.tfar[i] = tmax[src];
        r.mask[i] = kMaskClipped | kMaskUnclipped;
        r.flags[i] = 0;
        r.time[i] = 0.f;
        r.id[i] = unsigned(i);
        valid[i] = i < count && r.tnear[i] <= r.tfar[i] ? -1 : 0;
    }
    rtcOccluded16(valid, m_scene, &ctx, &r);
    for (int i = 0; i < count; ++i) out[i] = valid[i] && r.tfar[i] < 0.f ? 0.f : 1.f;  // Embree sets -inf on a hit
}

}  // namespace voxray
