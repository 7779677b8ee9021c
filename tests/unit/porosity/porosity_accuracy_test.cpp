// voxray porosity against the analytic geometry of synthetic parts (porosity_phantoms.h):
//  - five spherical pores, r = 3..8 voxels: volume within 2 %, centroid within 0.1 voxel,
//    sphericity near 1, distance to the box's surface within 0.1 voxel, porosity as the analytic
//    ratio; a pore cut by the outer surface is not counted;
//  - the trilinear reconstruction's inward bias (about 1/(2 r^2) of the volume) is pinned, so the
//    choice of Catmull-Rom as the default stays visible;
//  - Gaussian noise (fixed seed) on a pore-free part makes small voids but no pore at the default
//    minimum size;
//  - inclusions above a second threshold, measured likewise;
//  - bad input gives clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include <tbb/global_control.h>

#include "porosity_phantoms.h"
#include "voxray/analysis/porosity/porosity.h"
#include "voxray/core/error.h"

namespace voxray {
namespace {

using test::PorousPart;
using test::Sphere;

PorosityOptions options() {
    PorosityOptions o;
    o.iso = 500.0;
    return o;
}

double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

// The counted pore nearest to `s` (index space).
const PoreMeasure* match(const std::vector<PoreMeasure>& found, const Sphere& s) {
    const PoreMeasure* best = nullptr;
    for (const PoreMeasure& p : found)
        if (!best || glm::length(p.centroid_index - s.centre) < glm::length(best->centroid_index - s.centre)) best = &p;
    return best;
}

// The distance from a pore centre to the box's surface (the nearest face; the test places pores
// so that the nearest face point is not in the cut pore's dimple).
double to_box_surface(const PorousPart& p, const Vec3d& c) {
    const Vec3d in = glm::min(c - p.box_lo, p.box_hi - c);
    return std::min({in.x, in.y, in.z});
}

void expect_spheres(const PorousPart& part, const std::vector<Sphere>& truth, const std::vector<PoreMeasure>& found,
                    const char* what) {
    const double h = part.spacing.x, voxel = h * h * h;
    for (const Sphere& s : truth) {
        const PoreMeasure* p = match(found, s);
        ASSERT_NE(p, nullptr);
        const double v_true = sphere_volume(s.radius) * voxel;
        const double rel = p->volume_mm3 / v_true - 1.0;
        const double off = glm::length(p->centroid_index - s.centre);
        std::printf("    %s r = %g voxels: volume %+.3f %%, centroid off by %.4f voxel, sphericity %.4f, diameter %.4f mm (true %.4f), "
                    "to surface %.4f mm (true %.4f)\n",
                    what, s.radius, 100 * rel, off, p->sphericity, p->equivalent_diameter_mm, 2 * s.radius * h,
                    p->distance_to_surface_mm, to_box_surface(part, s.centre) * h);
        EXPECT_LT(std::abs(rel), 0.02) << what << " r = " << s.radius;
        EXPECT_LT(off, 0.1) << what << " r = " << s.radius;
        EXPECT_NEAR(p->sphericity, 1.0, 0.05) << what << " r = " << s.radius;
        EXPECT_NEAR(p->equivalent_diameter_mm, 2 * s.radius * h, 0.01 * 2 * s.radius * h);
        EXPECT_NEAR(p->distance_to_surface_mm, to_box_surface(part, s.centre) * h, 0.1 * h) << what << " r = " << s.radius;
        // The world centroid is the index centroid through the grid's geometry.
        EXPECT_NEAR(glm::length(p->centroid - (part.origin + part.spacing * p->centroid_index)), 0.0, 1e-9);
    }
}

TEST(PorosityAccuracy, SphericalPoresOfKnownRadiiAndCentres) {
    PorousPart part;
    part.pores = test::five_pores();
    const Sphere cut{{57.6, 30.3, 45.2}, 4.0};  // centred on the x = 57.6 face: open to the outside
    part.pores.push_back(cut);
    const PorosityResult r = run_porosity(make_porous_part(part), options());
    ASSERT_EQ(r.pores.size(), 5u) << "the cut pore must not count";
    expect_spheres(part, test::five_pores(), r.pores, "pore");
    for (const PoreMeasure& p : r.pores) EXPECT_GT(glm::length(p.centroid_index - cut.centre), 10.0);
    EXPECT_EQ(r.pores.front().id, 1);
    EXPECT_GT(r.pores.front().volume_mm3, r.pores.back().volume_mm3);  // largest first

    // Porosity: the pores over the box (less the cut pore's half-sphere dimple).
    const double h3 = std::pow(part.spacing.x, 3);
    double pores = 0;
    for (const Sphere& s : test::five_pores()) pores += sphere_volume(s.radius);
    const Vec3d e = part.box_hi - part.box_lo;
    const double box = e.x * e.y * e.z - 0.5 * sphere_volume(cut.radius);
    std::printf("    porosity %.6f (true %.6f), part %.2f mm^3 (true %.2f)\n", r.porosity, pores / box, r.part_volume_mm3, box * h3);
    EXPECT_NEAR(r.porosity / (pores / box), 1.0, 0.01);
    EXPECT_NEAR(r.part_volume_mm3 / (box * h3), 1.0, 0.002);
    EXPECT_NEAR(r.material_volume_mm3 + r.pore_volume_mm3 + r.small_void_volume_mm3, r.part_volume_mm3, 1e-6 * r.part_volume_mm3);
    EXPECT_EQ(r.small_voids, 0u);
    EXPECT_EQ(r.open_voids, 1u);  // the outside, the cut pore included
}

TEST(PorosityAccuracy, TrilinearIsBiasedInwardByAboutOneOverTwoRSquared) {
    PorousPart part;
    part.pores = test::five_pores();
    PorosityOptions o = options();
    o.reconstruction = Reconstruction::trilinear;
    const PorosityResult r = run_porosity(make_porous_part(part), o);
    ASSERT_EQ(r.pores.size(), 5u);
    for (const Sphere& s : part.pores) {
        const PoreMeasure* p = match(r.pores, s);
        const double rel = p->volume_mm3 / (sphere_volume(s.radius) * std::pow(part.spacing.x, 3)) - 1.0;
        std::printf("    trilinear r = %g: volume %+.3f %% (1/(2r^2) = %.3f %%)\n", s.radius, 100 * rel, 100 / (2 * s.radius * s.radius));
        EXPECT_NEAR(rel, -1.0 / (2 * s.radius * s.radius), 0.25 / (2 * s.radius * s.radius));
        EXPECT_LT(glm::length(p->centroid_index - s.centre), 0.1);  // the bias is symmetric
    }
}

TEST(PorosityAccuracy, NoiseMakesNoPoreAtTheDefaultMinimumSize) {
    PorousPart part;
    part.noise_sigma = 0.2 * (part.material - part.air);  // SNR 5: 1 in 160 material voxels dips below the iso value
    const Volume v = make_porous_part(part);
    const PorosityResult r = run_porosity(v, options());
    std::printf("    noise sigma %.0f: %zu voids under the minimum (%.4f mm^3), %zu pores\n", part.noise_sigma, r.small_voids,
                r.small_void_volume_mm3, r.pores.size());
    EXPECT_EQ(r.pores.size(), 0u);
    EXPECT_GT(r.small_voids, 100u) << "the noise should make voids for the minimum size to reject";
    EXPECT_LT(r.porosity, 1e-12);
    PorosityOptions none = options();
    none.min_voxels = 0;
    const PorosityResult all = run_porosity(v, none);
    EXPECT_GT(all.pores.size(), 100u);
    std::printf("    with no minimum: %zu noise pores, the largest %.3f voxels\n", all.pores.size(),
                all.pores.front().volume_mm3 / all.voxel_volume_mm3);
    EXPECT_LT(all.pores.front().volume_mm3 / all.voxel_volume_mm3, 4.0);  // half the default minimum
    // The pores of the first test are still found through the same noise, at the right places.
    part.pores = test::five_pores();
    const PorosityResult withpores = run_porosity(make_porous_part(part), options());
    ASSERT_EQ(withpores.pores.size(), 5u);
    for (const Sphere& s : part.pores) {
        const PoreMeasure* p = match(withpores.pores, s);
        std::printf("    through the noise, r = %g: volume %+.2f %%, centroid off by %.3f voxel\n", s.radius,
                    100 * (p->volume_mm3 / (sphere_volume(s.radius) * std::pow(part.spacing.x, 3)) - 1.0),
                    glm::length(p->centroid_index - s.centre));
        EXPECT_LT(glm::length(p->centroid_index - s.centre), 0.25);
    }
}

// Noise moves the iso-surface by about delta = sigma / |grad f| (voxels) at random; on a curved
// surface that adds volume on average, about 3 <delta^2> / r^2 of a pore of radius r -- an
// upward bias of every iso-based measure, not of this one only. At 5 % of the contrast across a
// 4-voxel ramp (delta ~ 0.2 voxel) the volumes stay within 3 % from r = 3 (measured: +2.3 % at
// r = 3, under 0.3 % from r = 6); at 20 % (the test above) the small pores grow by 5-15 %. The
// figures are printed for docs/porosity.md.
TEST(PorosityAccuracy, VolumesThroughModerateNoise) {
    PorousPart part;
    part.pores = test::five_pores();
    part.noise_sigma = 0.05 * (part.material - part.air);
    const PorosityResult r = run_porosity(make_porous_part(part), options());
    ASSERT_EQ(r.pores.size(), 5u);
    for (const Sphere& s : part.pores) {
        const PoreMeasure* p = match(r.pores, s);
        const double rel = p->volume_mm3 / (sphere_volume(s.radius) * std::pow(part.spacing.x, 3)) - 1.0;
        const double off = glm::length(p->centroid_index - s.centre);
        std::printf("    noise 5 %%, r = %g: volume %+.2f %%, centroid off by %.3f voxel\n", s.radius, 100 * rel, off);
        EXPECT_LT(std::abs(rel), s.radius >= 6 ? 0.01 : 0.03) << "r = " << s.radius;
        EXPECT_LT(off, 0.1) << "r = " << s.radius;
    }
}

TEST(PorosityAccuracy, InclusionsAboveASecondThreshold) {
    PorousPart part;
    part.pores = {test::five_pores()[0]};
    part.inclusions = {{{40.61, 19.42, 22.15}, 6.0}, {{20.28, 42.77, 40.36}, 4.0}, {{42.13, 43.58, 41.92}, 3.0}};
    PorosityOptions o = options();
    o.inclusion_threshold = 1500.0;
    const PorosityResult r = run_porosity(make_porous_part(part), o);
    ASSERT_EQ(r.pores.size(), 1u);
    ASSERT_EQ(r.inclusions.size(), 3u);
    expect_spheres(part, part.inclusions, r.inclusions, "inclusion");
    // Inclusions are material: the porosity is the one pore's.
    EXPECT_NEAR(r.pore_volume_mm3 / (sphere_volume(8.0) * std::pow(part.spacing.x, 3)), 1.0, 0.02);
}

TEST(PorosityAccuracy, MinimumVolumeInMillimetres) {
    PorousPart part;
    part.pores = test::five_pores();
    PorosityOptions o = options();
    o.min_volume_mm3 = sphere_volume(4.5) * std::pow(part.spacing.x, 3);  // between r = 4 and r = 5
    const PorosityResult r = run_porosity(make_porous_part(part), o);
    EXPECT_EQ(r.pores.size(), 3u);
    EXPECT_EQ(r.small_voids, 2u);
}

// A prolate spheroid pore (semi-axes 8, 4, 4 voxels, tilted off the grid axes): the volume and
// the sphericity against the closed forms V = 4/3 pi a b^2, A = 2 pi b^2 (1 + a / (b e) asin e).
TEST(PorosityAccuracy, SpheroidSphericityBelowOne) {
    PorousPart part;
    const double a = 8, b = 4;
    const Vec3d c(31.37, 32.21, 30.73);
    const Vec3d u = glm::normalize(Vec3d(1, 0.5, 0.3));  // the long axis
    Volume v = make_porous_part(part);
    float* d = v.data<float>();
    for (int k = 0; k < 64; ++k)
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const Vec3d x = Vec3d(i, j, k) - c;
                const double along = glm::dot(x, u), across = glm::length(x - along * u);
                // Smooth, zero exactly on the spheroid, about a voxel per voxel near it.
                const double f = (std::sqrt(along * along / (a * a) + across * across / (b * b)) - 1.0) * b;
                d[v.index(i, j, k)] = std::min(d[v.index(i, j, k)], float(1000 * std::clamp(0.5 + f / 4, 0.0, 1.0)));
            }
    v.update_range();
    const PorosityResult r = run_porosity(v, options());
    ASSERT_EQ(r.pores.size(), 1u);
    const PoreMeasure& p = r.pores[0];
    const double h = part.spacing.x, e = std::sqrt(1 - b * b / (a * a));
    const double V = 4.0 / 3.0 * M_PI * a * b * b, A = 2 * M_PI * b * b * (1 + a / (b * e) * std::asin(e));
    const double sphericity = std::cbrt(M_PI) * std::pow(6 * V, 2.0 / 3.0) / A;
    std::printf("    spheroid 8x4x4: volume %+.3f %%, area %+.3f %%, sphericity %.4f (true %.4f), centroid off by %.4f voxel\n",
                100 * (p.volume_mm3 / (V * h * h * h) - 1), 100 * (p.surface_area_mm2 / (A * h * h) - 1), p.sphericity, sphericity,
                glm::length(p.centroid_index - c));
    EXPECT_NEAR(p.volume_mm3 / (V * h * h * h), 1.0, 0.02);
    EXPECT_NEAR(p.sphericity, sphericity, 0.03);
    EXPECT_LT(p.sphericity, 0.95);
    EXPECT_LT(glm::length(p.centroid_index - c), 0.1);
}

// A part that fills the grid: no outside, so no outer surface; the pores still count, over the
// whole box.
TEST(PorosityAccuracy, APartFillingTheGridHasNoOutside) {
    PorousPart part;
    part.box_lo = Vec3d(-10.0), part.box_hi = Vec3d(80.0);
    part.pores = test::five_pores();
    const PorosityResult r = run_porosity(make_porous_part(part), options());
    ASSERT_EQ(r.pores.size(), 5u);
    EXPECT_EQ(r.open_voids, 0u);
    EXPECT_FALSE(std::isfinite(r.pores[0].distance_to_surface_mm));
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes[0].find("no outside"), std::string::npos) << r.notes[0];
    EXPECT_NEAR(r.part_volume_mm3, r.grid_volume_mm3, 1e-9);
}

// The same figures with one thread as with all of them (fixed chunks, sums in order).
TEST(PorosityAccuracy, TheThreadCountChangesNothing) {
    PorousPart part;
    part.pores = test::five_pores();
    part.noise_sigma = 50;
    const Volume v = make_porous_part(part);
    PorosityOptions o = options();
    o.inclusion_threshold = 900.0;  // the noise's peaks: many small regions
    const PorosityResult many = run_porosity(v, o);
    PorosityResult one;
    {
        tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
        one = run_porosity(v, o);
    }
    ASSERT_EQ(one.pores.size(), many.pores.size());
    for (size_t n = 0; n < one.pores.size(); ++n) {
        EXPECT_EQ(one.pores[n].volume_mm3, many.pores[n].volume_mm3);
        EXPECT_EQ(one.pores[n].centroid, many.pores[n].centroid);
        EXPECT_EQ(one.pores[n].surface_area_mm2, many.pores[n].surface_area_mm2);
    }
    EXPECT_EQ(one.porosity, many.porosity);
    EXPECT_EQ(one.small_inclusions, many.small_inclusions);
    EXPECT_EQ(one.inclusion_volume_mm3, many.inclusion_volume_mm3);
}

TEST(PorosityErrors, BadInputSaysWhat) {
    GridGeometry g;
    g.dims = Vec3i(8);
    Volume flat(g, VoxelType::u8);
    flat.update_range();
    EXPECT_THROW(
        {
            try {
                run_porosity(flat, options());
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("constant"), std::string::npos) << e.what();
                throw;
            }
        },
        Error);
    PorousPart part;
    part.dims = Vec3i(24);
    part.box_lo = Vec3d(4.2), part.box_hi = Vec3d(19.7);
    const Volume v = make_porous_part(part);
    PorosityOptions high = options();
    high.iso = 5000.0;
    EXPECT_THROW(run_porosity(v, high), Error);
    PorosityOptions incl = options();
    incl.inclusion_threshold = 400.0;  // below the iso value
    EXPECT_THROW(run_porosity(v, incl), Error);
    PorosityOptions neg = options();
    neg.min_voxels = -1;
    EXPECT_THROW(run_porosity(v, neg), Error);
    PorosityOptions frac = options();
    frac.max_porosity = 1.5;
    EXPECT_THROW(run_porosity(v, frac), Error);
    PorosityOptions recon = options();
    recon.reconstruction = Reconstruction::tricubic_bspline;
    EXPECT_THROW(run_porosity(v, recon), Error);
    // Auto iso on a two-material part finds the ISO-50 threshold.
    const PorosityResult a = run_porosity(v, PorosityOptions{});
    EXPECT_NEAR(a.iso, 500.0, 50.0) << a.iso_how;
}

TEST(PorosityVerdict, MaxPorosity) {
    PorousPart part;
    part.pores = test::five_pores();
    const Volume v = make_porous_part(part);
    PorosityOptions o = options();
    o.max_porosity = 0.05;
    EXPECT_TRUE(*run_porosity(v, o).pass);
    o.max_porosity = 0.001;
    EXPECT_FALSE(*run_porosity(v, o).pass);
    EXPECT_FALSE(run_porosity(v, options()).pass.has_value());
}

}  // namespace
}  // namespace voxray
