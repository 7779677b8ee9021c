#include "voxray/volume/volume.h"

#include <cmath>
#include <limits>

#include "voxray/core/error.h"

namespace voxray {

Bounds3f GridGeometry::world_bounds() const {
    Bounds3f b;
    Vec3d hi = Vec3d(dims) - 1.0;
    for (int c = 0; c < 8; ++c) {
        Vec3d ijk((c & 1) ? hi.x : 0.0, (c & 2) ? hi.y : 0.0, (c & 4) ? hi.z : 0.0);
        b.expand(Vec3f(world_from_index(ijk)));
    }
    return b;
}

Volume::Volume(const GridGeometry& geometry, VoxelType type) : m_geometry(geometry), m_type(type) {
    if (geometry.dims.x <= 0 || geometry.dims.y <= 0 || geometry.dims.z <= 0)
        throw Error("volume dimensions must be positive");
    m_bytes = VoxelBuffer(size_t(geometry.voxel_count()) * voxel_size(type));
}

double Volume::value(int i, int j, int k) const {
    size_t n = index(i, j, k);
    return visit_voxel_type(m_type, [&](auto t) { return double(data<decltype(t)>()[n]); });
}

void Volume::set_value(int i, int j, int k, double v) {
    size_t n = index(i, j, k);
    visit_voxel_type(m_type, [&](auto t) {
        using T = decltype(t);
        if constexpr (std::is_floating_point_v<T>) {
            data<T>()[n] = T(v);
        } else {
            double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
            data<T>()[n] = T(std::clamp(std::round(v), lo, hi));
        }
    });
}

void Volume::update_range() {
    visit_voxel_type(m_type, [&](auto t) {
        using T = decltype(t);
        const T* p = data<T>();
        const size_t n = voxel_count();
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        uint64_t nans = 0;
        for (size_t i = 0; i < n; ++i) {
            if constexpr (std::is_floating_point_v<T>) {
                if (std::isnan(p[i])) { ++nans; continue; }
            }
            double v = double(p[i]);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (lo > hi) lo = hi = 0.0;  // all NaN or empty
        m_min = lo; m_max = hi; m_nan_count = nans;
    });
}

}  // namespace voxray
