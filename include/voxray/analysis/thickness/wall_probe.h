// What the two thickness methods measure against: the closed surface in an Embree BVH and, for a
// CT, the reconstructed field whose iso-surface that mesh approximates -- then every crossing and
// closest point found on the mesh is moved onto the field, so the result is sub-voxel.
//
// The ray method (ray_thickness): from a surface point p along the inward normal -n to the first
// place the ray leaves the material (the first hit on a triangle facing along the ray, so the
// point's own triangle and any grazing self hit are skipped); on a CT that hit is refined on the
// field (IsoField::crossing_along within a voxel of it).
//
// The sphere method (sphere_thickness): the largest ball inside the material that touches p,
// centred on the inward normal (the shrinking ball of Ma, Bae, Choi, Paris & Stoker 2012): from
// the ray's ball (radius half the ray thickness, centre p - r n, touching the ray's exit), take
// the surface point q nearest the centre; while it is nearer than r, shrink to the ball through p
// and q, r = |p - q|^2 / (2 (p - q) . n), until no surface point is inside. Thickness = 2 r.
// A ball limited by a wall that meets p's wall at an opening angle above max_opening_deg (the
// angle between n and the direction from q to the centre: 0 for parallel opposite walls, alpha
// for a wedge of angle alpha, 90 degrees at a box's edge, more than 90 when q lies on p's own
// side -- a convex corner, or a crease between facets of a curved mesh) stops shrinking there
// and keeps its last size: that is an edge of the part, not the far side of a wall, and without
// the stop every convex edge would read zero thickness (Ma et al.'s separation-angle condition).
#pragma once

#include <limits>

#include "voxray/core/math.h"

namespace voxray {

class IsoField;
class MeshBvh;

struct WallProbe {
    const MeshBvh* surface = nullptr;  // closed, outward oriented
    const IsoField* field = nullptr;   // a CT: refine on its iso-surface; nullptr for a mesh
    double search_mm = 1e3;            // the farthest a ray looks for the far side
    double epsilon_mm = 1e-6;          // self-hit margin along the ray
    double max_opening_deg = 60.0;
};

struct RayThickness {
    double thickness = std::numeric_limits<double>::quiet_NaN();  // mm; NaN: no far side found (a CT ray that leaves the grid)
    Vec3d exit{0.0};          // where the ray leaves the material
};

struct SphereThickness {
    double thickness = std::numeric_limits<double>::quiet_NaN();  // mm, the ball's diameter
    Vec3d centre{0.0};
    Vec3d touch{0.0};         // the other point the ball touches (the ray's exit if it never shrank)
    int shrinks = 0;
    bool edge_stop = false;   // stopped at a wall meeting p's at more than max_opening_deg (and at most 90)
    bool own_side_stop = false;  // stopped at a point on p's own side (a convex corner, a crease between
                                 // facets, a CT iso-surface's voxel-scale ripple): the ball is as big as
                                 // the far side allows
};

RayThickness ray_thickness(const WallProbe& probe, const Vec3d& p, const Vec3d& n_out);

// `start_radius`: half the ray thickness (the ball can only be smaller); `start_touch` its exit.
SphereThickness sphere_thickness(const WallProbe& probe, const Vec3d& p, const Vec3d& n_out, double start_radius,
                                 const Vec3d& start_touch);

}  // namespace voxray
