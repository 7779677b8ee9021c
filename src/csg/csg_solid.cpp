// CsgSolid: the tree flattened into arrays, a world box per node for culling, and ray queries
// by span-list combination (span_ops.cpp) of the primitives' spans (primitives/*.cpp).
#include "voxray/csg/csg_solid.h"

#include <variant>

#include "primitives/primitive.h"
#include "span_ops.h"

namespace voxray {

using csg::BoxD;
using csg::LineD;

namespace {

struct Leaf {
    CsgPrimitive primitive;
    bool has_transform = false;
    Mat4d object_from_world{1.0};
    Mat3d normal_to_world{1.0};  // the inverse transpose of world_from_object's linear part
};

struct FlatNode {
    bool is_leaf = true;
    CsgOp op = CsgOp::union_;
    uint32_t leaf = 0;                         // leaves
    uint32_t child_begin = 0, child_end = 0;   // inner nodes: into Impl::children
    bool bounded = false;
    Bounds3f bounds{Vec3f(-kInfinity), Vec3f(kInfinity)};  // world, padded
    BoxD box;                                  // world, exact (double), when bounded
    // Unions and differences of many operands: a BVH over the children after the first (a
    // difference) or all of them (a union), so that a ray visits only the operands it meets
    // (the csg50 plate: one of 49 cylinders). kNone when the children are few.
    uint32_t bvh = kNone;
    static constexpr uint32_t kNone = ~0u;
};

// A node of a children's BVH: inner nodes have `count` 0 and the children `left`, `right`;
// leaves hold Impl::bvh_items[left, left + count).
struct BvhNode {
    Bounds3f bounds;
    uint32_t left = 0, right = 0, count = 0;
};

constexpr size_t kBvhMinChildren = 4;

struct Query {
    Ray ray;
    Vec3d o, d;
    float eps;
    Vec3f inv_dir;        // 1 / ray.dir, for the box tests (as intersect() computes it)
    bool normals = true;  // false: the boundaries' t only (occlusion); normals are left 0
};

Query make_query(const Ray& ray, float eps, bool normals) {
    return Query{ray, Vec3d(ray.origin), Vec3d(ray.dir), eps, Vec3f(1.f) / ray.dir, normals};
}

// Whether box b meets the query's line within [t0, t1]: intersect(b, q.ray, t0, t1) with the
// reciprocal direction computed once per query, the same arithmetic and so the same answer.
// Without intersect's early exit: the interval only narrows, so once empty it stays empty.
inline bool overlaps(const Bounds3f& b, const Query& q, float t0, float t1) {
    for (int a = 0; a < 3; ++a) {
        float tn = (b.lo[a] - q.ray.origin[a]) * q.inv_dir[a];
        float tf = (b.hi[a] - q.ray.origin[a]) * q.inv_dir[a];
        if (tn > tf) std::swap(tn, tf);
        if (tn > t0) t0 = tn;  // a NaN (origin on a slab plane, dir 0 on that axis) compares false
        if (tf < t1) t1 = tf;
    }
    return t0 <= t1;
}

const char* kind_of(const CsgPrimitive& p) {
    static const char* names[] = {"sphere", "box", "cylinder", "cone", "torus", "half-space", "mesh"};
    return names[p.index()];
}

bool finite(const BoxD& b) {
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a])) return false;
    return true;
}

BoxD transformed(const BoxD& b, const Mat4d& m) {
    BoxD out{Vec3d(std::numeric_limits<double>::infinity()), Vec3d(-std::numeric_limits<double>::infinity())};
    for (int i = 0; i < 8; ++i) {
        const Vec3d c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        const Vec3d w = Vec3d(m * glm::dvec4(c, 1.0));
        out.lo = glm::min(out.lo, w);
        out.hi = glm::max(out.hi, w);
    }
    return out;
}

// Rounded outwards with room to spare, so that the float slab test never culls a ray that
// touches the exact box.
Bounds3f padded(const BoxD& b) {
    double m = 0.0;
    for (int a = 0; a < 3; ++a) m = std::max({m, std::abs(b.lo[a]), std::abs(b.hi[a]), b.hi[a] - b.lo[a]});
    const double pad = 1e-5 * m + 1e-30;
    return Bounds3f{Vec3f(b.lo - pad), Vec3f(b.hi + pad)};
}

}  // namespace

struct CsgSolid::Impl {
    std::vector<FlatNode> nodes;
    std::vector<uint32_t> children;
    std::vector<Leaf> leaves;
    std::vector<CsgOperandInfo> infos;
    std::vector<SourceLoc> node_locs;
    std::vector<BvhNode> bvh_nodes;
    std::vector<uint32_t> bvh_items;  // flat node indices
    const MeshSpanTracer* meshes = nullptr;
    float scale = 0.f;  // the largest |coordinate| of the solid's box

    uint32_t flatten(const CsgNode& n, const Mat4d& world_from_parent, bool parent_transformed);
    uint32_t build_bvh(std::vector<uint32_t>& items, size_t begin, size_t end);
    BoxD leaf_box(const Leaf& leaf, const Mat4d& world_from_object, const SourceLoc& loc) const;
    [[noreturn]] void unbounded(uint32_t node) const;

    bool hits(uint32_t node, const Query& q, float t0, float t1) const {
        const FlatNode& n = nodes[node];
        return !n.bounded || overlaps(n.bounds, q, t0, t1);
    }
    struct Fold;
    void leaf_spans(const Leaf& leaf, uint32_t index, const Query& q, float t0, float t1, SpanList& out) const;
    // Called only where hits(node, q, t0, t1) holds.
    void eval(uint32_t node, const Query& q, float t0, float t1, SpanList& out) const;
    void fold_bvh(uint32_t bvh, Fold& f) const;
    // The root's spans, some of which may lie outside [tmin, tmax]; query_spans drops those.
    void root_spans(const Query& q, float tmin, float tmax, SpanList& out) const;
    void query_spans(const Query& q, float tmin, float tmax, SpanList& out) const;
    // The first end of a span in (tmin, tmax], or null. The spans outside [tmin, tmax] have no
    // such end, so root_spans' list gives the same answer as query_spans'.
    static const BoundaryHit* first_in(const SpanList& s, float tmin, float tmax);
};

BoxD CsgSolid::Impl::leaf_box(const Leaf& leaf, const Mat4d& world_from_object, const SourceLoc& loc) const {
    BoxD box = std::visit(
        [&](const auto& p) -> BoxD {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, CsgMeshRef>) {
                const Bounds3f b = meshes->bounds(p.mesh);
                if (b.empty()) throw Error(loc, "mesh " + p.file + " is empty");
                return BoxD{Vec3d(b.lo), Vec3d(b.hi)};
            } else {
                return csg::bounds(p);
            }
        },
        leaf.primitive);
    if (!finite(box)) return box;
    return leaf.has_transform ? transformed(box, world_from_object) : box;
}

uint32_t CsgSolid::Impl::flatten(const CsgNode& n, const Mat4d& world_from_parent, bool parent_transformed) {
    const bool transformed_here = parent_transformed || n.has_transform;
    const Mat4d world_from_node = n.has_transform ? world_from_parent * n.world_from_object : world_from_parent;
    if (n.has_transform && std::abs(glm::determinant(Mat3d(n.world_from_object))) < 1e-300)
        throw Error(n.loc, "the CSG node's transform is singular");
    const uint32_t index = uint32_t(nodes.size());
    nodes.emplace_back();
    node_locs.push_back(n.loc);
    FlatNode flat;
    if (n.is_leaf) {
        Leaf leaf;
        leaf.primitive = n.primitive;
        std::visit(
            [&](const auto& p) {
                using T = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<T, CsgMeshRef>) {
                    if (!meshes) throw Error(n.loc, "mesh " + p.file + ": a CSG mesh operand needs a MeshSpanTracer");
                } else if (auto bad = csg::validate(p)) {
                    throw Error(n.loc, std::string(kind_of(n.primitive)) + " " + bad->key + ": " + bad->message);
                }
            },
            n.primitive);
        leaf.has_transform = transformed_here;
        if (transformed_here) {
            leaf.object_from_world = glm::inverse(world_from_node);
            leaf.normal_to_world = glm::transpose(Mat3d(leaf.object_from_world));
        }
        flat.leaf = uint32_t(leaves.size());
        std::string kind = kind_of(n.primitive);
        if (auto* m = std::get_if<CsgMeshRef>(&n.primitive)) kind += " " + m->file;
        infos.push_back(CsgOperandInfo{kind, n.loc});
        leaves.push_back(leaf);
        flat.box = leaf_box(leaves.back(), world_from_node, n.loc);
        flat.bounded = finite(flat.box);
    } else {
        if (n.children.empty()) throw Error(n.loc, "a CSG operation needs at least one child");
        flat.is_leaf = false;
        flat.op = n.op;
        std::vector<uint32_t> kids;
        for (const CsgNode& c : n.children) kids.push_back(flatten(c, world_from_node, transformed_here));
        flat.child_begin = uint32_t(children.size());
        children.insert(children.end(), kids.begin(), kids.end());
        flat.child_end = uint32_t(children.size());
        const FlatNode& first = nodes[kids[0]];
        if (n.op == CsgOp::difference) {
            flat.bounded = first.bounded;
            flat.box = first.box;
        } else if (n.op == CsgOp::union_) {
            flat.bounded = true;
            flat.box = BoxD{Vec3d(std::numeric_limits<double>::infinity()), Vec3d(-std::numeric_limits<double>::infinity())};
            for (uint32_t k : kids) {
                flat.bounded = flat.bounded && nodes[k].bounded;
                flat.box.lo = glm::min(flat.box.lo, nodes[k].box.lo);
                flat.box.hi = glm::max(flat.box.hi, nodes[k].box.hi);
            }
        } else {
            flat.bounded = false;
            for (uint32_t k : kids) {
                if (!nodes[k].bounded) continue;
                if (!flat.bounded) flat.box = nodes[k].box;
                flat.box.lo = glm::max(flat.box.lo, nodes[k].box.lo);
                flat.box.hi = glm::min(flat.box.hi, nodes[k].box.hi);
                flat.bounded = true;
            }
            // Disjoint operands: an empty solid, kept as an empty (inverted) box.
        }
    }
    if (flat.bounded) flat.bounds = padded(flat.box);
    if (!n.is_leaf && n.op != CsgOp::intersection) {
        const uint32_t skip = n.op == CsgOp::difference ? 1 : 0;
        std::vector<uint32_t> items(children.begin() + flat.child_begin + skip, children.begin() + flat.child_end);
        bool all_bounded = true;
        for (uint32_t k : items) all_bounded = all_bounded && nodes[k].bounded;
        if (all_bounded && items.size() >= kBvhMinChildren) flat.bvh = build_bvh(items, 0, items.size());
    }
    nodes[index] = flat;
    return index;
}

// Median split on the longest axis of the boxes' centres, two operands a leaf.
uint32_t CsgSolid::Impl::build_bvh(std::vector<uint32_t>& items, size_t begin, size_t end) {
    const uint32_t at = uint32_t(bvh_nodes.size());
    bvh_nodes.emplace_back();
    BvhNode b;
    Bounds3f centres;
    for (size_t i = begin; i < end; ++i) {
        const Bounds3f& nb = nodes[items[i]].bounds;
        b.bounds.expand(nb.lo);
        b.bounds.expand(nb.hi);
        centres.expand(nb.center());
    }
    if (end - begin <= 2) {
        b.left = uint32_t(bvh_items.size());
        b.count = uint32_t(end - begin);
        bvh_items.insert(bvh_items.end(), items.begin() + begin, items.begin() + end);
    } else {
        const Vec3f ext = centres.extent();
        const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
        const size_t mid = (begin + end) / 2;
        std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end, [&](uint32_t x, uint32_t y) {
            return nodes[x].bounds.center()[axis] < nodes[y].bounds.center()[axis];
        });
        b.left = build_bvh(items, begin, mid);
        b.right = build_bvh(items, mid, end);
    }
    bvh_nodes[at] = b;
    return at;
}

// Names the operand that makes node `node` unbounded: follows the unbounded child down.
void CsgSolid::Impl::unbounded(uint32_t node) const {
    uint32_t at = node;
    while (!nodes[at].is_leaf) {
        const FlatNode& n = nodes[at];
        uint32_t next = children[n.child_begin];
        if (n.op == CsgOp::union_)
            for (uint32_t i = n.child_begin; i < n.child_end; ++i)
                if (!nodes[children[i]].bounded) {
                    next = children[i];
                    break;
                }
        at = next;
    }
    throw Error(node_locs[node], "the CSG solid is unbounded: the " + infos[nodes[at].leaf].kind + " at " +
                                     node_locs[at].str() +
                                     " must be intersected with, or subtracted from, a bounded operand");
}

void CsgSolid::Impl::leaf_spans(const Leaf& leaf, uint32_t index, const Query& q, float t0, float t1,
                                SpanList& out) const {
    out.clear();
    LineD line{q.o, q.d};
    if (leaf.has_transform) {
        line.o = Vec3d(leaf.object_from_world * glm::dvec4(q.o, 1.0));
        line.d = Mat3d(leaf.object_from_world) * q.d;  // not normalised: t stays the world t
    }
    auto to_world = [&](const Vec3d& n) -> Vec3f {
        if (!q.normals) return Vec3f(0.f);
        const Vec3d w = leaf.has_transform ? leaf.normal_to_world * n : n;
        // Already unit (box faces, most caps): dividing by sqrt(1) would change nothing.
        const double len2 = glm::dot(w, w);
        if (len2 == 1.0) return Vec3f(w);
        const double len = std::sqrt(len2);
        return len > 0.0 ? Vec3f(w / len) : Vec3f(0.f);
    };
    if (const auto* m = std::get_if<CsgMeshRef>(&leaf.primitive)) {
        const Ray r = leaf.has_transform ? Ray{Vec3f(line.o), Vec3f(line.d)} : q.ray;
        meshes->spans(m->mesh, r, t0, t1, out);
        for (size_t i = 0; i < out.size(); ++i) {
            Span& s = out[i];
            s.enter.operand = s.exit.operand = index;
            if (leaf.has_transform && q.normals) {
                s.enter.normal = to_world(Vec3d(s.enter.normal));
                s.exit.normal = to_world(Vec3d(s.exit.normal));
            }
        }
    } else {
        csg::PrimSpans ps;
        std::visit(
            [&](const auto& p) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(p)>, CsgMeshRef>) csg::spans(p, line, ps);
            },
            leaf.primitive);
        for (int i = 0; i < ps.n; ++i) {
            const csg::SpanD& s = ps.s[i];
            out.push_back(Span{BoundaryHit{float(s.enter.t), to_world(s.enter.normal), index},
                               BoundaryHit{float(s.exit.t), to_world(s.exit.normal), index}});
        }
    }
    csg::clean(out, q.eps);
}

// An inner node's children combined one at a time into the result so far.
struct CsgSolid::Impl::Fold {
    const Impl& impl;
    const FlatNode& n;
    const Query& q;
    float t0, t1;
    SpanList* acc;          // the result so far: the caller's list, or `spare` after an odd number of combines
    SpanList* next;         // where the next combine writes
    SpanList child, spare;
    float w0, w1;           // where a child can still change acc
    bool done = false;      // an intersection or difference with nothing left

    Fold(const Impl& impl, const FlatNode& n, const Query& q, float t0, float t1, SpanList& out)
        : impl(impl), n(n), q(q), t0(t0), t1(t1), acc(&out), next(&spare), w0(t0), w1(t1) {}

    // Only where the result so far is can an intersected or subtracted child change it.
    void narrow() {
        if (n.op == CsgOp::union_) return;
        done = acc->empty();
        if (done) return;
        w0 = std::max(t0, (*acc)[0].enter.t - q.eps);
        w1 = std::min(t1, acc->back().exit.t + q.eps);
    }

    void add(uint32_t c) {
        if (n.op == CsgOp::union_ && acc->empty()) {
            if (impl.hits(c, q, t0, t1)) impl.eval(c, q, t0, t1, *acc);
            return;
        }
        if (impl.hits(c, q, w0, w1)) impl.eval(c, q, w0, w1, child);
        else child.clear();
        if (child.empty()) {
            if (n.op == CsgOp::intersection) acc->clear();
        } else {
            csg::combine(n.op, *acc, child, *next);
            csg::clean(*next, q.eps);
            std::swap(acc, next);
        }
        narrow();
    }

    void finish(SpanList& out) const {
        if (acc != &out) out = *acc;
    }
};

void CsgSolid::Impl::eval(uint32_t node, const Query& q, float t0, float t1, SpanList& out) const {
    const FlatNode& n = nodes[node];
    if (n.is_leaf) {
        leaf_spans(leaves[n.leaf], n.leaf, q, t0, t1, out);
        return;
    }
    out.clear();
    Fold f(*this, n, q, t0, t1, out);
    uint32_t i = n.child_begin;
    if (n.op != CsgOp::union_) {
        // A difference's box is its first operand's, which the caller has just tested.
        if (n.op == CsgOp::intersection && !hits(children[i], q, t0, t1)) return;
        eval(children[i++], q, t0, t1, out);
        f.narrow();
    }
    if (n.bvh == FlatNode::kNone) {
        for (; i < n.child_end && !f.done; ++i) f.add(children[i]);
    } else {
        fold_bvh(n.bvh, f);
    }
    f.finish(out);
}

// The BVH's children that the ray meets within the fold's window, in the BVH's order (which is
// the order they are combined in, so it does not depend on the ray). An inner node tests both
// its children at once, two independent tests rather than one after the other. The window may
// narrow before a child is visited; its items are tested again with the window of their turn.
void CsgSolid::Impl::fold_bvh(uint32_t bvh, Fold& f) const {
    if (!overlaps(bvh_nodes[bvh].bounds, f.q, f.w0, f.w1)) return;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = bvh;
    while (top > 0 && !f.done) {
        const BvhNode& b = bvh_nodes[stack[--top]];
        if (b.count > 0) {
            for (uint32_t k = 0; k < b.count && !f.done; ++k) f.add(bvh_items[b.left + k]);
            continue;
        }
        const bool left = overlaps(bvh_nodes[b.left].bounds, f.q, f.w0, f.w1);
        const bool right = overlaps(bvh_nodes[b.right].bounds, f.q, f.w0, f.w1);
        if (right) stack[top++] = b.right;
        if (left) stack[top++] = b.left;
    }
}

CsgSolid::CsgSolid(const CsgNode& root, const MeshSpanTracer* meshes) {
    auto impl = std::make_shared<Impl>();
    impl->meshes = meshes;
    impl->flatten(root, Mat4d(1.0), false);
    if (!impl->nodes[0].bounded) impl->unbounded(0);
    const BoxD& b = impl->nodes[0].box;
    impl->scale = float(std::max({std::abs(b.lo.x), std::abs(b.lo.y), std::abs(b.lo.z), std::abs(b.hi.x),
                                  std::abs(b.hi.y), std::abs(b.hi.z)}));
    if (!std::isfinite(impl->scale)) impl->scale = 0.f;  // an empty intersection
    m_impl = std::move(impl);
}

Bounds3f CsgSolid::bounds() const {
    const FlatNode& root = m_impl->nodes[0];
    if (root.box.lo.x > root.box.hi.x || root.box.lo.y > root.box.hi.y || root.box.lo.z > root.box.hi.z) return {};
    return Bounds3f{Vec3f(root.box.lo), Vec3f(root.box.hi)};
}

float CsgSolid::epsilon(const Ray& ray) const {
    const Vec3f a = glm::abs(ray.origin);
    return kRelEpsilon * (std::max({a.x, a.y, a.z}) + m_impl->scale);
}

void CsgSolid::Impl::root_spans(const Query& q, float tmin, float tmax, SpanList& out) const {
    out.clear();
    if (hits(0, q, tmin, tmax)) eval(0, q, tmin, tmax, out);
}

void CsgSolid::Impl::query_spans(const Query& q, float tmin, float tmax, SpanList& out) const {
    root_spans(q, tmin, tmax, out);
    size_t m = 0;  // keep what overlaps [tmin, tmax]
    for (size_t i = 0; i < out.size(); ++i)
        if (out[i].exit.t >= tmin && out[i].enter.t <= tmax) out[m++] = out[i];
    while (out.size() > m) out.pop_back();
}

const BoundaryHit* CsgSolid::Impl::first_in(const SpanList& s, float tmin, float tmax) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i].enter.t > tmin && s[i].enter.t <= tmax) return &s[i].enter;
        if (s[i].exit.t > tmin && s[i].exit.t <= tmax) return &s[i].exit;
    }
    return nullptr;
}

void CsgSolid::spans(const Ray& ray, float tmin, float tmax, SpanList& out) const {
    m_impl->query_spans(make_query(ray, epsilon(ray), true), tmin, tmax, out);
}

bool CsgSolid::first_boundary(const Ray& ray, float tmin, float tmax, BoundaryHit& hit) const {
    SpanList s;
    m_impl->root_spans(make_query(ray, epsilon(ray), true), tmin, tmax, s);
    const BoundaryHit* first = Impl::first_in(s, tmin, tmax);
    if (first) hit = *first;
    return first != nullptr;
}

bool CsgSolid::any_boundary(const Ray& ray, float tmin, float tmax) const {
    SpanList s;
    m_impl->root_spans(make_query(ray, epsilon(ray), false), tmin, tmax, s);
    return Impl::first_in(s, tmin, tmax) != nullptr;
}

bool CsgSolid::contains(const Vec3f& p) const {
    // Along a line through p in a direction no axis-aligned face or axis lies in.
    const Ray ray{p, glm::normalize(Vec3f(0.5773f, 0.6164f, 0.5358f))};
    SpanList s;
    spans(ray, 0.f, 0.f, s);
    for (size_t i = 0; i < s.size(); ++i)
        if (s[i].enter.t <= 0.f && s[i].exit.t >= 0.f) return true;
    return false;
}

size_t CsgSolid::operand_count() const { return m_impl->infos.size(); }

const CsgOperandInfo& CsgSolid::operand(uint32_t i) const { return m_impl->infos.at(i); }

}  // namespace voxray
