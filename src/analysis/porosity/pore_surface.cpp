// A component's iso-surface area from a masked crop, and the part's outer surface as points.
#include "voxray/analysis/porosity/pore_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "voxray/analysis/isosurface.h"
#include "voxray/volume/volume.h"

namespace voxray {

double component_surface_area(const Volume& volume, const PhaseLabels& labels, uint32_t component, const SamplingDesc& sampling) {
    const Vec3i d = volume.dims();
    const int margin = 3;  // Catmull-Rom reads 2 samples beyond a cell; one more of material
    const Vec3i lo = glm::max(labels.lo[component] - margin, Vec3i(0));
    const Vec3i hi = glm::min(labels.hi[component] + margin, d - 1);
    GridGeometry g = volume.geometry();
    g.origin = volume.geometry().world_from_index(Vec3d(lo));
    g.dims = hi - lo + 1;
    Volume crop(g, VoxelType::f32);
    // Other components of the phase in the crop become material (for voids) / matrix (for
    // inclusions): a value as far out of the phase as the volume has.
    const float th = labels.threshold;
    const float away = labels.phase == Phase::below ? float(std::max(volume.max_value(), double(th) + 1.0))
                                                    : float(std::min(volume.min_value(), double(th) - 1.0));
    std::vector<uint32_t> row(size_t(d.x));
    float* out = crop.data<float>();
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* data = volume.data<T>();
        for (int k = lo.z; k <= hi.z; ++k)
            for (int j = lo.y; j <= hi.y; ++j) {
                labels.fill_row(j, k, row.data());
                const T* src = data + volume.index(0, j, k);
                float* dst = out + crop.index(0, j - lo.y, k - lo.z);
                for (int i = lo.x; i <= hi.x; ++i) {
                    const uint32_t c = row[size_t(i)];
                    float v = float(src[i]);
                    if (c != component && c != kNoComponent) v = away;
                    if (std::isnan(v)) v = labels.phase == Phase::below ? std::min(volume.min_value(), double(th) - 1.0) : away;
                    dst[i - lo.x] = v;
                }
            }
    });
    crop.update_range();
    IsosurfaceOptions io;
    io.iso = th;
    io.sampling = sampling;
    io.close_at_grid_boundary = false;  // the crop's faces lie in material: the surface is closed
    const TriangleMesh mesh = extract_isosurface(crop, io);
    double area = 0;
    for (const Triangle& t : mesh.triangles) {
        const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

OuterSurface::OuterSurface(const Volume& volume, const PhaseLabels& voids) {
    const Vec3i d = volume.dims();
    const GridGeometry& g = volume.geometry();
    std::vector<Vec3f> points;
    std::vector<uint32_t> r0(size_t(d.x)), ry(size_t(d.x)), rz(size_t(d.x));
    auto open = [&](uint32_t c) { return c != kNoComponent && voids.touches_boundary[c]; };
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* data = volume.data<T>();
        const float th = voids.threshold;
        // The crossing on the edge from a (open void) to b (material), linear in the values.
        auto add = [&](size_t a, size_t b, const Vec3d& pa, const Vec3d& step) {
            const double wa = double(data[a]) - th, wb = double(data[b]) - th;
            double t = std::isfinite(wa) && wb != wa ? wa / (wa - wb) : 0.5;
            t = std::clamp(t, 0.0, 1.0);
            points.push_back(Vec3f(g.world_from_index(pa + t * step)));
        };
        for (int k = 0; k < d.z; ++k)
            for (int j = 0; j < d.y; ++j) {
                const bool has_y = j + 1 < d.y, has_z = k + 1 < d.z;
                if (voids.row_empty(j, k) && (!has_y || voids.row_empty(j + 1, k)) && (!has_z || voids.row_empty(j, k + 1)))
                    continue;  // all material: no crossing
                voids.fill_row(j, k, r0.data());
                if (has_y) voids.fill_row(j + 1, k, ry.data());
                if (has_z) voids.fill_row(j, k + 1, rz.data());
                for (int i = 0; i < d.x; ++i) {
                    const uint32_t c = r0[size_t(i)];
                    const size_t at = volume.index(i, j, k);
                    const Vec3d p(i, j, k);
                    auto pair = [&](uint32_t cn, size_t an, const Vec3d& step) {
                        if (open(c) && cn == kNoComponent) add(at, an, p, step);
                        else if (c == kNoComponent && open(cn)) add(an, at, p + step, -step);
                    };
                    if (i + 1 < d.x) pair(r0[size_t(i + 1)], at + 1, Vec3d(1, 0, 0));
                    if (has_y) pair(ry[size_t(i)], at + size_t(d.x), Vec3d(0, 1, 0));
                    if (has_z) pair(rz[size_t(i)], at + size_t(d.x) * size_t(d.y), Vec3d(0, 0, 1));
                }
            }
    });
    if (points.empty()) return;
    Bounds3f b;
    for (const Vec3f& p : points) b.expand(p);
    m_lo = Vec3d(b.lo);
    // Buckets of about 4 voxels, at most ~2^21 of them.
    m_cell = 4.0 * g.min_spacing();
    const Vec3d ext = Vec3d(b.hi) - m_lo;
    while ((std::floor(ext.x / m_cell) + 1) * (std::floor(ext.y / m_cell) + 1) * (std::floor(ext.z / m_cell) + 1) > double(1 << 21))
        m_cell *= 2;
    m_buckets = Vec3i(glm::floor(ext / m_cell)) + 1;
    auto bucket = [&](const Vec3f& p) {
        const Vec3i q = glm::clamp(Vec3i(glm::floor((Vec3d(p) - m_lo) / m_cell)), Vec3i(0), m_buckets - 1);
        return uint32_t((size_t(q.z) * size_t(m_buckets.y) + size_t(q.y)) * size_t(m_buckets.x) + size_t(q.x));
    };
    const size_t n = size_t(m_buckets.x) * size_t(m_buckets.y) * size_t(m_buckets.z);
    m_bucket_begin.assign(n + 1, 0);
    for (const Vec3f& p : points) ++m_bucket_begin[bucket(p) + 1];
    for (size_t i = 0; i < n; ++i) m_bucket_begin[i + 1] += m_bucket_begin[i];
    m_points.resize(points.size());
    std::vector<uint32_t> next(m_bucket_begin.begin(), m_bucket_begin.end() - 1);
    for (const Vec3f& p : points) m_points[next[bucket(p)]++] = p;
}

double OuterSurface::distance(const Vec3d& world) const {
    if (m_points.empty()) return std::numeric_limits<double>::infinity();
    const Vec3i q = Vec3i(glm::floor((world - m_lo) / m_cell));
    double best2 = std::numeric_limits<double>::infinity();
    const int max_ring = std::max({m_buckets.x, m_buckets.y, m_buckets.z}) + std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    for (int r = 0; r <= max_ring; ++r) {
        // Every point of a ring r bucket is farther than (r - 1) cells; the query's own offset
        // inside its bucket makes that r - 1, not r.
        const double reach = (r - 1) * m_cell;
        if (reach > 0 && reach * reach > best2) break;
        for (int z = q.z - r; z <= q.z + r; ++z) {
            if (z < 0 || z >= m_buckets.z) continue;
            for (int y = q.y - r; y <= q.y + r; ++y) {
                if (y < 0 || y >= m_buckets.y) continue;
                const bool face = std::abs(z - q.z) == r || std::abs(y - q.y) == r;
                for (int x = q.x - r; x <= q.x + r; x += (face || r == 0) ? 1 : 2 * r) {
                    if (x < 0 || x >= m_buckets.x) continue;
                    const size_t b = (size_t(z) * size_t(m_buckets.y) + size_t(y)) * size_t(m_buckets.x) + size_t(x);
                    for (uint32_t i = m_bucket_begin[b]; i < m_bucket_begin[b + 1]; ++i) {
                        const Vec3d dv = Vec3d(m_points[i]) - world;
                        best2 = std::min(best2, glm::dot(dv, dv));
                    }
                }
            }
        }
    }
    return std::sqrt(best2);
}

}  // namespace voxray
