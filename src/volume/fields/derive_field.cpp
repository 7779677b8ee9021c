// Derived fields: see voxray/volume/fields/derive_field.h for the definitions.
#include "voxray/volume/fields/derive_field.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "voxray/core/error.h"
#include "voxray/volume/distance_transform.h"
#include "voxray/volume/filters/volume_filters.h"

namespace voxray {

namespace {

const std::vector<std::string> kNames = {"gradient_magnitude", "laplacian", "gaussian", "median", "distance"};

Volume float_like(const Volume& source) {
    Volume out(source.geometry(), VoxelType::f32);
    out.name = source.name;
    out.space = source.space;
    return out;
}

// Calls f(i, j, k, index) for every voxel, slices in parallel.
template <class F>
void for_each_voxel(const Vec3i& d, F&& f) {
    tbb::parallel_for(0, d.z, [&](int k) {
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) f(i, j, k, (size_t(k) * size_t(d.y) + size_t(j)) * size_t(d.x) + size_t(i));
    });
}

template <class T>
void gradient_magnitude_typed(const Volume& src, Volume& out) {
    const T* v = src.data<T>();
    float* o = out.data<float>();
    const Vec3i d = src.dims();
    const size_t step[3] = {1, size_t(d.x), size_t(d.x) * size_t(d.y)};
    const glm::dmat3 to_world = glm::transpose(glm::inverse(src.geometry().world_from_index_linear()));
    for_each_voxel(d, [&](int i, int j, int k, size_t at) {
        const int c[3] = {i, j, k};
        Vec3d g(0.0);
        for (int a = 0; a < 3; ++a) {
            if (d[a] < 2) continue;  // a single slice has no derivative across it
            const bool lo = c[a] == 0, hi = c[a] == d[a] - 1;
            const double fp = double(v[hi ? at : at + step[a]]), fm = double(v[lo ? at : at - step[a]]);
            g[a] = (fp - fm) / (lo || hi ? 1.0 : 2.0);
        }
        o[at] = float(glm::length(to_world * g));
    });
}

template <class T>
void laplacian_typed(const Volume& src, Volume& out) {
    const T* v = src.data<T>();
    float* o = out.data<float>();
    const Vec3i d = src.dims();
    const Vec3d h = src.geometry().spacing;
    const size_t step[3] = {1, size_t(d.x), size_t(d.x) * size_t(d.y)};
    for_each_voxel(d, [&](int i, int j, int k, size_t at) {
        const int c[3] = {i, j, k};
        const double f0 = double(v[at]);
        double sum = 0.0;
        for (int a = 0; a < 3; ++a) {
            const double fp = double(v[c[a] + 1 < d[a] ? at + step[a] : at]);
            const double fm = double(v[c[a] > 0 ? at - step[a] : at]);
            sum += (fp - 2.0 * f0 + fm) / (h[a] * h[a]);
        }
        o[at] = float(sum);
    });
}

template <class T>
void copy_to_float(const Volume& src, Volume& out) {
    const T* v = src.data<T>();
    float* o = out.data<float>();
    for_each_voxel(src.dims(), [&](int, int, int, size_t at) { o[at] = float(v[at]); });
}

template <class T>
void distance_typed(const Volume& src, Volume& out, double lo, double hi) {
    const T* v = src.data<T>();
    std::vector<uint8_t> feature(src.voxel_count());
    for_each_voxel(src.dims(), [&](int, int, int, size_t at) {
        const double x = double(v[at]);
        feature[at] = x >= lo && x <= hi;
    });
    const std::vector<float> dist = euclidean_distance_transform(feature, src.dims(), src.geometry().spacing);
    std::copy(dist.begin(), dist.end(), out.data<float>());
}

}  // namespace

const char* derive_op_name(DeriveOp op) { return kNames[size_t(op)].c_str(); }
const std::vector<std::string>& derive_op_names() { return kNames; }

bool parse_derive_op(const std::string& name, DeriveOp& out) {
    for (size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) {
            out = DeriveOp(i);
            return true;
        }
    return false;
}

Volume to_float_volume(const Volume& source) {
    Volume out = float_like(source);
    out.value_unit = source.value_unit;
    visit_voxel_type(source.type(), [&](auto tag) { copy_to_float<decltype(tag)>(source, out); });
    out.update_range();
    return out;
}

Volume derive_field(const Volume& source, DeriveOp op, const DeriveParams& params) {
    Volume out;
    switch (op) {
    case DeriveOp::gradient_magnitude:
        out = float_like(source);
        visit_voxel_type(source.type(), [&](auto tag) { gradient_magnitude_typed<decltype(tag)>(source, out); });
        break;
    case DeriveOp::laplacian:
        out = float_like(source);
        visit_voxel_type(source.type(), [&](auto tag) { laplacian_typed<decltype(tag)>(source, out); });
        break;
    case DeriveOp::gaussian:
        out = gaussian_filter(source.type() == VoxelType::f32 ? source : to_float_volume(source), params.sigma);
        break;
    case DeriveOp::median:
        out = median_filter(source.type() == VoxelType::f32 ? source : to_float_volume(source), params.radius);
        break;
    case DeriveOp::distance:
        if (!(params.lo <= params.hi)) throw Error("distance field: the feature's range must have lo <= hi");
        out = float_like(source);
        visit_voxel_type(source.type(), [&](auto tag) { distance_typed<decltype(tag)>(source, out, params.lo, params.hi); });
        break;
    }
    out.update_range();
    return out;
}

}  // namespace voxray
