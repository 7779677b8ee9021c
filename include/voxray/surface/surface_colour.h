// The colour of a surface at a hit: its material colour, or, for an object coloured by a
// per-vertex scalar, that scalar interpolated at the hit (Embree's u, v weight the triangle's
// second and third corners) and mapped through the object's colour map there, so band edges
// stay sharp and a NaN corner marks its triangle as no data. Both integrators colour surfaces so.
#pragma once

#include "voxray/surface/surface_scene.h"

namespace voxray {

// `m` and `color_by` are the palette's for this object (colour in the film's space).
inline SurfaceMaterial with_vertex_color(const SurfaceObject& obj, SurfaceMaterial m, const ColorByDesc& color_by,
                                         const SurfaceHit& hit) {
    if (!obj.vertex_scalar) return m;
    const Triangle& tri = obj.mesh->mesh().triangles[hit.primitive];
    const std::vector<float>& s = *obj.vertex_scalar;
    m.color = color_for(color_by, (1.f - hit.u - hit.v) * s[tri.x] + hit.u * s[tri.y] + hit.v * s[tri.z]);
    return m;
}

}  // namespace voxray
