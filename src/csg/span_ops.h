// Boolean combination of span lists and the epsilon clean-up that keeps rounding slivers out of
// the result (docs/csg.md, "Coincident faces").
#pragma once

#include "voxray/csg/csg_tree.h"
#include "voxray/csg/span_list.h"

namespace voxray::csg {

// out = a op b; both inputs sorted and disjoint; out is cleared first. For a difference every
// end taken from b is a boundary of the result with its normal flipped.
void combine(CsgOp op, const SpanList& a, const SpanList& b, SpanList& out);

// In place: a gap of at most eps between two spans is closed (an internal face of a union),
// then a span of at most eps is dropped (a sliver, or a tangent line's touch).
void clean(SpanList& s, float eps);

}  // namespace voxray::csg
