// MeshBvh: one triangle mesh in its own Embree 3 scene (embree/embree v3.13.5
// tutorials/minimal, tutorials/closest_point). Lifecycle: geometry, shared buffers, commit,
// attach, release; robust scene with high build quality, so rays through shared edges and
// vertices never fall through a crack (they may report both triangles; all_hits merges those).
#include "voxray/surface/mesh_bvh.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "voxray/core/error.h"
#include "voxray/surface/embree_device.h"

namespace voxray {

namespace {

constexpr float kMergeTolerance = 1e-6f;  // all_hits: same crossing if |dt| <= this x scene scale

// Embree reads buffer elements with 16-byte loads (rtcSetSharedGeometryBuffer: "the last element
// must be readable using 16-byte SSE load instructions"), so the last 12-byte Vec3f or Triangle
// must be followed by 4 readable bytes. A vector whose capacity holds at least one more element
// provides them inside its own allocation: share it (readers may reserve size + 1 to get this).
// Otherwise (capacity == size, e.g. after shrink_to_fit) Embree allocates a padded buffer that
// the geometry owns, and we copy into it; the mesh itself is never touched.
template <class T>
void set_buffer(RTCGeometry geom, RTCBufferType type, RTCFormat format, const std::vector<T>& data) {
    if (data.capacity() > data.size()) {
        rtcSetSharedGeometryBuffer(geom, type, 0, format, data.data(), 0, sizeof(T), data.size());
    } else {
        void* dst = rtcSetNewGeometryBuffer(geom, type, 0, format, sizeof(T), data.size());
        if (!dst) check_embree("allocating a geometry buffer");
        std::memcpy(dst, data.data(), data.size() * sizeof(T));
    }
}

// The triangle's geometric normal in voxray's convention: cross(v1 - v0, v2 - v0), which points
// outward for triangles wound counter-clockwise seen from outside. Computed here rather than read
// from Embree's Ng (unnormalized; its documented orientation has varied between versions; with
// 3.13.5 it agrees, pinned by the test MeshBvh.EmbreeNgAgreesWithOurNormal).
Vec3f triangle_normal(const TriangleMesh& mesh, uint32_t prim) {
    const Triangle& tri = mesh.triangles[prim];
    const Vec3f& a = mesh.positions[tri.x];
    const Vec3f& b = mesh.positions[tri.y];
    const Vec3f& c = mesh.positions[tri.z];
    const Vec3f n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    return len > 0.f ? n / len : Vec3f(0.f);
}

// Embree wants tnear >= 0: a query that starts at a negative t moves the origin back to t = tmin
// and shifts the answer by tmin again.
struct ShiftedRay {
    RTCRayHit rh;
    float shift;
};

ShiftedRay make_ray(const Ray& ray, float tmin, float tmax) {
    ShiftedRay s;
    std::memset(&s.rh, 0, sizeof(s.rh));
    s.shift = tmin < 0.f ? tmin : 0.f;
    const Vec3f o = ray.origin + s.shift * ray.dir;
    s.rh.ray.org_x = o.x;
    s.rh.ray.org_y = o.y;
    s.rh.ray.org_z = o.z;
    s.rh.ray.dir_x = ray.dir.x;
    s.rh.ray.dir_y = ray.dir.y;
    s.rh.ray.dir_z = ray.dir.z;
    s.rh.ray.tnear = tmin - s.shift;
    s.rh.ray.tfar = tmax - s.shift;  // inf - finite stays inf
    s.rh.ray.mask = 0xFFFFFFFFu;
    s.rh.ray.flags = 0;
    s.rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    s.rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    s.rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return s;
}

// all_hits: the intersect context carries the collector; the context filter records every
// candidate hit and rejects it, so one traversal visits every triangle the ray crosses.
struct CollectContext {
    RTCIntersectContext context;  // first member: Embree hands back a pointer to it
    const TriangleMesh* mesh;
    float shift;
    std::vector<MeshHit>* out;
};

void collect_filter(const RTCFilterFunctionNArguments* args) {
    const CollectContext* cc = reinterpret_cast<const CollectContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        MeshHit h;
        h.t = RTCRayN_tfar(args->ray, args->N, i) + cc->shift;
        h.triangle = RTCHitN_primID(args->hit, args->N, i);
        h.normal = triangle_normal(*cc->mesh, h.triangle);
        cc->out->push_back(h);
        args->valid[i] = 0;  // reject: traversal continues, tfar is not shortened
    }
}

// Ericson, Real-Time Collision Detection §5.1.5: the closest point of triangle abc to p, by
// Voronoi regions (vertices, edges, face), exact for degenerate triangles too.
Vec3f closest_on_triangle(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
    const Vec3f ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.f && d2 <= 0.f) return a;
    const Vec3f bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.f && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) {
        const float v = d1 / (d1 - d3);
        return a + v * ab;
    }
    const Vec3f cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.f && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) {
        const float w = d2 / (d2 - d6);
        return a + w * ac;
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + w * (c - b);
    }
    const float denom = 1.f / (va + vb + vc);
    if (!std::isfinite(denom)) return a;  // zero-area triangle whose regions all failed: a vertex
    const float v = vb * denom, w = vc * denom;
    return a + ab * v + ac * w;
}

struct ClosestQuery {
    const TriangleMesh* mesh;
    ClosestPoint best;
    bool found = false;
};

bool closest_callback(RTCPointQueryFunctionArguments* args) {
    ClosestQuery* q = static_cast<ClosestQuery*>(args->userPtr);
    const Triangle& tri = q->mesh->triangles[args->primID];
    const Vec3f p(args->query->x, args->query->y, args->query->z);
    const Vec3f c = closest_on_triangle(p, q->mesh->positions[tri.x], q->mesh->positions[tri.y],
                                        q->mesh->positions[tri.z]);
    const float d = glm::length(p - c);
    if (d <= args->query->radius && (!q->found || d < q->best.distance)) {
        q->best.point = c;
        q->best.distance = d;
        q->best.triangle = args->primID;
        q->found = true;
        args->query->radius = d;  // shrink the search
        return true;
    }
    return false;
}

}  // namespace

MeshBvh::MeshBvh(std::shared_ptr<const TriangleMesh> mesh, BvhQuality quality) : m_mesh(std::move(mesh)) {
    if (!m_mesh) throw Error("MeshBvh: null mesh");
    const TriangleMesh& m = *m_mesh;
    m_bounds = m.bounds();
    RTCDevice device = embree_device();

    m_scene = rtcNewScene(device);
    rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    const RTCBuildQuality q = quality == BvhQuality::high ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
    rtcSetSceneBuildQuality(m_scene, q);

    if (!m.triangles.empty()) {
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetGeometryBuildQuality(geom, q);
        set_buffer(geom, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_FLOAT3, m.positions);
        static_assert(sizeof(Triangle) == 3 * sizeof(uint32_t) && sizeof(Vec3f) == 3 * sizeof(float));
        set_buffer(geom, RTC_BUFFER_TYPE_INDEX, RTC_FORMAT_UINT3, m.triangles);
        rtcCommitGeometry(geom);
        rtcAttachGeometry(m_scene, geom);
        rtcReleaseGeometry(geom);
    }
    rtcCommitScene(m_scene);
    try {
        check_embree(("building the BVH of " + (m.name.empty() ? std::string("a mesh") : m.name)).c_str());
    } catch (...) {
        rtcReleaseScene(m_scene);
        m_scene = nullptr;
        throw;
    }
}

MeshBvh::~MeshBvh() {
    if (m_scene) rtcReleaseScene(m_scene);
}

bool MeshBvh::first_hit(const Ray& ray, float tmin, float tmax, MeshHit& hit) const {
    if (!(tmin <= tmax) || m_mesh->triangles.empty()) return false;
    ShiftedRay s = make_ray(ray, tmin, tmax);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(m_scene, &context, &s.rh);
    if (s.rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = s.rh.ray.tfar + s.shift;
    hit.triangle = s.rh.hit.primID;
    hit.normal = triangle_normal(*m_mesh, hit.triangle);
    return true;
}

void MeshBvh::all_hits(const Ray& ray, float tmin, float tmax, std::vector<MeshHit>& out) const {
    out.clear();
    if (!(tmin <= tmax) || m_mesh->triangles.empty()) return;
    ShiftedRay s = make_ray(ray, tmin, tmax);
    CollectContext cc;
    rtcInitIntersectContext(&cc.context);
    cc.context.filter = collect_filter;
    cc.mesh = m_mesh.get();
    cc.shift = s.shift;
    cc.out = &out;
    rtcIntersect1(m_scene, &cc.context, &s.rh);

    // Shifting back can push a hit a rounding step outside [tmin, tmax]; clamp, never drop.
    for (MeshHit& h : out) h.t = std::clamp(h.t, tmin, tmax);
    std::sort(out.begin(), out.end(), [](const MeshHit& a, const MeshHit& b) {
        return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
    });

    // Shared edges and vertices: a ray through an edge or vertex reports every triangle there,
    // at (nearly) the same t. The rule: hits closer than kMergeTolerance relative to the scale
    // that face the same way along the ray (same sign of dot(dir, normal)) are ONE crossing; the
    // lowest triangle index stays. Hits at the same t facing opposite ways (a ray grazing a
    // silhouette edge or vertex, touching the surface from outside) both stay: they form an
    // empty enter/exit pair, which keeps parity right.
    const Vec3f ext = m_bounds.extent();
    const float scale = std::max({ext.x, ext.y, ext.z, std::abs(tmin) < kInfinity ? std::abs(tmin) : 0.f,
                                  std::abs(tmax) < kInfinity ? std::abs(tmax) : 0.f, 1e-6f});
    const float tol = kMergeTolerance * scale;
    size_t w = 0;
    for (size_t r = 0; r < out.size(); ++r) {
        const float side = glm::dot(ray.dir, out[r].normal);
        bool dup = false;
        // Compare with the kept hits at the same t (there are few: at most the vertex valence).
        for (size_t k = w; k-- > 0 && out[r].t - out[k].t <= tol;) {
            const float kside = glm::dot(ray.dir, out[k].normal);
            if ((side > 0.f) == (kside > 0.f) && (side < 0.f) == (kside < 0.f)) {
                dup = true;
                break;
            }
        }
        if (!dup) out[w++] = out[r];
    }
    out.resize(w);
}

bool MeshBvh::closest_point(const Vec3f& p, float max_distance, ClosestPoint& out) const {
    if (m_mesh->triangles.empty() || !(max_distance >= 0.f)) return false;
    RTCPointQuery query;
    query.x = p.x;
    query.y = p.y;
    query.z = p.z;
    query.time = 0.f;
    query.radius = max_distance;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    ClosestQuery q;
    q.mesh = m_mesh.get();
    rtcPointQuery(m_scene, &query, &context, closest_callback, &q);
    if (!q.found) return false;
    out = q.best;
    return true;
}

}  // namespace voxray
