// Procedural volumes: analytic fields sampled on a grid, for tests, benchmarks and the default
// scene. Each field is also available as a function so tests can compare against the truth
// (volume/phantom/analytic_fields.h).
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
    double blur_mm = 1.0;   // width of the partial-volume edges (Gaussian sigma, mm); 0 = sharp
    double noise = 0.0;     // std. dev. of additive Gaussian noise, in output units
    uint64_t seed = 1;
    // The output range: background maps to `background`, material to `material`
    // (e.g. -1000 and 1000 for a CT-like i16 phantom).
    double background = 0.0;
    double material = 255.0;

    // Sphere radius / torus major radius (ring centre line), mm. 0 = a fraction of the grid:
    // 0.7 (sphere) or 0.55 (torus) of the smallest half extent min((dims-1)*spacing/2).
    double radius_mm = 0.0;
    // Torus tube radius, mm. 0 = 0.2 of the smallest half extent.
    double minor_radius_mm = 0.0;
    // Marschner-Lobb parameters (the paper's values by default).
    double ml_frequency = 6.0;
    double ml_alpha = 0.25;
    // Shepp-Logan: the original contrasts (1, -0.98, -0.02, 0.01...) instead of the modified,
    // higher-contrast ones (1, -0.8, -0.2, 0.1...).
    bool shepp_logan_original = false;
};

// Samples the field on the grid (in parallel over slices; the result does not depend on the
// thread count), adds noise, rounds and clamps to spec.type. Throws voxray::Error for an
// invalid spec.
Volume make_phantom(const PhantomSpec& spec);

// The grid a spec describes: dims, spacing, origin = -(dims-1)/2 * spacing, identity directions.
GridGeometry phantom_geometry(const PhantomSpec& spec);

const char* phantom_kind_name(PhantomKind kind);  // "sphere", "torus", "marschner-lobb", "shepp-logan"
std::vector<std::string> phantom_kind_names();
bool parse_phantom_kind(const std::string& name, PhantomKind& out);  // also accepts '_' for '-'

}  // namespace voxray
