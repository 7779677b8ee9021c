// Small f32 volumes filled from a function of the voxel index, for the sampling tests.
#pragma once

#include <cmath>
#include <functional>
#include <memory>

#include "voxray/core/rng.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray::test {

inline Volume field_volume(Vec3i dims, const std::function<float(int, int, int)>& f) {
    GridGeometry g;
    g.dims = dims;
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.data<float>()[v.index(i, j, k)] = f(i, j, k);
    return v;
}

// A sampler with its precomputed data kept alive beside it.
struct PreparedSampler {
    PreparedSampler(const Volume& v, const SamplingDesc& d)
        : data(prepare_sampling(v, d)), sampler(v, d, data.get()) {}
    std::shared_ptr<const SamplingData> data;
    Sampler<float> sampler;
};

inline SamplingDesc desc(Reconstruction r, GradientEstimator g = GradientEstimator::central, bool prefilter = false,
                         bool cache = false) {
    SamplingDesc d;
    d.reconstruction = r;
    d.gradient = g;
    d.prefilter = prefilter;
    d.gradient_cache = cache;
    return d;
}

// Random voxels over the type's whole range (int16 negative too; f32 in [-5000, 5000]), for
// comparing SIMD kernels with the Sampler.
inline Volume random_voxels(VoxelType type, Vec3i dims, uint64_t seed) {
    GridGeometry g;
    g.dims = dims;
    Volume v(g, type);
    Rng rng(seed, 0, 0);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const double u = rng.uniform();
                double value = (u - 0.5) * 1e4;
                if (type == VoxelType::u8) value = std::floor(u * 256.0);
                if (type == VoxelType::u16) value = std::floor(u * 65536.0);
                if (type == VoxelType::i16) value = std::floor(u * 65536.0) - 32768.0;
                v.set_value(i, j, k, value);
            }
    v.update_range();
    return v;
}

}  // namespace voxray::test
