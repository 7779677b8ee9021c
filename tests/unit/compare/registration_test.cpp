// Registration from an unknown pose (issue 15): a mesh and its own voxelization (a signed
// distance, so the material lies below the iso value too), the mesh moved by a random rigid
// motion -- any rotation, offsets up to the part's size -- and a units change. compare's
// --align global must bring it back to 0.01 voxel RMS in every one of 20 poses; the scaled ICP
// that collapsed a mesh to a point (scale 1.8e-5) must stay bounded and say when it found no
// fit; another shape must never PASS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../surface/test_meshes.h"
#include "voxray/analysis/compare/compare.h"
#include "voxray/analysis/compare/icp.h"
#include "voxray/core/rng.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray {
namespace {

constexpr double kH = 0.5;  // voxel, mm

// A 24 x 16 x 10 mm block with one corner pulled out by (3, 2, 2) mm, away from the origin:
// closed, with distinct principal extents and no mirror or turn symmetry.
std::shared_ptr<TriangleMesh> lopsided_block() {
    const Vec3f at(100.f, -50.f, 30.f);
    auto m = test::box_mesh(at, at + Vec3f(24.f, 16.f, 10.f));
    m->positions[7] += Vec3f(3.f, 2.f, 2.f);  // the (hi, hi, hi) corner
    return m;
}

Volume signed_distance_of(const std::shared_ptr<TriangleMesh>& mesh) {
    VoxelizeOptions vo;
    vo.spacing = kH;
    vo.mode = VoxelizeMode::sdf;
    vo.padding = 6;
    return voxelize_mesh(MeshBvh(mesh), vo);
}

// A uniformly random rotation (Shoemake's random unit quaternion).
Mat3d random_rotation(Rng& rng) {
    const double u1 = rng.uniform(), u2 = 2 * kPi * rng.uniform(), u3 = 2 * kPi * rng.uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double x = a * std::sin(u2), y = a * std::cos(u2), z = b * std::sin(u3), w = b * std::cos(u3);
    return Mat3d(Vec3d(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)),
                 Vec3d(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)),
                 Vec3d(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)));
}

TriangleMesh moved(const TriangleMesh& m, const Mat4d& motion) {
    TriangleMesh out = m;
    for (Vec3f& p : out.positions) p = Vec3f(Vec3d(motion * glm::dvec4(Vec3d(p), 1.0)));
    return out;
}

// RMS over the true surface (area-uniform points) of how far the found alignment puts each
// point from where it belongs.
double pose_error_rms(const TriangleMesh& truth, const Mat4d& motion, const Mat4d& found) {
    double sum = 0, area = 0;
    for (const SurfaceSample& s : sample_surface(truth, 4.0, 11)) {
        if (!(s.weight_mm2 > 0)) continue;
        const Vec3d back = Vec3d(found * (motion * glm::dvec4(s.point, 1.0)));
        sum += s.weight_mm2 * glm::dot(back - s.point, back - s.point);
        area += s.weight_mm2;
    }
    return std::sqrt(sum / area);
}

CompareOptions global_options() {
    CompareOptions o;
    o.iso = 0.0;
    o.tolerance_mm = 0.1;
    o.samples_per_mm2 = 1.0;
    o.overlap = false;
    o.align = Alignment::global;
    o.icp_scale = true;
    return o;
}

TEST(Registration, RecoversTwentyRandomPosesAndUnits) {
    const auto truth = lopsided_block();
    const Volume volume = signed_distance_of(truth);
    const double units[] = {1.0, 1e-3, 0.1, 1.0 / 25.4};  // as read: mm, m, cm, inches
    double worst = 0;
    for (int i = 0; i < 20; ++i) {
        Rng rng(15, uint64_t(i), 0);
        const Mat3d rotation = random_rotation(rng);
        const Vec3d offset(60 * rng.uniform() - 30, 60 * rng.uniform() - 30, 60 * rng.uniform() - 30);  // up to the part's size
        const double unit = units[i % 4];
        Mat4d motion(unit * rotation);
        motion[3] = glm::dvec4(unit * (Vec3d(truth->bounds().center()) + offset - rotation * Vec3d(truth->bounds().center())), 1.0);
        const CompareResult r = run_compare(volume, moved(*truth, motion), global_options());
        const double error = pose_error_rms(*truth, motion, r.alignment);
        worst = std::max(worst, error);
        std::printf("pose %2d (units x%g): pose error RMS %.5f voxel, scale %.6f +- %.2g, matched %.3f, %s, material %s\n", i, unit,
                    error / kH, r.registration.scale, r.registration.scale_sigma, r.registration.matched_fraction,
                    r.pass ? "PASS" : "FAIL", material_side_name(r.polarity.material_below));
        EXPECT_LT(error, 0.01 * kH) << "pose " << i << ": " << r.alignment_text;
        EXPECT_TRUE(r.registration.ok) << r.registration.failure;
        EXPECT_TRUE(r.pass) << "pose " << i;
        EXPECT_TRUE(r.polarity.material_below) << r.polarity.how;
        EXPECT_NEAR(r.registration.scale, 1.0 / unit, 1e-3 / unit);
    }
    std::printf("worst pose error over 20 poses: %.5f voxel\n", worst / kH);
}

// The case that collapsed: the part turned 90 degrees about z and shifted 10 mm, scaled ICP from
// there. The scale stays within its bounds; ICP alone does not find the pose from so far, and
// says so (FAIL, with the reason) instead of a verdict from nonsense. Pre-aligned, it recovers.
TEST(Registration, ScaledIcpDoesNotCollapseAndSaysWhenItFoundNoFit) {
    const auto truth = lopsided_block();
    const Volume volume = signed_distance_of(truth);
    const Vec3d c(truth->bounds().center());
    Mat4d motion(euler_rotation(Vec3d(0, 0, 90)));
    motion[3] = glm::dvec4(c + Vec3d(10, 0, 0) - Mat3d(motion) * c, 1.0);
    CompareOptions o = global_options();
    o.align = Alignment::icp;
    const CompareResult r = run_compare(volume, moved(*truth, motion), o);
    const double error = pose_error_rms(*truth, motion, r.alignment);
    std::printf("ICP from 90 deg: scale %.4f, matched %.3f, pose error %.3f mm, %s; %s\n", r.registration.scale,
                r.registration.matched_fraction, error, r.pass ? "PASS" : "FAIL",
                r.registration.ok ? "registration ok" : r.registration.failure.c_str());
    EXPECT_GE(r.registration.scale, 0.8);
    EXPECT_LE(r.registration.scale, 1.25);
    if (error > 0.01 * kH) {  // not recovered: it must not pass, and must say the fit failed
        EXPECT_FALSE(r.pass);
        EXPECT_FALSE(r.registration.ok);
    }
    o.align = Alignment::global;
    const CompareResult g = run_compare(volume, moved(*truth, motion), o);
    EXPECT_LT(pose_error_rms(*truth, motion, g.alignment), 0.01 * kH) << g.alignment_text;
    EXPECT_TRUE(g.pass);
}

// Another shape of about the same size: the best fit is still no match, so never a PASS, and
// the scale never collapses.
TEST(Registration, AnotherShapeNeverPasses) {
    const auto truth = lopsided_block();
    const Volume volume = signed_distance_of(truth);
    const auto sphere = test::icosphere_mesh(truth->bounds().center(), 9.f, 4);
    const CompareResult r = run_compare(volume, *sphere, global_options());
    std::printf("sphere against the block: scale %.4f, matched %.3f, within %.3f, %s; %s\n", r.registration.scale,
                r.registration.matched_fraction, r.mesh_stats.within_tolerance, r.pass ? "PASS" : "FAIL",
                r.registration.ok ? "registration ok" : r.registration.failure.c_str());
    EXPECT_FALSE(r.pass);
    EXPECT_GT(r.registration.scale, 0.5);
    EXPECT_LT(r.registration.scale, 2.0);
}

// Partial overlap: only the block's top half (an open surface, as a scan with a hole), moved a
// little. Trimmed ICP fits it; the report says which fraction matched.
TEST(Registration, TrimmedIcpFitsAPartOfTheObject) {
    const auto truth = lopsided_block();
    const Volume volume = signed_distance_of(truth);
    // The top face and the upper half of the sides: triangles whose centroid is above mid-height.
    TriangleMesh part = *truth;
    part.triangles.clear();
    const double mid = 0.5 * (truth->bounds().lo.z + truth->bounds().hi.z);
    for (const Triangle& t : truth->triangles)
        if ((truth->positions[t.x].z + truth->positions[t.y].z + truth->positions[t.z].z) / 3.0 > mid) part.triangles.push_back(t);
    ASSERT_FALSE(part.triangles.empty());
    const Vec3d c(truth->bounds().center());
    Mat4d motion(euler_rotation(Vec3d(2, -3, 4)));
    motion[3] = glm::dvec4(c + Vec3d(0.8, -0.6, 0.5) - Mat3d(motion) * c, 1.0);
    CompareOptions o = global_options();
    o.align = Alignment::icp;
    o.icp_scale = false;
    o.icp_trim = 0.8;
    const CompareResult r = run_compare(volume, moved(part, motion), o);
    const double error = pose_error_rms(part, motion, r.alignment);
    std::printf("trimmed ICP on a part: pose error %.5f voxel, matched %.3f; %s\n", error / kH, r.registration.matched_fraction,
                r.alignment_text.c_str());
    EXPECT_LT(error, 0.01 * kH);
    EXPECT_TRUE(r.registration.ok) << r.registration.failure;
    EXPECT_GT(r.registration.matched_fraction, 0.95);
}

// The scale's standard error means what it says: on twelve scans of the block, each with its own
// Gaussian noise (sd 0.1 mm in the distance field, about 0.2 voxel), the fitted scales spread by
// about the reported sigma. Asserted within a factor of 3 either way (the sd of 12 draws is
// itself uncertain by ~20 %; the bound is on the model of correlated residuals, not on luck).
TEST(Registration, ScaleUncertaintyMatchesTheSpreadOverNoisyScans) {
    const auto truth = lopsided_block();
    const Volume clean = signed_distance_of(truth);
    CompareOptions o = global_options();
    o.align = Alignment::icp;
    std::vector<double> scales, sigmas;
    for (int seed = 0; seed < 12; ++seed) {
        Volume noisy = clean;
        float* d = noisy.data<float>();
        Rng rng(151, uint64_t(seed), 0);
        for (uint64_t i = 0; i < noisy.voxel_count(); ++i) {
            // Box-Muller: one standard normal per voxel.
            const double u1 = std::max(1e-12, double(rng.uniform())), u2 = rng.uniform();
            d[i] += float(0.1 * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2));
        }
        noisy.update_range();
        const CompareResult r = run_compare(noisy, *truth, o);
        scales.push_back(r.registration.scale);
        sigmas.push_back(r.registration.scale_sigma);
    }
    double mean = 0, mean_sigma = 0;
    for (size_t i = 0; i < scales.size(); ++i) mean += scales[i] / 12, mean_sigma += sigmas[i] / 12;
    double var = 0;
    for (double x : scales) var += (x - mean) * (x - mean) / 11;
    const double sd = std::sqrt(var);
    std::printf("scale over 12 noisy scans: mean %.6f, sd %.3g; reported sigma %.3g (ratio %.2f)\n", mean, sd, mean_sigma,
                sd / mean_sigma);
    EXPECT_GT(sd / mean_sigma, 1.0 / 3.0);
    EXPECT_LT(sd / mean_sigma, 3.0);
    // Noise moves the iso-surface of a sharp-edged part inward a little at its edges: a bias of a
    // few 1e-4 (measured -3.6e-4), bounded here at 0.1 %.
    EXPECT_NEAR(mean, 1.0, 1e-3);
}

}  // namespace
}  // namespace voxray
