// Stock::cut: phi <- max(phi, -swept distance) over the voxels a move can reach.
#include <tbb/parallel_for.h>

#include "sweep_rows.h"
#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/swept_volume.h"

namespace voxray::mill {

Stock::Range Stock::sweep_range(const Profile& part, const Vec3d& a, const Vec3d& b, double pad) const {
    Vec3d lo, hi;
    sweep_bounds(part, a, b, pad, lo, hi);
    Range r;
    for (int c = 0; c < 3; ++c) {
        // Clamped in double first: a move far outside the grid must not overflow the int.
        const double n = double(m_geometry.dims[c] - 1);
        const double ilo = std::ceil((lo[c] - m_geometry.origin[c]) / m_h), ihi = std::floor((hi[c] - m_geometry.origin[c]) / m_h);
        r.lo[c] = int(std::clamp(ilo, 0.0, n + 1.0));
        r.hi[c] = int(std::clamp(ihi, -1.0, n));
    }
    return r;
}

void Stock::check_move(const Vec3d& a, const Vec3d& b) {
    // A NaN would slip through the clamps of sweep_range into int conversions.
    auto finite = [](const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    if (!finite(a) || !finite(b))
        throw Error("stock: a move's end points must be finite numbers");
}

CutStats Stock::cut(const Tool& tool, const Vec3d& a, const Vec3d& b) {
    check_move(a, b);
    const Profile cutter = tool.cutter();
    const Range r = sweep_range(cutter, a, b, m_band);
    if (r.empty()) return {};
    const Vec3i b0 = r.lo / kBrick, b1 = r.hi / kBrick;
    // Memory is checked before any brick is split: first against every brick in reach, and only
    // if that would not fit, against the uniform-material ones among them.
    const uint64_t reach = uint64_t(b1.x - b0.x + 1) * uint64_t(b1.y - b0.y + 1) * uint64_t(b1.z - b0.z + 1);
    if (!fits(reach)) {
        uint64_t splittable = 0;
        for (int bk = b0.z; bk <= b1.z; ++bk)
            for (int bj = b0.y; bj <= b1.y; ++bj)
                for (int bi = b0.x; bi <= b1.x; ++bi) splittable += m_state[brick_id(bi, bj, bk)] == State::material;
        check_allocation(splittable);
    }
    const int layers = b1.z - b0.z + 1;
    std::vector<CutStats> per_layer(static_cast<size_t>(layers));
    auto run = [&](int l) {
        if (m_layer_live[size_t(b0.z + l)] > 0) per_layer[size_t(l)] = cut_layer(cutter, a, b, r, b0.z + l);
    };
    const uint64_t voxels = uint64_t(r.hi.x - r.lo.x + 1) * uint64_t(r.hi.y - r.lo.y + 1) * uint64_t(r.hi.z - r.lo.z + 1);
    // Layers own disjoint bricks; below ~256k voxels in reach a task costs more than it saves.
    if (m_options.parallel && layers > 1 && voxels > (uint64_t(1) << 18))
        tbb::parallel_for(0, layers, run);
    else
        for (int l = 0; l < layers; ++l) run(l);
    CutStats total;
    for (const CutStats& s : per_layer) total.add(s);  // in layer order: the same sum for any thread count
    m_allocated += total.bricks_allocated;
    m_allocated -= total.bricks_freed;
    return total;
}

CutStats Stock::cut_layer(const Profile& cutter, const Vec3d& a, const Vec3d& b, const Range& r, int bk) {
    CutStats st;
    std::vector<size_t> written;  // bricks this layer changed, to free the ones left all air
    const double inv_h = 1.0 / m_h;
    auto occ = [&](double phi) { return std::clamp(0.5 - phi * inv_h, 0.0, 1.0); };
    const int k0 = std::max(r.lo.z, bk * kBrick), k1 = std::min(r.hi.z, bk * kBrick + kBrick - 1);
    for (int k = k0; k <= k1; ++k) {
        const double z = m_geometry.origin.z + m_h * k;
        for (int j = r.lo.y; j <= r.hi.y; ++j) {
            const double y = m_geometry.origin.y + m_h * j;
            const RowSpan span = sweep_row_span(cutter, a, b, m_band, y, z);
            if (span.empty()) continue;
            int i0, i1;
            span_indices(span, m_geometry.origin.x, m_h, r.lo.x, r.hi.x, i0, i1);
            RowBound bound;
            for (int i = i0; i <= i1; ++i) {
                const size_t id = brick_id(i / kBrick, j / kBrick, bk);
                const State state = m_state[id];
                if (state == State::air) {
                    i |= kBrick - 1;  // on to the next brick
                    continue;
                }
                ++st.voxels_visited;
                const int v = voxel_in_brick(i, j, k);
                const int16_t q_old = state == State::material ? kMaterialQ : (*m_bricks[id])[v];
                if (q_old == kAirQ) continue;  // nothing left to remove
                double s;
                if (bound.at_least(i, m_h, m_band)) continue;  // the sweep is further than band
                if (bound.at_most(i, m_h, -m_band)) {
                    s = -m_band;  // deep inside the sweep
                } else {
                    s = swept_profile_sdf(cutter, a, b, Vec3d(m_geometry.origin.x + m_h * i, y, z));
                    ++st.voxels_evaluated;
                    bound.set(i, s);
                }
                const int16_t q_new = q_of(-s);
                if (q_new <= q_old) continue;
                Brick* brick = m_bricks[id].get();
                if (state == State::material) {
                    brick = &allocate(id, kMaterialQ);
                    ++st.bricks_allocated;
                }
                (*brick)[v] = q_new;
                if (written.empty() || written.back() != id) written.push_back(id);
                ++st.voxels_changed;
                st.removed_mm3 += occ(phi_of(q_old)) - occ(phi_of(q_new));
            }
        }
    }
    st.removed_mm3 *= m_h * m_h * m_h;
    std::sort(written.begin(), written.end());
    written.erase(std::unique(written.begin(), written.end()), written.end());
    for (size_t id : written) {
        const Brick& brick = *m_bricks[id];
        // Voxels past the grid's end are never written; they hold the fill of the split and are
        // ignored here.
        const int bi = int(id % size_t(m_bdims.x)), bj = int((id / size_t(m_bdims.x)) % size_t(m_bdims.y));
        const int ni = std::min(kBrick, m_geometry.dims.x - bi * kBrick), nj = std::min(kBrick, m_geometry.dims.y - bj * kBrick),
                  nk = std::min(kBrick, m_geometry.dims.z - bk * kBrick);
        bool all_air = true;
        for (int k = 0; k < nk && all_air; ++k)
            for (int j = 0; j < nj && all_air; ++j)
                for (int i = 0; i < ni && all_air; ++i) all_air = brick[voxel_in_brick(i, j, k)] == kAirQ;
        if (!all_air) continue;
        m_bricks[id].reset();
        m_state[id] = State::air;
        --m_layer_live[size_t(bk)];  // this layer's own counter: no race between layers
        ++st.bricks_freed;
    }
    return st;
}

}  // namespace voxray::mill
