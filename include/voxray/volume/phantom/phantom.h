// Procedural volumes: analytic fields sampled on a grid, for tests, benchmarks and the default
// scene. Each field is also available as a function so tests can compare against the truth.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "voxray/volume/volume.h"

namespace voxray {

enum class PhantomKind { sphere, torus, marschner_lobb, shepp_logan };

struct PhantomSpec {
    PhantomKind kind = PhantomKind::sphere;
    Vec3i dims{64};
    VoxelType type = VoxelType::u8;
    Vec3d spacing{1.0};     // mm; the phantom is centred on the world origin
    double blur_mm = 1.0;   // sphere/torus: width of the partial-volume edge (Gaussian sigma)
    double noise = 0.0;     // std. dev. of additive Gaussian noise, in output units
    uint64_t seed = 1;
    // The output range: background maps to `background`, material to `material`
    // (e.g. -1000 and 1000 for a CT-like i16 phantom).
    double background = 0.0;
    double material = 255.0;
};

Volume make_phantom(const PhantomSpec& spec);

const char* phantom_kind_name(PhantomKind kind);
std::vector<std::string> phantom_kind_names();
bool parse_phantom_kind(const std::string& name, PhantomKind& out);

}  // namespace voxray
