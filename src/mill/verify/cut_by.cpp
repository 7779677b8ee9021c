// Which move made each machined face: see voxray/mill/verify/cut_by.h.
#include "voxray/mill/verify/cut_by.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "voxray/mill/cutting/swept_volume.h"

namespace voxray::mill {

namespace {

struct Sweep {
    const Tool* tool;
    Vec3d a, b;
    int line, operation;
};

// A uniform grid of cells, each listing the sweeps whose bounding boxes reach it (in program order).
class SweepGrid {
public:
    SweepGrid(const std::vector<Sweep>& sweeps, double cell, double pad) : m_sweeps(sweeps), m_cell(cell) {
        for (size_t s = 0; s < sweeps.size(); ++s) {
            const Sweep& w = sweeps[s];
            const double r = w.tool->max_radius() + pad;
            const Vec3d lo = glm::min(w.a, w.b) - Vec3d(r, r, pad), hi = glm::max(w.a, w.b) + Vec3d(r, r, w.tool->flute_length + pad);
            const Vec3i c0 = key(lo), c1 = key(hi);
            // A sweep over a very large box (a long rapid) is listed in at most this many cells;
            // beyond, it goes to the list every query tests.
            const double cells = double(c1.x - c0.x + 1) * double(c1.y - c0.y + 1) * double(c1.z - c0.z + 1);
            if (cells > 4096) {
                m_everywhere.push_back(s);
                continue;
            }
            for (int z = c0.z; z <= c1.z; ++z)
                for (int y = c0.y; y <= c1.y; ++y)
                    for (int x = c0.x; x <= c1.x; ++x) m_cells[hash(Vec3i(x, y, z))].push_back(s);
        }
    }

    // The latest sweep (highest index) within `tolerance` of p's surface, or -1.
    int latest_through(const Vec3d& p, double tolerance) const {
        int best = -1;
        auto test = [&](size_t s) {
            if (int(s) <= best) return;
            const Sweep& w = m_sweeps[s];
            // A move makes the point if its sweep passes through it, not if the tool only stood
            // there when the move began (a retract from the floor touches the floor it leaves).
            if (std::abs(swept_sdf(*w.tool, w.a, w.b, p)) <= tolerance && cutter_sdf(*w.tool, p - w.a) > tolerance) best = int(s);
        };
        if (auto it = m_cells.find(hash(key(p))); it != m_cells.end())
            for (auto s = it->second.rbegin(); s != it->second.rend() && int(*s) > best; ++s) test(*s);
        for (size_t s : m_everywhere) test(s);
        return best;
    }

private:
    Vec3i key(const Vec3d& p) const { return Vec3i(glm::floor(p / m_cell)); }
    static uint64_t hash(const Vec3i& c) {
        return (uint64_t(uint32_t(c.x)) * 73856093u) ^ (uint64_t(uint32_t(c.y)) * 19349663u << 1) ^ (uint64_t(uint32_t(c.z)) * 83492791u << 2);
    }

    const std::vector<Sweep>& m_sweeps;
    double m_cell;
    std::unordered_map<uint64_t, std::vector<size_t>> m_cells;
    std::vector<size_t> m_everywhere;
};

}  // namespace

CutBy cut_by(const VerifyResult& verify, const GcodeProgram& program, const ToolTable& tools, double chord_tolerance,
             double voxel) {
    CutBy out;
    std::vector<Sweep> sweeps;
    int operation = 0, last_tool = -1;
    const int first = program.tool_changes.empty() ? 0 : program.tool_changes.front();
    for (const Move& m : program.moves) {
        const int number = m.tool != 0 ? m.tool : first;
        const Tool* tool = tools.tools.size() == 1 && m.tool == 0 ? &tools.tools.front() : tools.find(number);
        if (!tool) continue;
        if (tool->number != last_tool) {
            ++operation;
            last_tool = tool->number;
            if (std::find(out.tools.begin(), out.tools.end(), tool->number) == out.tools.end()) out.tools.push_back(tool->number);
        }
        std::vector<Vec3d> pts;
        if (m.kind == MoveKind::arc_cw || m.kind == MoveKind::arc_ccw) pts = arc_points(m, chord_tolerance);
        else pts.push_back(m.to);
        Vec3d a = m.from;
        for (const Vec3d& b : pts) {
            sweeps.push_back(Sweep{tool, a, b, m.line, operation});
            a = b;
        }
    }
    const SweepGrid grid(sweeps, 4.0, voxel);
    const size_t n = verify.part_surface.positions.size();
    out.vertex_tool.assign(n, 0);
    out.vertex_operation.assign(n, 0);
    out.vertex_line.assign(n, 0);
    // The stock's surface above each vertex: along the part's outward normal by the thickness.
    const auto& P = verify.part_surface.positions;
    std::vector<Vec3d> normal(n, Vec3d(0.0));
    for (const Triangle& t : verify.part_surface.triangles) {
        const Vec3d nrm = glm::cross(Vec3d(P[t[1]] - P[t[0]]), Vec3d(P[t[2]] - P[t[0]]));  // area-weighted, outward
        for (int k = 0; k < 3; ++k) normal[t[k]] += nrm;
    }
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
        const double th = verify.vertex_thickness[i];
        const double len = glm::length(normal[i]);
        if (!std::isfinite(th) || !(len > 0)) return;
        const Vec3d q = Vec3d(P[i]) + (th / len) * normal[i];
        const int s = grid.latest_through(q, 0.5 * voxel);
        if (s < 0) return;
        out.vertex_tool[i] = sweeps[size_t(s)].tool->number;
        out.vertex_operation[i] = sweeps[size_t(s)].operation;
        out.vertex_line[i] = sweeps[size_t(s)].line;
    });
    return out;
}

}  // namespace voxray::mill
