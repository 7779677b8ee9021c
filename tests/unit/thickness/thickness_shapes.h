// Solids whose wall thickness is known in closed form, as meshes and as sampled signed fields:
// a plate (a flat box), a spherical shell (two icospheres, the inner one facing inward) and a
// wedge (thickness linear in the distance from its apex edge).
#pragma once

#include <cmath>
#include <functional>

#include "../surface/test_meshes.h"
#include "voxray/volume/volume.h"

namespace voxray::test {

// The shell between two concentric icospheres: the outer facing out, the inner facing in (the
// material lies between them).
inline TriangleMesh shell_mesh(const Vec3f& centre, float r_inner, float r_outer, int levels) {
    TriangleMesh out = *icosphere_mesh(centre, r_outer, levels);
    const TriangleMesh inner = *icosphere_mesh(centre, r_inner, levels);
    const uint32_t base = uint32_t(out.positions.size());
    out.positions.insert(out.positions.end(), inner.positions.begin(), inner.positions.end());
    for (const Triangle& t : inner.triangles) out.triangles.push_back(Triangle(t.x + base, t.z + base, t.y + base));
    out.name = "shell";
    return out;
}

// The wedge: apex edge along y at the origin, bottom face z = 0, top face rising at alpha up to
// x = length (height H = length tan(alpha)), then a flat top z = H over `cap` mm and a vertical
// back face (every edge but the apex at least 90 degrees, so the apex is the only thin part);
// 0 <= y <= width. Its cross-section is convex, extruded along y.
inline TriangleMesh wedge_mesh(double length, double width, double alpha, double cap = 5.0) {
    TriangleMesh m;
    m.name = "wedge";
    const float L = float(length), L2 = float(length + cap), W = float(width), H = float(length * std::tan(alpha));
    const Vec3f section[4] = {{0, 0, 0}, {L2, 0, 0}, {L2, 0, H}, {L, 0, H}};
    for (float y : {0.f, W})
        for (const Vec3f& v : section) m.positions.push_back(Vec3f(v.x, y, v.z));
    for (uint32_t i = 0; i < 4; ++i) {  // the four side quads
        const uint32_t j = (i + 1) % 4;
        m.triangles.push_back(Triangle(i, j, j + 4));
        m.triangles.push_back(Triangle(i, j + 4, i + 4));
    }
    for (uint32_t off : {0u, 4u}) {  // the two end caps (convex fans)
        m.triangles.push_back(Triangle(off, off + 1, off + 2));
        m.triangles.push_back(Triangle(off, off + 2, off + 3));
    }
    orient_outward(m, Vec3f(0.6f * L2, 0.5f * W, 0.25f * H));
    return m;
}

// A float volume of `f(world)` (positive inside the material) on an n^3 grid of spacing h from
// origin; its iso-surface at 0 is the solid's boundary.
inline Volume field_volume(const Vec3i& dims, double h, const Vec3d& origin, const std::function<double(const Vec3d&)>& f) {
    GridGeometry g;
    g.dims = dims;
    g.spacing = Vec3d(h);
    g.origin = origin;
    Volume v(g, VoxelType::f32);
    float* d = v.data<float>();
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) d[v.index(i, j, k)] = float(f(g.world_from_index(Vec3d(i, j, k))));
    v.update_range();
    return v;
}

}  // namespace voxray::test
