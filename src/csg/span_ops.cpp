// Interval classification (Roth 1982): walk the ends of both lists in t order, tracking whether
// the line is inside a and inside b; the result starts and stops where op(in_a, in_b) changes.
#include "span_ops.h"

namespace voxray::csg {

namespace {

bool inside(CsgOp op, bool in_a, bool in_b) {
    switch (op) {
    case CsgOp::union_: return in_a || in_b;
    case CsgOp::intersection: return in_a && in_b;
    case CsgOp::difference: return in_a && !in_b;
    }
    return false;
}

}  // namespace

void combine(CsgOp op, const SpanList& a, const SpanList& b, SpanList& out) {
    out.clear();
    size_t ia = 0, ib = 0;                 // next span of each list
    bool in_a = false, in_b = false;
    bool in = false;
    BoundaryHit start;
    // Each list alternates enter, exit; at equal t, exits go first, so that spans sharing an
    // end make a zero gap (closed by clean) rather than a zero overlap.
    while (ia < a.size() || ib < b.size()) {
        const float ta = ia < a.size() ? (in_a ? a[ia].exit.t : a[ia].enter.t) : kInfinity;
        const float tb = ib < b.size() ? (in_b ? b[ib].exit.t : b[ib].enter.t) : kInfinity;
        bool take_a;
        if (ia >= a.size()) take_a = false;
        else if (ib >= b.size()) take_a = true;
        else if (ta != tb) take_a = ta < tb;
        else take_a = in_a || !in_b;  // a's exit first, or both entering/exiting: a first
        BoundaryHit h;
        if (take_a) {
            h = in_a ? a[ia].exit : a[ia].enter;
            if (in_a) ++ia;
            in_a = !in_a;
        } else {
            h = in_b ? b[ib].exit : b[ib].enter;
            if (in_b) ++ib;
            in_b = !in_b;
            if (op == CsgOp::difference) h.normal = -h.normal;
        }
        const bool now = inside(op, in_a, in_b);
        if (now == in) continue;
        if (now) start = h;
        else out.push_back(Span{start, h});
        in = now;
        if (!in && op != CsgOp::union_ && ia >= a.size()) break;  // nothing of a is left
    }
}

// Spans are only moved when an earlier one was merged or dropped: most lists are already clean,
// and copying a span just written (piecewise) onto itself stalls on store forwarding.
void clean(SpanList& s, float eps) {
    size_t n = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        if (n > 0 && s[i].enter.t - s[n - 1].exit.t <= eps) {
            if (s[i].exit.t > s[n - 1].exit.t) s[n - 1].exit = s[i].exit;
        } else {
            if (n != i) s[n] = s[i];
            ++n;
        }
    }
    size_t m = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!(s[i].exit.t - s[i].enter.t > eps)) continue;
        if (m != i) s[m] = s[i];
        ++m;
    }
    while (s.size() > m) s.pop_back();
}

}  // namespace voxray::csg
