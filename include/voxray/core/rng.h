// Counter-based random numbers: every (seed, pixel, sample) gets its own stream, so an image
// is the same whatever the thread count or tile order (DESIGN "deterministic results"), and a
// single pixel sample can be re-run alone (STYLE habit 12).
#pragma once

#include <cstdint>

namespace voxray {

inline uint64_t mix64(uint64_t z) {  // splitmix64 finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

class Rng {
public:
    Rng(uint64_t seed, uint64_t pixel, uint64_t sample)
        : m_state(mix64(seed * 0x9e3779b97f4a7c15ull ^ mix64(pixel * 0x632be59bd9b4e019ull + sample))),
          m_pixel_key(mix64(seed * 0xd6e8feb86659fd93ull ^ mix64(pixel * 0xa0761d6478bd642full + 0x3c6ef372fe94f82bull))),
          m_sample(uint32_t(sample)) {}

    uint64_t next_u64() { return mix64(m_state += 0x9e3779b97f4a7c15ull); }
    // Uniform in [0, 1).
    float uniform() { return float(next_u64() >> 40) * (1.0f / 16777216.0f); }

    // The pixel and sample this stream belongs to: core/sobol.h's stratified points are keyed by
    // them (the pixel's key, independent of the sample), so the path tracer can draw its first
    // dimensions stratified over a pixel's samples.
    uint64_t pixel_key() const { return m_pixel_key; }
    uint32_t sample_index() const { return m_sample; }

private:
    uint64_t m_state;
    uint64_t m_pixel_key;
    uint32_t m_sample;
};

}  // namespace voxray
