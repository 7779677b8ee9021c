// The sphere method (wall_probe.h): the shrinking ball of Ma et al. 2012, started from the ray's
// ball, with closest points on the mesh (Embree point queries) moved onto the CT's field.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "voxray/analysis/iso_field.h"
#include "voxray/analysis/thickness/wall_probe.h"
#include "voxray/surface/mesh_bvh.h"

namespace voxray {

SphereThickness sphere_thickness(const WallProbe& probe, const Vec3d& p, const Vec3d& n, double start_radius,
                                 const Vec3d& start_touch) {
    SphereThickness out;
    if (!(start_radius > 0) || !std::isfinite(start_radius)) return out;
    const double cos_max_opening = std::cos(probe.max_opening_deg * M_PI / 180.0);
    // A CT's iso-mesh lies within a small fraction of a voxel of the field's surface: look a
    // little beyond the ball so a field point just inside it is not missed behind a facet.
    const double slack = probe.field ? 0.05 * probe.field->geometry().min_spacing() : 0.0;
    const double h = probe.field ? probe.field->geometry().min_spacing() : 0.0;
    // A surface point this close to p is p itself: on a CT, Newton leaves the field's points
    // within about 1e-4 voxel of the surface, so a mesh point near p projects back onto p.
    const double tiny = probe.field ? 0.02 * h : std::max(probe.epsilon_mm, 1e-12);
    const double field_slack = probe.field ? 1e-4 * h : 0.0;
    double r = start_radius;
    Vec3d touch = start_touch;
    for (int it = 0; it < 100; ++it) {
        const Vec3d c = p - r * n;
        ClosestPoint cp;
        if (!probe.surface->closest_point(Vec3f(c), float(r + slack), cp)) break;  // nothing inside the ball
        Vec3d q(cp.point);
        if (probe.field) {
            if (auto on = probe.field->project(q, h)) q = *on;
        }
        const double dq = glm::length(q - c);
        // On the ball or outside it, to the precision of the query (float coordinates): the ball
        // is inscribed.
        const double resolution = 4.0 * double(FLT_EPSILON) * (std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)}) + r);
        if (dq >= r - std::max({1e-7 * r, resolution, field_slack})) break;
        const Vec3d pq = p - q;
        const double len2 = glm::dot(pq, pq), along = glm::dot(pq, n);
        if (len2 <= tiny * tiny || !(along > 0)) break;  // q is p itself (to rounding)
        // The wall the ball runs into, seen from its centre: opposite p's wall, or an edge.
        const double cos_opening = dq > 0 ? glm::dot(n, (c - q) / dq) : 1.0;
        if (cos_opening < cos_max_opening) {
            (cos_opening > 0 ? out.edge_stop : out.own_side_stop) = true;
            break;
        }
        const double r_new = len2 / (2.0 * along);
        if (!(r_new < r) || !(r_new > 0)) break;
        const bool converged = r - r_new <= 1e-7 * r;
        r = r_new;
        touch = q;
        ++out.shrinks;
        if (converged) break;
    }
    out.thickness = 2.0 * r;
    out.centre = p - r * n;
    out.touch = touch;
    return out;
}

}  // namespace voxray
