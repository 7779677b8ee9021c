// Where a ray is inside a solid: sorted, disjoint spans [enter.t, exit.t] along the ray's line,
// each end carrying the solid's outward unit normal there (world space) and the leaf operand
// whose surface it is. Ray-CSG works on these lists (interval classification, seed 003 §4.13):
// each primitive gives its spans, the boolean operations merge them.
#pragma once

#include <cstdint>

#include "voxray/core/math.h"

namespace voxray {

struct BoundaryHit {
    float t = kInfinity;
    Vec3f normal{0.f};        // outward from the solid, unit length (0 at an infinite end)
    uint32_t operand = 0;     // leaf index in the CSG tree (depth-first order)
};

struct Span {
    BoundaryHit enter;        // enter.t may be -inf (the line starts inside, e.g. a half-space)
    BoundaryHit exit;         // exit.t may be +inf
};

}  // namespace voxray
