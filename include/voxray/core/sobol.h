// Owen-scrambled Sobol points for the path tracer's first dimensions (Burley 2020, "Practical
// Hash-based Owen Scrambling"): per pixel, each pair of dimensions is its own 2-D Sobol
// (0,2)-sequence, Owen-scrambled and index-shuffled by hashes of (pixel, pair), so the pairs are
// independent of each other and every prefix of a pixel's samples is stratified -- sample N is
// the same whatever the sample count, as a counter-based random stream is, but N samples cover
// the square like a jittered grid instead of like N independent points.
//
// Everything is a pure function of (seed, index, pair): deterministic for any thread count.
// tests/unit/core/sobol_test.cpp checks the (0,2)-net property of the prefixes and the
// uniformity of the scrambled points.
#pragma once

#include <cstdint>

#include "voxray/core/math.h"
#include "voxray/core/rng.h"

namespace voxray {

inline uint32_t reverse_bits(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// Laine and Karras' hash, which permutes a bit-reversed integer as a nested uniform (Owen)
// scramble would: each bit is flipped by a function of the bits below it (Burley's constants).
inline uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

inline uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
    return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// The first two Sobol dimensions as 32-bit fractions: van der Corput, and the second
// dimension's generator (the upper-triangular Pascal matrix mod 2).
inline uint32_t sobol_dimension0(uint32_t index) { return reverse_bits(index); }
namespace detail {
// The second dimension's matrix applied a byte at a time: table[b][x] is the XOR of the
// direction numbers of the set bits of x at byte b (the direction numbers v_k, v_0 = 2^31,
// v_{k+1} = v_k ^ (v_k >> 1)).
struct SobolDimension1Tables {
    uint32_t table[4][256];
    SobolDimension1Tables() {
        uint32_t v[32];
        v[0] = 1u << 31;
        for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
        for (int b = 0; b < 4; ++b)
            for (uint32_t x = 0; x < 256; ++x) {
                uint32_t r = 0;
                for (int bit = 0; bit < 8; ++bit)
                    if (x & (1u << bit)) r ^= v[8 * b + bit];
                table[b][x] = r;
            }
    }
};
inline const SobolDimension1Tables& sobol_dimension1_tables() {
    static const SobolDimension1Tables t;
    return t;
}
}  // namespace detail
inline uint32_t sobol_dimension1(uint32_t index) {
    const auto& t = detail::sobol_dimension1_tables().table;
    return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

inline float unit_float(uint32_t bits) { return float(bits >> 8) * (1.f / 16777216.f); }  // [0, 1), 24 bits

// Point `index` of dimension pair `pair` of the stream `seed` (a pixel's), in [0, 1)^2.
inline Vec2f sobol_2d(uint64_t seed, uint32_t index, uint32_t pair) {
    const uint64_t h = mix64(seed ^ (uint64_t(pair) * 0x9e3779b97f4a7c15ull + 0x2545f4914f6cdd1dull));
    const uint32_t shuffled = nested_uniform_scramble(index, uint32_t(h));
    const uint32_t sx = uint32_t(h >> 32), sy = uint32_t(mix64(h) >> 32);
    return Vec2f(unit_float(nested_uniform_scramble(sobol_dimension0(shuffled), sx)),
                 unit_float(nested_uniform_scramble(sobol_dimension1(shuffled), sy)));
}

// Point `index` of the 1-D dimension `dim` (its own scrambled van der Corput sequence).
inline float sobol_1d(uint64_t seed, uint32_t index, uint32_t dim) {
    const uint64_t h = mix64(seed ^ (uint64_t(dim) * 0xd1b54a32d192ed03ull + 0x8bb84b93962eacc9ull));
    const uint32_t shuffled = nested_uniform_scramble(index, uint32_t(h));
    return unit_float(nested_uniform_scramble(sobol_dimension0(shuffled), uint32_t(h >> 32)));
}

}  // namespace voxray
