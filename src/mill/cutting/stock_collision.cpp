// Stock::collision: the shank and holder swept along a move against the material as it is.
#include "sweep_rows.h"
#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/swept_volume.h"

namespace voxray::mill {

CollisionStats Stock::collision(const Tool& tool, const Vec3d& a, const Vec3d& b) const {
    check_move(a, b);
    CollisionStats out;
    // The body occupies a voxel in part when s < h/2 (occupancy clamp(1/2 - s/h, 0, 1)).
    const double pad = 0.5 * m_h;
    std::vector<Profile> parts{tool.shank()};
    if (tool.has_holder()) parts.push_back(tool.holder());
    Range r{Vec3i(std::numeric_limits<int>::max()), Vec3i(std::numeric_limits<int>::min())};
    for (const Profile& p : parts) {
        const Range pr = sweep_range(p, a, b, pad);
        r.lo = glm::min(r.lo, pr.lo), r.hi = glm::max(r.hi, pr.hi);
    }
    const double inv_h = 1.0 / m_h;
    double sum = 0.0;
    for (int k = r.lo.z; k <= r.hi.z; ++k) {
        if (m_layer_live[size_t(k / kBrick)] == 0) {
            k |= kBrick - 1;  // an all-air brick layer
            continue;
        }
        const double z = m_geometry.origin.z + m_h * k;
        for (int j = r.lo.y; j <= r.hi.y; ++j) {
            const double y = m_geometry.origin.y + m_h * j;
            RowSpan span;
            for (const Profile& p : parts) {
                const RowSpan s = sweep_row_span(p, a, b, pad, y, z);
                if (!s.empty()) span.x0 = std::min(span.x0, s.x0), span.x1 = std::max(span.x1, s.x1);
            }
            if (span.empty()) continue;
            int i0, i1;
            span_indices(span, m_geometry.origin.x, m_h, r.lo.x, r.hi.x, i0, i1);
            RowBound bound;
            for (int i = i0; i <= i1; ++i) {
                const size_t id = brick_id(i / kBrick, j / kBrick, k / kBrick);
                if (m_state[id] == State::air) {
                    i |= kBrick - 1;
                    continue;
                }
                const double occ_material = std::clamp(0.5 - phi_of(q_at(i, j, k)) * inv_h, 0.0, 1.0);
                if (occ_material == 0.0) continue;
                if (bound.at_least(i, m_h, pad)) continue;
                const double s = swept_body_sdf(tool, a, b, Vec3d(m_geometry.origin.x + m_h * i, y, z));
                bound.set(i, s);
                const double occ_tool = std::clamp(0.5 - s * inv_h, 0.0, 1.0);
                if (occ_tool == 0.0) continue;
                ++out.voxels;
                sum += occ_material * occ_tool;
            }
        }
    }
    out.volume_mm3 = sum * m_h * m_h * m_h;
    return out;
}

}  // namespace voxray::mill
