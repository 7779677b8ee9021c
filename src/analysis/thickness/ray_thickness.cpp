// The ray method (wall_probe.h): along the inward normal to where the ray leaves the material.
#include <algorithm>
#include <cmath>

#include "voxray/analysis/iso_field.h"
#include "voxray/analysis/thickness/wall_probe.h"
#include "voxray/surface/mesh_bvh.h"

namespace voxray {

RayThickness ray_thickness(const WallProbe& probe, const Vec3d& p, const Vec3d& n_out) {
    RayThickness out;
    const Vec3d d = -n_out;
    Ray ray;
    ray.origin = Vec3f(p);
    ray.dir = Vec3f(d);
    const Vec3d origin(ray.origin), dir(ray.dir);
    const float tmax = float(probe.search_mm);
    float tmin = float(probe.epsilon_mm);
    MeshHit hit;
    // Hits on triangles facing against the ray are where it enters material (the point's own
    // triangle, a neighbour at a vertex, a facet of the CT's iso-mesh the true surface bulges
    // over): skipped. The first triangle facing along the ray is the far side of the wall.
    bool found = false;
    for (int k = 0; k < 64 && !found; ++k) {
        if (!probe.surface->first_hit(ray, tmin, tmax, hit)) return out;
        if (glm::dot(Vec3d(hit.normal), dir) > 0.0) found = true;
        else tmin = std::max(std::nextafter(hit.t, kInfinity), hit.t + float(probe.epsilon_mm));
    }
    if (!found) return out;
    Vec3d exit = origin + double(hit.t) * dir;
    if (probe.field) {
        // Onto the field's own surface: the crossing nearest the mesh hit, within a voxel (and
        // within half the wall, so a thin wall's near side is never taken for its far side).
        const IsoField& f = *probe.field;
        if (!f.inside_grid(exit)) return out;  // on the caps that close the surface at the grid's edge
        const double reach = std::min(f.geometry().min_spacing(), 0.5 * glm::length(exit - p));
        const std::optional<double> s = f.crossing_along(exit, d, reach);
        if (!s) return out;
        exit += *s * d;
    }
    out.exit = exit;
    out.thickness = glm::length(exit - p);
    return out;
}

}  // namespace voxray
