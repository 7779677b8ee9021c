// A component's iso-surface area from a masked crop, and the part's outer surface as points.
#include "voxray/analysis/porosity/pore_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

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
    auto open = [&](uint32_t c) { return c != kNoComponent && voids.touches_boundary[c]; };
    // Slabs of z in fixed chunks, in parallel, concatenated in order: the same points in the
    // same order for any thread count.
    const int per_chunk = std::max(1, (d.z + 127) / 128);
    const int chunks = (d.z + per_chunk - 1) / per_chunk;
    std::vector<std::vector<Vec3f>> parts(static_cast<size_t>(chunks));
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* data = volume.data<T>();
        const float th = voids.threshold;
        tbb::parallel_for(0, chunks, [&](int chunk) {
            std::vector<Vec3f>& points = parts[size_t(chunk)];
            std::vector<uint32_t> r0(size_t(d.x)), ry(size_t(d.x)), rz(size_t(d.x));
            // The crossing on the edge from a (open void) to b (material), linear in the values.
            auto add = [&](size_t a, size_t b, const Vec3d& pa, const Vec3d& step) {
                const double wa = double(data[a]) - th, wb = double(data[b]) - th;
                double t = std::isfinite(wa) && wb != wa ? wa / (wa - wb) : 0.5;
                t = std::clamp(t, 0.0, 1.0);
                points.push_back(Vec3f(g.world_from_index(pa + t * step)));
            };
            for (int k = chunk * per_chunk; k < std::min(d.z, (chunk + 1) * per_chunk); ++k)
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
    });
    std::vector<Vec3f> points;
    size_t total = 0;
    for (const auto& part : parts) total += part.size();
    points.reserve(total);
    for (auto& part : parts) {
        points.insert(points.end(), part.begin(), part.end());
        std::vector<Vec3f>().swap(part);
    }
    m_points = std::move(points);
    if (m_points.empty()) return;
    size_t leaves = 1;
    while (leaves * kLeaf < m_points.size()) leaves *= 2;
    m_axis.assign(2 * leaves, 0);
    build(1, 0, m_points.size());
}

// A k-d tree in place: the points of node n (heap order) are a range of m_points, split at its
// middle by the longest axis of the range's box; the median point starts the right half.
void OuterSurface::build(size_t node, size_t begin, size_t end) {
    if (end - begin <= kLeaf) return;
    Bounds3f b;
    for (size_t i = begin; i < end; ++i) b.expand(m_points[i]);
    const Vec3f e = b.extent();
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    m_axis[node] = uint8_t(axis);
    const size_t mid = (begin + end) / 2;
    std::nth_element(m_points.begin() + ptrdiff_t(begin), m_points.begin() + ptrdiff_t(mid), m_points.begin() + ptrdiff_t(end),
                     [axis](const Vec3f& a, const Vec3f& c) { return a[axis] < c[axis]; });
    build(2 * node, begin, mid);
    build(2 * node + 1, mid, end);
}

void OuterSurface::nearest(size_t node, size_t begin, size_t end, const Vec3d& q, double& best2) const {
    if (end - begin <= kLeaf) {
        for (size_t i = begin; i < end; ++i) {
            const Vec3d d = Vec3d(m_points[i]) - q;
            best2 = std::min(best2, glm::dot(d, d));
        }
        return;
    }
    const int axis = m_axis[node];
    const size_t mid = (begin + end) / 2;
    const double diff = q[axis] - double(m_points[mid][axis]);
    if (diff < 0) {
        nearest(2 * node, begin, mid, q, best2);
        if (diff * diff < best2) nearest(2 * node + 1, mid, end, q, best2);
    } else {
        nearest(2 * node + 1, mid, end, q, best2);
        if (diff * diff < best2) nearest(2 * node, begin, mid, q, best2);
    }
}

double OuterSurface::distance(const Vec3d& world) const {
    if (m_points.empty()) return std::numeric_limits<double>::infinity();
    double best2 = std::numeric_limits<double>::infinity();
    nearest(1, 0, m_points.size(), world, best2);
    return std::sqrt(best2);
}

}  // namespace voxray
