// Where a swept tool part can be, row by row: the scan bounds of Stock::cut and
// Stock::collision. Internal to src/mill/cutting.
#pragma once

#include "voxray/mill/cutting/tool.h"

namespace voxray::mill {

struct RowSpan {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -std::numeric_limits<double>::infinity();
    bool empty() const { return !(x0 <= x1); }
};

// The voxels i in [lo, hi] whose centres origin_x + i h lie in the span (i0 > i1 when none).
inline void span_indices(const RowSpan& span, double origin_x, double h, int lo, int hi, int& i0, int& i1) {
    i0 = std::max(lo, int(std::max(std::ceil((span.x0 - origin_x) / h), double(lo) - 1.0)));
    i1 = std::min(hi, int(std::min(std::floor((span.x1 - origin_x) / h), double(hi) + 1.0)));
}

// Along a row the swept distance is 1-Lipschitz: s known at voxel i bounds it at voxel at > i
// to [s - (at - i) h, s + (at - i) h], so one evaluation can decide the voxels after it.
struct RowBound {
    bool known = false;
    int i = 0;
    double s = 0.0;
    bool at_least(int at, double h, double level) const { return known && s - h * (at - i) >= level; }
    bool at_most(int at, double h, double level) const { return known && s + h * (at - i) <= level; }
    void set(int at, double value) { known = true, i = at, s = value; }
};

// The world-x interval of the row (y, z) inside the bounding cylinder of `part` widened by pad
// (radius part.radius + pad, heights [h0 - pad, h1 + pad] above the tip) swept from tip a to b.
// The tip heights that reach the row give t in [t0, t1]; the row meets the union of discs of
// radius rho about the sub-segment a.xy + t d.xy, a 2-D capsule, whose intersection with the
// line y = const is the hull of its intersections with the end discs and the rectangle between.
RowSpan sweep_row_span(const Profile& part, const Vec3d& a, const Vec3d& b, double pad, double y, double z);

// The world box of the same widened swept cylinder.
void sweep_bounds(const Profile& part, const Vec3d& a, const Vec3d& b, double pad, Vec3d& lo, Vec3d& hi);

}  // namespace voxray::mill
