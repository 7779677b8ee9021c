// Signed distance to a tool part swept along a linear move of the tip from a to b:
//     swept(x) = min over t in [0,1] of  sdf(x - a - t (b - a))
// Each part is convex, so f(t) = sdf(x - a - t d) is convex in t (a convex function of an affine
// map). Outside the swept solid the minimum is its exact distance; inside it is minus the depth
// below the deepest single tool position, exact to first order near the surface (and exact for
// horizontal and vertical moves, below).
//
// Closed forms:
//   horizontal (b.z == a.z): h = x.z - a.z is the same for every t and the profile distance is
//     nondecreasing in rho, so t* minimises rho: the 2-D closest point of x.xy on the segment
//     a.xy-b.xy,  t* = clamp(((x - a).xy . d.xy) / |d.xy|^2, 0, 1).
//   vertical (b.xy == a.xy): the swept solid is the part at the lower end with its profile
//     lengthened upwards by |b.z - a.z|; its exact signed distance (inside too).
//   ball ramps: the ball end mill lies inside C, the points within R of its segment of sphere
//     centres; C swept along d is the set within R of a parallelogram, so min_t f >= dist(x,
//     parallelogram) - R, attained at the parallelogram's closest t* whenever f(t*) equals it
//     (everywhere but near the flat top of the flutes). That certificate is checked; else:
//   flat and bull-nose ramps: in the move's frame the point traces a line past the tool, and the
//     minimiser is at one of few places, each found in closed form and taken only with a
//     certificate (f convex: a subgradient 0 there, or pointing on at an end): the lower end on
//     the bottom face; the axis's nearest approach on the straight side; for a flat end inside,
//     the kink where the side meets the bottom (a quadratic; both faces bound f from below); in
//     the corner zone the distance between that line and the corner circle (radius R - r at
//     height r; a flat end's rim), by Newton from where the line crosses its cylinder, certified
//     by the tangent bound f >= f(t0) + f'(t0) (t - t0) to kSweptTolerance. Else (a few per cent
//     of the voxels, near the top of the flutes, or where Newton does not settle in 4 steps):
//   ramps, the general minimiser: f'(t) = g . (-d) with g the 3-D gradient of the part's distance (profile_distance)
//     is nondecreasing. Once f'(0) < 0 < f'(1), the tangents at the ends of the bracket bound
//     f from below where they cross (convexity); the next point is that crossing (a
//     cutting-plane step, with bisection when the bracket shrinks too little), until the best
//     value is within kSweptTolerance of the bound or the bracket is shorter than
//     kSweptTolerance / |d| (f is |d|-Lipschitz in t). The value returned is f at some t: never
//     below the true minimum and at most kSweptTolerance above it.
#pragma once

#include "voxray/mill/cutting/tool.h"

namespace voxray::mill {

constexpr double kSweptTolerance = 1e-6;  // mm, for ramps

// One profile swept along a->b.
double swept_profile_sdf(const Profile& profile, const Vec3d& a, const Vec3d& b, const Vec3d& x);

// The cutting part (flutes) swept along a->b: what the move removes.
inline double swept_sdf(const Tool& tool, const Vec3d& a, const Vec3d& b, const Vec3d& x) {
    return swept_profile_sdf(tool.cutter(), a, b, x);
}

// The shank and, if any, the holder swept along a->b (the union: the min of both): what must not
// touch material.
double swept_body_sdf(const Tool& tool, const Vec3d& a, const Vec3d& b, const Vec3d& x);

}  // namespace voxray::mill
