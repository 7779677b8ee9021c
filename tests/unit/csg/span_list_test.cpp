// SpanList: inline storage for short lists, the heap for long ones, with the same behaviour; and
// a CSG query whose lists outgrow the inline storage at every level.
#include <gtest/gtest.h>

#include "csg_test_util.h"

using namespace voxray;
using namespace voxray::csg_test;

namespace {

Span span_at(float t) { return Span{BoundaryHit{t, Vec3f(-1.f, 0.f, 0.f), uint32_t(t)}, BoundaryHit{t + 0.5f, Vec3f(1.f, 0.f, 0.f), uint32_t(t)}}; }

void expect_spans_at(const SpanList& s, size_t n) {
    ASSERT_EQ(s.size(), n);
    for (size_t i = 0; i < n; ++i) {
        EXPECT_EQ(s[i].enter.t, float(i));
        EXPECT_EQ(s[i].exit.t, float(i) + 0.5f);
        EXPECT_EQ(s[i].enter.operand, uint32_t(i));
    }
}

}  // namespace

TEST(SpanList, GrowsPastItsInlineStorageAndCopiesEitherWay) {
    const size_t n = 3 * SpanList::kInline + 1;
    SpanList s;
    for (size_t i = 0; i < n; ++i) s.push_back(span_at(float(i)));
    expect_spans_at(s, n);
    EXPECT_EQ(s.back().enter.t, float(n - 1));

    SpanList copy(s);  // a long list into a new one
    expect_spans_at(copy, n);
    SpanList short_list;
    short_list.push_back(span_at(0.f));
    copy = short_list;  // a short list over a long one
    expect_spans_at(copy, 1);
    short_list = s;  // a long list over a short one
    expect_spans_at(short_list, n);

    for (size_t i = n; i > 2; --i) s.pop_back();
    expect_spans_at(s, 2);
    s.clear();
    EXPECT_TRUE(s.empty());
    for (size_t i = 0; i < n; ++i) s.push_back(span_at(float(i)));  // reusing the heap storage
    expect_spans_at(s, n);
}

TEST(SpanList, CsgQueryWithMoreSpansThanInlineStorage) {
    // A union of 20 unit boxes along x, 1 apart, minus a thin slab through each: 40 spans along
    // the x axis, through nodes whose lists all outgrow the inline storage.
    std::vector<CsgNode> boxes, slabs;
    const int n = 20;
    for (int i = 0; i < n; ++i) {
        boxes.push_back(leaf(box(Vec3f(2.f * i, -1.f, -1.f), Vec3f(2.f * i + 1.f, 1.f, 1.f))));
        slabs.push_back(leaf(box(Vec3f(2.f * i + 0.4f, -2.f, -2.f), Vec3f(2.f * i + 0.6f, 2.f, 2.f))));
    }
    const CsgSolid s(node(CsgOp::difference, {node(CsgOp::union_, boxes), node(CsgOp::union_, slabs)}));
    SpanList sp;
    s.spans(ray({-1.f, 0.f, 0.f}, {1, 0, 0}), -kInfinity, kInfinity, sp);
    ASSERT_EQ(sp.size(), size_t(2 * n));
    for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(sp[2 * i].enter.t, 1.f + 2.f * i, 1e-5f);
        EXPECT_NEAR(sp[2 * i].exit.t, 1.4f + 2.f * i, 1e-5f);
        EXPECT_NEAR(sp[2 * i + 1].enter.t, 1.6f + 2.f * i, 1e-5f);
        EXPECT_NEAR(sp[2 * i + 1].exit.t, 2.f + 2.f * i, 1e-5f);
    }
    BoundaryHit h;
    ASSERT_TRUE(s.first_boundary(ray({-1.f, 0.f, 0.f}, {1, 0, 0}), 30.5f, kInfinity, h));
    EXPECT_NEAR(h.t, 31.f, 1e-5f);  // entering box 15, the list's 31st span
    EXPECT_EQ(h.normal, Vec3f(-1.f, 0.f, 0.f));
}
