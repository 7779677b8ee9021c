// Synthetic parts for the porosity tests and bench, from analytic signed distances: a box of
// material with spherical pores (and, optionally, denser spherical inclusions) at known sub-voxel
// centres. Value = air + (material - air) * ramp(sd / w), the ramp linear over +-w voxels
// (w = 2): smooth across the boundary, so the iso value halfway is the analytic surface up to
// the reconstruction's own error; inclusions add (inclusion - material) * ramp(-sd_i / w).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "voxray/volume/volume.h"

namespace voxray::test {

struct Sphere {
    Vec3d centre;  // index space
    double radius;  // voxels
};

struct PorousPart {
    Vec3i dims{64};
    Vec3d spacing{0.25};
    Vec3d origin{-3.0, 1.5, 2.25};
    Vec3d box_lo{6.3}, box_hi{57.6};  // the material block, index space
    std::vector<Sphere> pores, inclusions;
    double air = 0, material = 1000, inclusion = 2000, ramp = 2.0;
    double noise_sigma = 0;  // Gaussian, in value units, fixed seed
    unsigned seed = 12345;
};

inline double box_sd(const PorousPart& p, const Vec3d& x) {
    // Positive inside the box: the distance to the nearest face inside, minus the outside one.
    const Vec3d in = glm::min(x - p.box_lo, p.box_hi - x);
    const double inner = std::min({in.x, in.y, in.z});
    if (inner >= 0) return inner;
    const Vec3d out = glm::max(-in, Vec3d(0.0));
    return -glm::length(out);
}

inline Volume make_porous_part(const PorousPart& p) {
    GridGeometry g;
    g.dims = p.dims;
    g.spacing = p.spacing;
    g.origin = p.origin;
    Volume v(g, VoxelType::f32);
    float* d = v.data<float>();
    std::mt19937 rng(p.seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    auto ramp = [&](double s) { return std::clamp(0.5 + s / (2 * p.ramp), 0.0, 1.0); };
    for (int k = 0; k < p.dims.z; ++k)
        for (int j = 0; j < p.dims.y; ++j)
            for (int i = 0; i < p.dims.x; ++i) {
                const Vec3d x(i, j, k);
                double sd = box_sd(p, x);
                for (const Sphere& s : p.pores) sd = std::min(sd, glm::length(x - s.centre) - s.radius);
                double value = p.air + (p.material - p.air) * ramp(sd);
                for (const Sphere& s : p.inclusions) value += (p.inclusion - p.material) * ramp(s.radius - glm::length(x - s.centre));
                if (p.noise_sigma > 0) value += p.noise_sigma * noise(rng);
                d[v.index(i, j, k)] = float(value);
            }
    v.update_range();
    return v;
}

// Five pores of radius 3-8 voxels at sub-voxel centres, well apart and away from the faces.
inline std::vector<Sphere> five_pores() {
    return {{{18.37, 20.21, 19.73}, 8.0},
            {{40.61, 19.42, 22.15}, 6.0},
            {{20.28, 42.77, 40.36}, 5.0},
            {{42.13, 43.58, 41.92}, 4.0},
            {{31.45, 31.17, 33.62}, 3.0}};
}

}  // namespace voxray::test
