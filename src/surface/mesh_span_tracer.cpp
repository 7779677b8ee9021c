#include "voxray/surface/mesh_span_tracer.h"

#include <string>

#include "voxray/core/error.h"

namespace voxray {

namespace {

BoundaryHit boundary(const MeshHit& h, const Vec3f& dir, bool entering) {
    // Outward relative to the span: against the ray where it enters, along it where it leaves.
    const float side = glm::dot(dir, h.normal);
    const bool flip = entering ? side > 0.f : side < 0.f;
    return BoundaryHit{h.t, flip ? -h.normal : h.normal, 0};
}

}  // namespace

SpanPairing pair_hits(const std::vector<MeshHit>& hits, const Vec3f& dir, std::vector<Span>& out) {
    out.clear();
    // Winding: +1 entering, -1 leaving; consistent if it never goes negative and ends at 0.
    bool consistent = true;
    int winding = 0;
    for (const MeshHit& h : hits) {
        const float side = glm::dot(dir, h.normal);
        if (!(side != 0.f)) { consistent = false; break; }  // grazing or degenerate: no facing
        winding += side < 0.f ? 1 : -1;
        if (winding < 0) { consistent = false; break; }
    }
    if (consistent && winding == 0) {
        winding = 0;
        for (const MeshHit& h : hits) {
            const bool entering = glm::dot(dir, h.normal) < 0.f;
            if (entering) {
                if (winding++ == 0) out.push_back(Span{boundary(h, dir, true), {}});
            } else if (--winding == 0) {
                out.back().exit = boundary(h, dir, false);
            }
        }
        return SpanPairing::winding;
    }
    for (size_t i = 0; i + 1 < hits.size(); i += 2)
        out.push_back(Span{boundary(hits[i], dir, true), boundary(hits[i + 1], dir, false)});
    return SpanPairing::parity;
}

void mesh_spans(const MeshBvh& bvh, const Ray& ray, float tmin, float tmax, std::vector<Span>& out) {
    out.clear();
    if (!(tmin <= tmax)) return;
    Bounds3f box = bvh.bounds();
    if (box.empty()) return;
    // Pad the box so that hits on its faces (a mesh face lying in the bounds plane) stay inside
    // the traced range despite rounding of the slab test.
    const Vec3f ext = box.extent();
    const float pad = 1e-4f * std::max({ext.x, ext.y, ext.z, 1e-3f});
    box.lo -= Vec3f(pad);
    box.hi += Vec3f(pad);
    const Interval line = intersect(box, ray, -kInfinity, kInfinity);
    if (line.empty() || line.t1 < tmin || line.t0 > tmax) return;

    thread_local std::vector<MeshHit> hits;
    thread_local std::vector<Span> spans;
    bvh.all_hits(ray, line.t0, line.t1, hits);
    pair_hits(hits, ray.dir, spans);
    for (const Span& s : spans)
        if (s.exit.t >= tmin && s.enter.t <= tmax) out.push_back(s);
}

MeshOperandTracer::MeshOperandTracer(std::vector<std::shared_ptr<const MeshBvh>> meshes)
    : m_meshes(std::move(meshes)) {
    for (size_t i = 0; i < m_meshes.size(); ++i)
        if (!m_meshes[i]) throw Error("MeshOperandTracer: mesh operand " + std::to_string(i) + " is null");
}

uint32_t MeshOperandTracer::add(std::shared_ptr<const MeshBvh> mesh) {
    if (!mesh) throw Error("MeshOperandTracer: null mesh operand");
    m_meshes.push_back(std::move(mesh));
    return static_cast<uint32_t>(m_meshes.size() - 1);
}

void MeshOperandTracer::spans(uint32_t mesh, const Ray& ray, float tmin, float tmax, SpanList& out) const {
    thread_local std::vector<Span> spans;
    mesh_spans(*m_meshes.at(mesh), ray, tmin, tmax, spans);
    for (const Span& s : spans) out.push_back(s);
}

Bounds3f MeshOperandTracer::bounds(uint32_t mesh) const { return m_meshes.at(mesh)->bounds(); }

}  // namespace voxray
