// Deterministic Gaussian noise for phantoms, keyed by (seed, voxel index) so that it does not
// depend on how voxels are split across threads.
//
// Counter-based rather than a <random> engine: seeding a std::mt19937_64 per voxel would cost
// its 2.5 KB state per sample, and one engine per thread would make the values depend on the
// partition. std::normal_distribution is also not portable (libstdc++, libc++ and MSVC give
// different sequences for the same engine), so the transform is our own Box-Muller on
// SplitMix64 hashes. The only platform dependence left is the last bit of libm's log/cos.
#pragma once

#include <cmath>
#include <cstdint>

namespace voxray {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
inline uint64_t splitmix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// A standard normal deviate for voxel `index` of a phantom made with `seed`.
inline double phantom_noise(uint64_t seed, uint64_t index) {
    const uint64_t key = splitmix64(seed);
    const uint64_t h1 = splitmix64(key ^ (2 * index));
    const uint64_t h2 = splitmix64(key ^ (2 * index + 1));
    const double u1 = (double(h1 >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]: log stays finite
    const double u2 = double(h2 >> 11) * 0x1.0p-53;          // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace voxray
